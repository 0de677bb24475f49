// Time steps at the stability limit (contact/time_step.hpp).  The scene
// check compares dt with 2 / omega0 of the lightest PAIR; velocity Verlet is
// stable for a linear system while dt < 2 / omega_max, omega_max the
// fastest mode of the whole network, which in a packing is faster than one
// pair's.  So: just below the pair limit is accepted and an isolated pair
// runs; at or above it is refused; and a network whose fastest mode is above
// the limit the check allows is stopped by the run guard instead.
#include "hard/hard_support.hpp"
#include "support/precisions.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace veridem {
namespace test_time_step_limit {

using hard::Spring;

template <class T> class TimeStepLimit : public ::testing::Test {};
TYPED_TEST_SUITE(TimeStepLimit, testing::AllPrecisions, testing::PrecisionName);

template <class T> T sphere_mass(const T& r) { return sphere_volume(r) * hard::density<T>(); }
template <class T> typename Spring::template Params<T> spring() { return make_params<Spring>(hard::stiffness<T>(), T(0), T(0)); }

// The refusal of scene/load_scene.cpp and protocol/starting_point.hpp (its
// message is tested in tests/unit/test_scene_errors.cpp, "unstable time step").
TYPED_TEST(TimeStepLimit, JustBelowThePairLimitIsAcceptedAtAndAboveRefused) {
  using T = TypeParam;
  const T m = sphere_mass(T(1) / 1000);
  const T limit = verlet_stability_limit(reduced_mass(m, m), hard::stiffness<T>());
  auto problem = [&](const T& dt) {
    return resolve_time_step<typename Spring::contact_law>(std::optional<T>(dt), std::optional<T>(), m, spring<T>().contact).problem;
  };
  EXPECT_EQ(problem(T(999) / 1000 * limit), TimeStepProblem::none);
  EXPECT_EQ(problem(limit), TimeStepProblem::unstable);
  EXPECT_EQ(problem(T(1001) / 1000 * limit), TimeStepProblem::unstable);
}

// A periodic chain of 4 spheres (r = 1 mm) along x, every contact
// compressed by delta0 = r / 100, excited in its fastest mode: displacements
// u_i = (-1)^i q, overlaps delta0 +- 2q, m q'' = -4 k q, so
// omega_max = sqrt(4 k / m) = sqrt(2) omega0 of a pair (m_red = m / 2).
template <class T> System<T> chain(const T& v0) {
  const T r = T(1) / 1000, delta0 = r / 100, spacing = 2 * r - delta0, L = 4 * spacing;
  std::vector<Vec3<T>> x, v;
  for (int i = 0; i < 4; ++i) {
    x.emplace_back(spacing * (T(i) + T(1) / 2), L / 2, L / 2);
    v.emplace_back(i % 2 == 0 ? v0 : T(-v0), T(0), T(0));
  }
  return hard::spheres<T>(L, std::vector<T>(4, r), x, v);
}

// Velocity Verlet conserves E_mod = (m/2) q'^2 + (m omega^2 / 2) q^2 (1 - omega^2 h^2 / 4)
// exactly for a linear mode, so |q| <= q'(0) / (omega sqrt(1 - omega^2 h^2 / 4))
// while omega h < 2.  At h = 0.99 * 2 / omega_max the bound is 7.1 q'(0) / omega:
// v0 is chosen so that 2 |q| stays below delta0 / 2 and no contact opens.
// Asserted: every overlap stays within delta0 +- 2 q_bound for 20000 steps
// (round-off: the positions carry eps L ~ 2e-18 m in double against
// q_bound ~ 2.5e-6 m; the slack 1e-6 covers its random walk).
template <class T> void just_below_the_network_limit_is_stable() {
  const T r = T(1) / 1000, delta0 = r / 100, m = sphere_mass(r);
  using std::sqrt;
  const T omega = sqrt(4 * hard::stiffness<T>() / m), h = T(99) / 100 * 2 / omega;
  const T shrink = sqrt(1 - omega * omega * h * h / 4);
  const T v0 = delta0 * omega * shrink / 4, q_bound = v0 / (omega * shrink);
  Simulation<Spring, T> sim(chain(v0), spring<T>(), h);
  double deepest = 0;
  for (int n = 0; n < 20000; ++n) {
    sim.step();
    int contacts = 0;
    for_each_contact<Spring>(sim.system(), sim.cells(), sim.params(),
                             [&](std::size_t, std::size_t, const Vec3<T>&, const PairGeometry<T>& g, const T&) {
                               ++contacts;
                               using std::abs;
                               deepest = std::max(deepest, double(abs(g.overlap - delta0) / (2 * q_bound)));
                             });
    ASSERT_EQ(contacts, 4) << "step " << n;
  }
  std::printf("[%s] chain at 0.99 of its own limit: max |delta - delta0| = %.6f of the E_mod bound\n",
              std::string(precision_name<T>()).c_str(), deepest);
  EXPECT_LE(deepest, 1 + 1e-6);
  EXPECT_GT(deepest, 0.5) << "the fastest mode was not excited";
}

TEST(TimeStepLimit, ChainJustBelowItsOwnLimitIsStableInDouble) { just_below_the_network_limit_is_stable<double>(); }
TEST(TimeStepLimit, ChainJustBelowItsOwnLimitIsStableInFloat128) { just_below_the_network_limit_is_stable<float128>(); }

// The same chain at 0.99 of the PAIR limit, which the scene check accepts:
// omega_max h = 0.99 * 2 sqrt(2) = 2.80 > 2, so the mode grows by
// |lambda| = 5.7 per step (lambda + 1/lambda = 2 - omega^2 h^2) until the
// contacts open (2 q > delta0, within a step of the start at 2 q = delta0 / 2);
// then the spheres collide through the kink with h far beyond their own
// stability, energy is pumped in at every collision and the run goes
// chaotic, with a path that depends on the precision's round-off.  Asserted:
// the guard stops the run, naming an overlap beyond the limit, before the
// 1000-step stage ends (measured: step 21, 43, 51, 94, 138 in float, double,
// long double, float128, bin50).
TYPED_TEST(TimeStepLimit, ANetworkFasterThanThePairLimitIsStoppedByTheGuard) {
  using T = TypeParam;
  const T r = T(1) / 1000, m = sphere_mass(r);
  using std::sqrt;
  const T pair_limit = verlet_stability_limit(reduced_mass(m, m), hard::stiffness<T>());
  const T h = T(99) / 100 * pair_limit, omega = sqrt(4 * hard::stiffness<T>() / m);
  Simulation<Spring, T> sim(chain(T(r / 400 * omega)), spring<T>(), h);
  const std::string message = hard::guarded_run(sim, hard::run_stage(to_decimal(T(1000 * h))));
  ASSERT_EQ(message.rfind("run stopped at step ", 0), 0u) << message;
  EXPECT_LT(std::stoi(message.substr(20)), 1000) << message;
  EXPECT_NE(message.find("the smaller centre is inside the larger sphere"), std::string::npos) << message;
  std::printf("[%s] %s\n", std::string(precision_name<T>()).c_str(), message.c_str());
}

// An isolated pair at 0.999 of its limit collides and separates (the
// contact lasts about 1.6 steps), with the guard silent.
TYPED_TEST(TimeStepLimit, AnIsolatedPairJustBelowTheLimitRuns) {
  using T = TypeParam;
  const T r = T(1) / 1000, m = sphere_mass(r);
  const T h = T(999) / 1000 * verlet_stability_limit(reduced_mass(m, m), hard::stiffness<T>());
  Simulation<Spring, T> sim(hard::approaching_pair<T>(r, r / 100, T(1) / 10), spring<T>(), h);
  EXPECT_EQ(hard::guarded_run(sim, hard::run_stage(to_decimal(T(2000 * h)))), "");
  EXPECT_LT(sim.system().particles.velocity[0].x(), 0) << "the spheres bounced";
  EXPECT_GT(sim.system().particles.velocity[1].x(), 0);
}

}  // namespace test_time_step_limit
}  // namespace veridem
