// wrap() (space/periodic_box.hpp) returns a coordinate well inside (0, L)
// without dividing: the result must be the general formula's,
// x - L floor(x / L) (then - L if that rounds to L), bit for bit, for every
// coordinate, most of all those in the last few ulps below L and above 0
// where x / L may round to 1 or 0.
#include "veridem/space/periodic_box.hpp"
#include "support/precisions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace veridem {
namespace test_wrap {

// The general formula, written out here as the reference.
template <class T> T wrapped_by_formula(T x, const T& L) {
  using std::floor;
  x -= L * floor(x / L);
  if (x >= L) x -= L;
  return x;
}

template <class T> bool same_bits(const T& a, const T& b) {
  using std::signbit;
  return a == b && (a != 0 || signbit(a) == signbit(b));
}

// Coordinates at and near 0, L and 2 L (down to eps / 8 of L apart), inside,
// and far outside.
template <class T> std::vector<T> coordinates(const T& L) {
  const T eps = std::numeric_limits<T>::epsilon();
  std::vector<T> x{T(0), -T(0), L, -L, 2 * L, L / 3, L / 2, T(7) * L / 10, -T(1) / 3 * L, T(37) / 10 * L, -T(41) / 10 * L};
  for (int j = 1; j <= 64; ++j) {
    const T step = L * eps * j / 8;
    for (const T& edge : {T(0), L, 2 * L, -L}) {
      x.push_back(edge - step);
      x.push_back(edge + step);
    }
  }
  return x;
}

template <class T> class Wrap : public ::testing::Test {};
TYPED_TEST_SUITE(Wrap, testing::AllPrecisions, testing::PrecisionName);

TYPED_TEST(Wrap, EqualsTheGeneralFormulaBitForBit) {
  using T = TypeParam;
  for (const T& L : {T(1), T(3) / 100, T(7) / 3 * 1000}) {
    int inside = 0;
    for (const T& c : coordinates(L)) {
      const Vec3<T> w = wrap(Vec3<T>(c, c, c), Vec3<T>(L, L, L));
      const T expected = wrapped_by_formula(c, L);
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(same_bits(w[k], expected)) << "x = " << double(c) << " of L = " << double(L);
      inside += c > 0 && c < L;
    }
    EXPECT_GT(inside, 100) << "the coordinates must reach the shortcut's margin";
  }
}

}  // namespace test_wrap
}  // namespace veridem
