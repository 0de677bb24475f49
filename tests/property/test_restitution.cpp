// The measured restitution coefficient and contact time of a head-on
// collision converge to the exact two-body solution (reference/) as dt
// shrinks, for any radius pair, damping, background dissipation and contact
// end, in every precision.
//
// What is asserted (docs/verification.md, "Restitution"): at N = 200 and
// at N = 1600 (dt = t_c / N) the errors stay below an a-priori bound that
// shrinks with dt:
//   |e/e_exact - 1| <= B_jump + B_lag + B_spring + F_T,   |t_c/t_c_exact - 1| <= 2/N + F_T
// - B_jump = gamma dt / m_red (1 + 1/e): the dashpot force jumps on when
//   the contact starts and off when it ends, inside a step; at each jump at
//   most one step's dashpot impulse gamma u dt lands on the wrong side
//   (u = approach speed at the start, e u at the end), relative to the
//   outgoing relative momentum m_red e u;
// - B_lag = gamma_b dt / m_light: the background force sees the half-step
//   velocity, a lag of dt/2 in a velocity that relaxes at rate gamma_b/m;
// - B_spring = (pi/N)^2 = (omega0 dt)^2: the second-order phase error of the
//   Verlet oscillator;
// - 2/N for t_c: the two crossing times are interpolated linearly across a
//   step in which the force has a kink, each to within dt;
// - F_T, the round-off floor: an overlap delta is the difference of
//   positions of size x = 2 (r1 + r2), so each force carries a relative
//   error eps_T x / delta_max; over the N steps of a contact these add like a
//   random walk: F_T = sqrt(N) eps_T x / delta_max.
// The bound is first order in dt, so a bug that breaks convergence, or any
// O(1) error, fails it; the paper's pair is checked much more tightly below.
#include "reference/collision_closed_form.hpp"
#include "reference/two_body_collision.hpp"
#include "support/precisions.hpp"
#include "veridem/protocol/collide.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdio>

namespace veridem {
namespace {

struct Case {
  std::string r1, r2, gamma, gamma_b, end;
};

std::string describe(const Case& c) {
  return "r1=" + c.r1 + " r2=" + c.r2 + " gamma=" + c.gamma + " gamma_b=" + c.gamma_b + " end=" + c.end;
}

// So that rapidcheck prints a failing case (found by argument-dependent lookup).
void showValue(const Case& c, std::ostream& os) { os << describe(c); }

struct Measured {
  double e_error, t_c_error, relative_floor, e_bound, t_c_bound;
};

// v0 = 10 m/s: the largest overlap is about 1e-3 of the smaller radius, as in
// the paper's dense packings.
template <class T> Measured measure(const Case& c, int divisor) {
  CollideInput in;
  in.r1 = c.r1, in.r2 = c.r2, in.gamma = c.gamma, in.gamma_b = c.gamma_b, in.end = c.end;
  in.v0 = "10";
  in.dt_divisor = std::to_string(divisor);
  in.precision = PrecisionOf<T>::value;
  const CollideResult r = collide_in<T>(in);
  reference::CollisionSetup s;
  s.r1 = r.r1, s.r2 = r.r2, s.m1 = r.m1, s.m2 = r.m2, s.k = r.k, s.gamma = r.gamma, s.gamma_b = r.gamma_b;
  s.gap = r.gap, s.v1 = r.v1, s.v2 = r.v2;
  s.end = (c.end == "force" && r.gamma > 0) ? reference::ContactEnd::force : reference::ContactEnd::overlap;
  const reference::CollisionResult x = reference::collide(s);
  const double position = double(2 * (r.r1 + r.r2));
  const double floor = std::sqrt(double(divisor)) * double(eps<T>()) * position / double(x.max_overlap);
  const double dt = double(r.time_step), m_red = double(r.m1 * r.m2 / (r.m1 + r.m2));
  const double m_light = double(r.m1 < r.m2 ? r.m1 : r.m2), e = double(x.e);
  const double jump = double(r.gamma) * dt / m_red * (1 + 1 / e);
  const double lag = double(r.gamma_b) * dt / m_light;
  const double spring = std::pow(pi<double>() / divisor, 2);
  return {std::abs(r.e / e - 1), std::abs(r.t_c / double(x.t_c) - 1), floor, jump + lag + spring + floor,
          2.0 / divisor + floor};
}

template <class T> void check_convergence(const Case& c, std::initializer_list<int> divisors = {200, 1600}) {
  for (int n : divisors) {
    const Measured m = measure<T>(c, n);
    RC_LOG() << describe(c) << " in " << precision_name<T>() << " N=" << n << ": e error " << m.e_error << " (bound "
             << m.e_bound << "), t_c error " << m.t_c_error << " (bound " << m.t_c_bound << ")\n";
    RC_ASSERT(m.e_error <= m.e_bound);
    RC_ASSERT(m.t_c_error <= m.t_c_bound);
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

// The time step is t_c / N with t_c the closed form of reference/ for this
// pair: to 16 eps_T (masses, reduced mass, a square root, pi and two
// divisions, each rounded once).  Catches a wrong mass or a double-rounded
// constant in an extended-precision path.
template <class T> class TimeStep : public ::testing::Test {};
TYPED_TEST_SUITE(TimeStep, testing::AllPrecisions, testing::PrecisionName);

TYPED_TEST(TimeStep, IsTheClosedFormContactTimeOverN) {
  using T = TypeParam;
  CollideInput in;
  in.precision = PrecisionOf<T>::value;
  in.dt_divisor = "50";
  const CollideResult r = collide_in<T>(in);
  const bin50 m_red = r.m1 * r.m2 / (r.m1 + r.m2);
  const bin50 t_c = reference::underdamped_contact_time_overlap(m_red, r.k, r.gamma);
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

// For the paper's pair the first-order term dominates cleanly (equal
// masses, no background: the jump alignment enters only through t_start):
// the observed order between successive halvings of dt is 1 to within the
// O(dt^2) next term, which at N >= 200 changes it by less than 0.05.
TEST(Restitution, PaperPairIsFirstOrderInDt) {
  const Case paper{"0.5e-3", "0.5e-3", "1", "0", "overlap"};
  double previous = measure<double>(paper, 200).e_error;
  for (int n : {400, 800, 1600, 3200}) {
    const double error = measure<double>(paper, n).e_error;
    const double order = std::log2(previous / error);
    std::printf("paper pair N=%4d  e error %.3e  observed order %.3f\n", n, error, order);
    EXPECT_NEAR(order, 1.0, 0.05);
    previous = error;
  }
}

}  // namespace
}  // namespace veridem
