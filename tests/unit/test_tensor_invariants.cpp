// sigma_dev, F_dev, eps_dev: the invariant form sqrt(3/2 s:s) used by the
// simulator equals eq. (1) of the paper evaluated on the eigenvalues
// (reference/isotropic_relations.hpp, closed-form eigenvalues).
// Tolerance 64 eps |A|_F: both sides are a few tens of rounded operations on
// numbers bounded by |A|_F; the eigenvalue side is insensitive to the error
// of the arccos angle at first order (the three cos^2 terms sum to 3/2 for
// any angle), so no conditioning factor enters.
#include "reference/isotropic_relations.hpp"
#include "veridem/observables/tensor_invariants.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <rapidcheck/gtest.h>

namespace veridem {
namespace test_tensor_invariants {

template <class T> void check_equation_one() {
  const auto entries = *rc::gen::container<std::vector<int>>(6, rc::gen::inRange(-1000, 1001));
  const int scale = *rc::gen::inRange(-8, 9);
  using std::ldexp;
  Mat3<T> a;
  const int index[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
  reference::Tensor2<T> b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b[i][j] = a(i, j) = ldexp(T(entries[index[i][j]]), scale);
  const T ours = deviatoric_magnitude(a);
  const T paper = reference::deviatoric_magnitude(b);
  using std::abs;
  using std::sqrt;
  const T norm = sqrt(a.cwiseProduct(a).sum());
  RC_ASSERT(abs(ours - paper) <= 64 * eps<T>() * norm);
}

RC_GTEST_PROP(DeviatoricMagnitude, IsEquationOneInDouble, ()) { check_equation_one<double>(); }
RC_GTEST_PROP(DeviatoricMagnitude, IsEquationOneInFloat128, ()) { check_equation_one<float128>(); }

TEST(DeviatoricMagnitude, OfPureShearStrain) {
  // E = e (1, 0, -1): eigenvalues e, 0, -e, eq. (1) gives sqrt(3) |e|.
  const Mat3<double> e = Vec3<double>(0.01, 0, -0.01).asDiagonal();
  // Round-off: the code rounds about six times (deviator, squares, sum,
  // 3/2, sqrt), the expected value twice (sqrt(3), the product), each
  // within u relative: 8 u of sqrt(3) 0.01 (1.5e-17; was a bare 1e-17).
  const double u = std::numeric_limits<double>::epsilon() / 2;
  EXPECT_NEAR(deviatoric_magnitude(e), std::sqrt(3.0) * 0.01, 8 * u * std::sqrt(3.0) * 0.01);
  EXPECT_EQ(deviatoric_magnitude(Mat3<double>(Mat3<double>::Identity() * 7)), 0.0);
}

}  // namespace test_tensor_invariants
}  // namespace veridem
