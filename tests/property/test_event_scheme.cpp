// The event scheme (Scheme::rk4_events, integrate/event_rk4.hpp) against the
// exact two-body solution (reference/two_body_collision.hpp) for the paper's
// smallest pair (r = 0.5 mm, rho = 2000 kg/m^3, k = 1e8 kg/s^2, gamma = 1 kg/s,
// gamma_b = 0.1 kg/s; docs/accuracy-cost.md): at the paper's dt = t_c/50 e
// and t_c are within 1e-5 (the target of docs/accuracy-cost.md) at every
// contact phase, and they converge at fourth order in every precision.
//
// The oracle is given exactly the simulated problem: the radii, masses,
// velocities and gap as precision T holds them, widened exactly to 50 digits.
//
// The a-priori bounds, h = dt, N = t_c/h, omega0^2 = k/m_red, eta = gamma/(2 m_red):
// - RK4 on the linear contact phase (eigenvalues of modulus omega0 when
//   underdamped) multiplies each mode per step by exp(lambda h)(1 + O(|lambda h|^5)/120),
//   so after the N steps of a contact the trajectory is off by
//   omega0 t_c (omega0 h)^4 / 120 of its amplitude (the phase error of a
//   step is (omega0 h)^5 / 120);
// - the end event is located on the cubic Hermite interpolant of a substep:
//   its overlap is off by h^4 max|delta''''| / 384 <= (omega0 h)^4 / 384 of the
//   amplitude (the start is located in free flight, where the interpolant of
//   the straight path is exact);
// - an overlap error d at the end moves t_end by d / |u_end| = d / (e u) with
//   amplitude u / omega, so relative to t_c:
//     B_tc = (omega0 h)^4 / (e omega t_c) (omega0 t_c / 120 + 1 / 384);
//   the rate at the end is off by the trajectory error, u omega0 t_c
//   (omega0 h)^4 / 120, and by the acceleration 2 eta e u (the dashpot, at
//   delta = 0) times the time shift:
//     B_e = omega0 t_c (omega0 h)^4 / (120 e) + 2 eta B_tc t_c;
// - both times (1 + omega0 h + 2/N): the next order of the step's error and
//   the two phase-dependent part-steps at the contact's start and end;
// - F_T, the round-off floor, as in property/restitution_bound.hpp:
//   sqrt(N) eps_T x / delta_max with x = 4 (r1 + r2), the box edge, above
//   every coordinate.
// The bounds shrink as h^4 while the measured errors stay within a factor of
// a few of them (printed), so an error of third order would fail them by
// N = 400: this is the convergence-order test.
#include "reference/two_body_collision.hpp"
#include "support/precisions.hpp"
#include "veridem/app/collide.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/pair_timescales.hpp"
#include "veridem/protocol/collision.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/run_stages.hpp"
#include "veridem/scene/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace veridem {
namespace test_event_scheme {

struct Errors {
  double e, t_c;              // |measured/exact - 1|
  double e_bound, t_c_bound;  // the a-priori bounds above, with F_T
};

// The paper's pair at dt = t_c/N, v0 = 10 m/s, the contact starting a
// fraction `phase` of a step after the third step; force_end: contact_end =
// force without background (SpringDashpotForceEndModel).
template <class T> Errors paper_pair(int n, const T& phase, bool force_end = false) {
  CollisionSetup<T> c;
  c.r1 = c.r2 = T(1) / 2000;
  c.m1 = c.m2 = sphere_volume(c.r1) * 2000;
  const T k = 100000000, gamma = 1, gamma_b = force_end ? T(0) : T(1) / 10;
  const T m_red = reduced_mass(c.m1, c.m2);
  c.dt = contact_duration(m_red, k, gamma) / n;
  c.v1 = 5;
  c.v2 = -5;
  c.gap = (3 + phase) * c.dt * 10;
  c.scheme = Scheme::rk4_events;
  const T bound = 200 * c.dt * n;
  const CollisionMeasurement<T> m =
      force_end ? measure_collision<SpringDashpotForceEndModel>(c, make_params<SpringDashpotForceEndModel>(k, gamma, gamma_b), bound)
                : measure_collision<PaperModel>(c, make_params<PaperModel>(k, gamma, gamma_b), bound);
  using reference::Real;
  const reference::CollisionSetup setup{Real(c.r1), Real(c.r2),  Real(c.m1), Real(c.m2), Real(k),
                                        Real(gamma), Real(gamma_b), Real(c.gap), Real(c.v1), Real(c.v2),
                                        force_end ? reference::ContactEnd::force : reference::ContactEnd::overlap};
  const reference::CollisionResult x = reference::TwoBodyCollision(setup).result(reference::TwoBodyCollision::Work::skip);
  const double h = double(c.dt), omega0 = std::sqrt(double(k / m_red)), eta = double(gamma / (2 * m_red));
  const double omega = std::sqrt(omega0 * omega0 - eta * eta), t_c = double(x.t_c), e = double(x.e);
  const double q = std::pow(omega0 * h, 4) * (1 + omega0 * h + 2.0 / n);
  const double t_c_bound = q / (e * omega * t_c) * (omega0 * t_c / 120 + 1.0 / 384);
  const double e_bound = omega0 * t_c * q / (120 * e) + 2 * eta * t_c_bound * t_c;
  const double floor = std::sqrt(double(n)) * double(eps<T>()) * double(4 * (c.r1 + c.r2)) / double(x.max_overlap);
  using std::abs;
  return {double(abs(Real(m.e) / x.e - 1)), double(abs(Real(m.t_c) / x.t_c - 1)), e_bound + floor, t_c_bound + floor};
}

template <class T> class EventScheme : public ::testing::Test {};
using WidePrecisions = ::testing::Types<double, long double, float128, bin50>;
TYPED_TEST_SUITE(EventScheme, WidePrecisions, testing::PrecisionName);

// 64 contact phases spanning one step, both contact ends.
TYPED_TEST(EventScheme, MeetsTheTargetAtEveryContactPhase) {
  using T = TypeParam;
  const int phases = 64;
  for (bool force_end : {false, true}) {
    double worst_e = 0, worst_t_c = 0;
    for (int i = 0; i < phases; ++i) {
      const Errors m = paper_pair<T>(50, (T(i) + T(1) / 2) / phases, force_end);
      EXPECT_LE(m.e, 1e-5) << "phase " << i;
      EXPECT_LE(m.t_c, 1e-5) << "phase " << i;
      EXPECT_LE(m.e, m.e_bound) << "phase " << i;
      EXPECT_LE(m.t_c, m.t_c_bound) << "phase " << i;
      worst_e = std::max(worst_e, m.e);
      worst_t_c = std::max(worst_t_c, m.t_c);
    }
    std::printf("%s, %s end, dt = t_c/50, %d phases: worst |e/e_exact - 1| = %.3e, |t_c/t_c_exact - 1| = %.3e\n",
                std::string(precision_name<T>()).c_str(), force_end ? "force" : "overlap", phases, worst_e, worst_t_c);
  }
}

template <class T> void check_fourth_order(std::initializer_list<int> divisors) {
  for (int n : divisors) {
    const Errors m = paper_pair<T>(n, T(3) / 10);
    std::printf("%s N=%4d: e error %.3e (bound %.3e), t_c error %.3e (bound %.3e)\n",
                std::string(precision_name<T>()).c_str(), n, m.e, m.e_bound, m.t_c, m.t_c_bound);
    EXPECT_LE(m.e, m.e_bound) << "N = " << n;
    EXPECT_LE(m.t_c, m.t_c_bound) << "N = " << n;
  }
}

TYPED_TEST(EventScheme, ConvergesAtFourthOrder) { check_fourth_order<TypeParam>({25, 50, 100, 200, 400}); }

// In float the round-off floor (F_T about 2e-3 at N = 25) lies above the truncation
// error at every stable dt: float is held to the floor, not to an order.
TEST(EventSchemeFloat, StaysWithinTheRoundOffFloor) { check_fourth_order<float>({25, 50}); }

// `veridem collide --scheme rk4_events` runs the event scheme: the paper's
// pair at dt = t_c/50 is within the target (the default velocity Verlet
// misses e by 3.4e-3 there).
TEST(EventSchemeCollide, IsSelectedByTheSchemeOption) {
  CollideInput in;
  in.dt_divisor = "50";
  in.scheme = "rk4_events";
  const CollideResult r = collide(in);
  const reference::CollisionResult x = reference::TwoBodyCollision(
      {r.r1, r.r2, r.m1, r.m2, r.k, r.gamma, r.gamma_b, r.gap, r.v1, r.v2, reference::ContactEnd::overlap})
                                           .result(reference::TwoBodyCollision::Work::skip);
  EXPECT_LE(std::abs(r.e / double(x.e) - 1), 1e-5);
  EXPECT_LE(std::abs(r.t_c / double(x.t_c) - 1), 1e-5);
  in.scheme = "rk4";
  EXPECT_THROW(collide(in), std::invalid_argument);
}

// An undamped pair (a law that does not read d delta/dt): the events still
// carry the overlap rate, so e is 1 to the bound of paper_pair's, (omega0 h)^4
// omega0 t_c / 120 (omega0 t_c = pi undamped) times its next-order factor,
// plus the floor (before, e was 0/0 = NaN: the rate was filled only for
// laws that read it).
TEST(EventSchemeCollide, MeasuresTheRestitutionOfAnUndampedPair) {
  CollideInput in;
  in.dt_divisor = "50";
  in.scheme = "rk4_events";
  in.gamma = "0";
  const CollideResult r = collide(in);
  const double omega0_h = pi<double>() / 50, n = 50;
  const double floor = std::sqrt(n) * eps<double>() * 4 * double(r.r1 + r.r2) / r.max_overlap;
  const double bound = std::pow(omega0_h, 4) * (1 + omega0_h + 2 / n) * pi<double>() / 120 + floor;
  ASSERT_TRUE(std::isfinite(r.e));
  EXPECT_LE(std::abs(r.e - 1), bound);
}

// A scene with [integrator] scheme = "rk4_events" runs its stages with the
// event scheme, also in a deforming box: 40 spheres randomised, compressed
// to 0.62 (contacts start and end every step) and relaxed; every stage ends
// as asked (a scheme that lost a contact's status or stalled in substeps
// would stop the run or miss the target).
TEST(EventSchemeScene, RunsEveryStage) {
  const std::string text = R"(seed = 5
[particles]
count = 40
density = 2000
radius = { distribution = "uniform", mean = 1e-3, width_ratio = 3 }
[box]
volume_fraction = 0.3
[effects]
linear_spring = { k = 1e8 }
normal_dashpot = { gamma = 1 }
background_dissipation = { gamma_b = 0.1 }
[time_step]
tc_divisor = 50
[integrator]
scheme = "rk4_events"
[[stages]]
type = "randomise"
speed = 1
duration = 2e-6
[[stages]]
type = "compress"
volume_fraction = 0.62
strain_rate = 5000
[[stages]]
type = "relax"
kinetic_to_elastic = 1e-2
max_duration = 1e-4
)";
  const Scene scene = parse_scene(text, "rk4.toml");
  ASSERT_EQ(scene.scheme, Scheme::rk4_events);
  Progress quiet(false);
  const StagedRun<double> run = run_scene_stages<double>(scene, quiet);
  ASSERT_EQ(run.records.size(), 3u);
  EXPECT_NEAR(run.records[1].series.back().volume_fraction, 0.62, 1e-3) << run.records[1].outcome;
  EXPECT_GT(run.records[1].series.back().coordination, 0) << "a packing at 0.62 has contacts";
  std::printf("compress: %s; relax: %s\n", run.records[1].outcome.c_str(), run.records[2].outcome.c_str());
}

}  // namespace test_event_scheme
}  // namespace veridem
