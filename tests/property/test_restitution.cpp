// The measured restitution coefficient and contact time of a head-on
// collision converge to the exact two-body solution (reference/) as dt
// shrinks, for any radius pair, damping, background dissipation and contact
// end, in every precision.
//
// What is asserted (docs/verification.md, "Restitution"): at N = 200 and
// at N = 1600 (dt = t_c / N) the errors stay below the a-priori bounds of
// restitution_bound.hpp, which shrink with dt.  The oracle is given the
// problem as documented (reference/collision_inputs.hpp: masses from the
// radii and rho, the zero-momentum frame, the gap), never the simulator's
// masses or initial state.  The bound is first order in dt, so a bug that
// breaks convergence, or any O(1) error, fails it; the paper's pair is
// checked much more tightly below.
#include "property/restitution_bound.hpp"
#include "reference/collision_closed_form.hpp"
#include "support/precisions.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdio>

namespace veridem {
namespace test_restitution {

using Case = testing::CollisionCase;
using testing::describe;

template <class T> void check_convergence(const Case& c, std::initializer_list<int> divisors = {200, 1600}) {
  for (int n : divisors) {
    const testing::CollisionErrors m = testing::collision_errors<T>(c, n);
    RC_LOG() << describe(c) << " in " << precision_name<T>() << " N=" << n << ": e error " << m.e << " (bound "
             << m.e_bound << "), t_c error " << m.t_c << " (bound " << m.t_c_bound << "), max overlap error "
             << m.max_overlap << " (bound " << m.overlap_bound << ")\n";
    RC_ASSERT(m.e <= m.e_bound);
    RC_ASSERT(m.t_c <= m.t_c_bound);
    RC_ASSERT(m.max_overlap <= m.overlap_bound);
  }
}

// Random pairs and parameters, built from integers (radii 0.5 .. 1.5 mm in
// 0.01 mm, gamma 0 .. 5 kg/s, gamma_b 0 .. 1 kg/s).
rc::Gen<Case> cases() {
  return rc::gen::apply(
      [](int r1, int r2, int gamma, int gamma_b, bool force) {
        auto mm = [](int hundredths) { return std::to_string(hundredths) + "e-5"; };
        return Case{mm(r1), mm(r2), std::to_string(gamma) + "e-1", std::to_string(gamma_b) + "e-2",
                    force ? "force" : "overlap"};
      },
      rc::gen::inRange(50, 151), rc::gen::inRange(50, 151), rc::gen::inRange(0, 51), rc::gen::inRange(0, 101),
      rc::gen::arbitrary<bool>());
}

RC_GTEST_PROP(Restitution, ConvergesInDouble, ()) { check_convergence<double>(*cases()); }
RC_GTEST_PROP(Restitution, ConvergesInLongDouble, ()) { check_convergence<long double>(*cases()); }
// float only up to N = 400: a step then still moves a sphere by ~20 ulp of
// its coordinate; at N = 1600 the rounding of each step's displacement
// (a few ulp) is no longer a random walk and t_c drifts by ~1 %.
RC_GTEST_PROP(Restitution, ConvergesInFloat, ()) { check_convergence<float>(*cases(), {100, 400}); }
RC_GTEST_PROP(Restitution, ConvergesInFloat128, ()) { check_convergence<float128>(*cases()); }
RC_GTEST_PROP(Restitution, ConvergesInBin50, ()) { check_convergence<bin50>(*cases()); }

// The problem `veridem collide` simulates is the documented one
// (reference/collision_inputs.hpp), computed here from the radii, rho, k,
// gamma, v0 and N alone, for an unequal pair so that a swapped mass or a
// frame that is not the zero-momentum one shows:
//   masses   within 8 u_T: (4/3) pi r^3 rho is four roundings, pi and the
//            radius as read are exact inputs here, 4/3 one more; 8 covers it;
//   v1, v2   within 16 u_T (a mass ratio: two masses and a division);
//   dt       within 16 eps_T (masses, reduced mass, a square root, pi and two
//            divisions, each rounded once);
//   gap      within 4 eps_T x + 16 u_T gap: the simulator places the centres
//            at x = edge/2 -+ distance/2 with edge = 4 (r1 + r2), so each
//            centre is rounded at ulp(x) <= 2 eps_T x, x = 2 (r1 + r2).
template <class T> class Collide : public ::testing::Test {};
TYPED_TEST_SUITE(Collide, testing::AllPrecisions, testing::PrecisionName);

TYPED_TEST(Collide, SetsUpTheDocumentedProblem) {
  using T = TypeParam;
  using std::abs;
  for (const char* end : {"overlap", "force"}) {
    const Case unequal{"0.5e-3", "1.5e-3", "2", "0.1", end, "3"};
    const CollideInput in = testing::collide_input(unequal, 50, PrecisionOf<T>::value);
    const CollideResult r = collide_in<T>(in);
    const reference::IndependentCollision x = reference::independent_collision(testing::documented_parameters<T>(in));
    const bin50 u = bin50(eps<T>()) / 2;
    EXPECT_LE(abs(r.m1 / x.setup.m1 - 1), 8 * u) << "m1 " << to_decimal(r.m1);
    EXPECT_LE(abs(r.m2 / x.setup.m2 - 1), 8 * u) << "m2 " << to_decimal(r.m2);
    EXPECT_LE(abs(r.v1 / x.setup.v1 - 1), 16 * u) << "v1 " << to_decimal(r.v1);
    EXPECT_LE(abs(r.v2 / x.setup.v2 - 1), 16 * u) << "v2 " << to_decimal(r.v2);
    EXPECT_LE(abs(r.time_step / x.dt - 1), 32 * u) << "dt " << to_decimal(r.time_step);
    const bin50 x_centre = 2 * (x.setup.r1 + x.setup.r2);
    EXPECT_LE(abs(r.gap - x.setup.gap), 8 * u * x_centre + 16 * u * x.setup.gap) << "gap " << to_decimal(r.gap);
  }
}

// The paper's pair in every precision: dt = t_c / N with t_c the closed
// form for m = (4/3) pi r^3 rho, r = 0.5 mm (collision_closed_form.hpp), to
// 16 eps_T as above.  Catches a wrong mass or a double-rounded constant in
// an extended-precision path.
template <class T> class TimeStep : public ::testing::Test {};
TYPED_TEST_SUITE(TimeStep, testing::AllPrecisions, testing::PrecisionName);

TYPED_TEST(TimeStep, IsTheClosedFormContactTimeOverN) {
  using T = TypeParam;
  CollideInput in;
  in.precision = PrecisionOf<T>::value;
  in.dt_divisor = "50";
  const CollideResult r = collide_in<T>(in);
  const bin50 m = reference::mass_of_sphere(bin50(from_decimal<T>("0.5e-3")), bin50(2000));
  const bin50 t_c = reference::underdamped_contact_time_overlap(bin50(m / 2), bin50(100000000), bin50(1));
  using std::abs;
  EXPECT_LE(abs(r.time_step * 50 / t_c - 1), 16 * bin50(eps<T>())) << to_decimal(r.time_step);
}

// The paper's pair (two smallest spheres, k = 1e8, gamma = 1, rho = 2000, no
// background): e = 0.804 and t_c = 0.2279 us to the paper's digits, at the
// collide command's default dt = t_c / 5000.
TEST(Restitution, PaperSmallestPairGivesThePapersNumbers) {
  const CollideResult r = collide(CollideInput{});
  EXPECT_NEAR(r.e, 0.804, 0.0005) << "e rounds to the paper's 0.804";
  EXPECT_NEAR(r.t_c * 1e6, 0.2279, 0.00005) << "t_c rounds to the paper's 0.2279 us";
}

// At the paper's own time step, t_c/50, and at t_c/100, the errors of the
// paper's pair (e about 3.4e-3 and 1.7e-3 off, docs/verification.md) stay
// below the same a-priori bounds as at the fine steps above: the step the
// paper ran at is covered by the bound, not only the converged limit.
TEST(Restitution, PaperPairAtThePapersTimeStepStaysWithinTheBounds) {
  const Case paper{"0.5e-3", "0.5e-3", "1", "0", "overlap"};
  for (int n : {50, 100}) {
    const testing::CollisionErrors m = testing::collision_errors<double>(paper, n);
    std::printf("paper pair N=%3d  e error %.3e (bound %.3e)  t_c error %.3e (bound %.3e)  max overlap error %.3e "
                "(bound %.3e)\n", n, m.e, m.e_bound, m.t_c, m.t_c_bound, m.max_overlap, m.overlap_bound);
    EXPECT_LE(m.e, m.e_bound) << "N = " << n;
    EXPECT_LE(m.t_c, m.t_c_bound) << "N = " << n;
    EXPECT_LE(m.max_overlap, m.overlap_bound) << "N = " << n;
  }
}

// With contact_end = force the spheres fly apart freely once the force is
// zero: the relative velocity when they separate (delta = 0) equals the one
// at the force end.  Without background dissipation nothing acts in
// between, so the two differ only by the linear interpolation of the two
// crossings, each within one step's velocity change: relative 2/N.  (The
// overlap-end law would keep a tensile dashpot force acting and lower the
// separation velocity by ~1 % for the paper's pair.)
TEST(Restitution, ForceEndSeparatesFreely) {
  CollideInput in;
  in.end = "force";
  const CollideResult r = collide(in);
  EXPECT_NEAR(r.e_separation / r.e, 1.0, 2.0 / 5000) << "e at force end " << r.e << ", at separation " << r.e_separation;
}

// For the paper's pair the first-order term dominates (equal masses, no
// background: the jump alignment enters only through t_start).  With
// err(N) = c1/N + c2/N^2 + O(N^-3), the observed order between N/2 and N is
//   p = log2(err(N/2)/err(N)) = 1 + log2((1 + 2a/N)/(1 + a/N)),  a = c2/c1,
// so |p - 1| <= log2((1 + 2|a|/N)/(1 + |a|/N)) (to O(N^-2); for a < 0 the
// same bound holds to first order in a/N).  c2 is bounded by the Verlet
// term of the convergence bound, |c2| <= (omega0 t_c)^2 (B_spring times
// N^2); c1 is taken from the finest run, c1 = N err(N) at N = 3200, which
// the O(1/N) term changes by less than 0.02 relative there.  The bound
// shrinks from 0.17 at N = 400 to 0.03 at N = 3200; it is failed by any
// loss of the first order (p near 0) or an accidental second order (p near 2).
TEST(Restitution, PaperPairIsFirstOrderInDt) {
  const Case paper{"0.5e-3", "0.5e-3", "1", "0", "overlap"};
  const std::vector<int> divisors{200, 400, 800, 1600, 3200};
  std::vector<double> error;
  for (int n : divisors) error.push_back(testing::collision_errors<double>(paper, n).e);
  const CollideInput in = testing::collide_input(paper, 1, Precision::double_);
  const reference::IndependentCollision x = reference::independent_collision(testing::documented_parameters<double>(in));
  const double omega0_t_c = double(x.omega0 * x.dt);  // divisor 1: dt = t_c
  const double a = omega0_t_c * omega0_t_c / (divisors.back() * error.back());
  for (std::size_t i = 1; i < divisors.size(); ++i) {
    const double n = divisors[i], order = std::log2(error[i - 1] / error[i]);
    const double bound = std::log2((1 + 2 * a / n) / (1 + a / n));
    std::printf("paper pair N=%4d  e error %.3e  observed order %.4f  (bound |p-1| <= %.3f)\n", divisors[i], error[i],
                order, bound);
    EXPECT_NEAR(order, 1.0, bound);
  }
}

}  // namespace test_restitution
}  // namespace veridem
