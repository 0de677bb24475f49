// Over-damped contacts (eta >= omega0) in the guarded run loop, all five
// precisions.  (Against the exact collision: tests/property/
// test_collision_cases.cpp, double and float128.)  Two spheres, r = 1 mm,
// meet at w = 1 m/s with the spring and dashpot, eta = gamma / (2 m_red)
// = 3 omega0, and the zero-overlap end: the exact overlap
// delta(t) = (w / W) e^{-eta t} sinh(W t), W = sqrt(eta^2 - omega0^2), is
// positive for all t -- the pair never separates.  tc_divisor has no contact
// time to divide (refused, asserted), so dt = (pi / omega0) / 50 is given in
// seconds.  The half-step dashpot is stable while gamma h / m_red = 2 eta h
// < 2; here eta h = 3 pi / 50 = 0.19.  Asserted over 2000 steps: the guard is
// silent, and the pair is in contact at every step at which the exact
// overlap exceeds 100 u |x| (where the positions can resolve it; the slow
// mode decays as e^{-(eta - W) t}, to 6e-10 of the peak by the end).
#include "hard/hard_support.hpp"
#include "support/precisions.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace veridem {
namespace test_overdamped {

using SpringDashpot = SpringDashpotModel;

template <class T> class Overdamped : public ::testing::Test {};
TYPED_TEST_SUITE(Overdamped, testing::AllPrecisions, testing::PrecisionName);

TYPED_TEST(Overdamped, APairThreeTimesCriticallyDampedNeverSeparatesAndRunsStably) {
  using T = TypeParam;
  using std::exp;
  using std::sinh;
  using std::sqrt;
  const T r = T(1) / 1000, w = 1;
  const System<T> s = hard::approaching_pair<T>(r, T(0), w / 2);  // touching at t = 0
  const T m_red = reduced_mass(s.particles.mass[0], s.particles.mass[1]);
  const T omega0 = sqrt(hard::stiffness<T>() / m_red), eta = 3 * omega0, W = sqrt(eta * eta - omega0 * omega0);
  const auto p = make_params<SpringDashpot>(hard::stiffness<T>(), T(2 * m_red * eta), T(0));
  const TimeStep<T> by_divisor = resolve_time_step<typename SpringDashpot::contact_law>(
      std::optional<T>(), std::optional<T>(50), s.particles.mass[0], p.contact);
  EXPECT_EQ(by_divisor.problem, TimeStepProblem::overdamped);
  const T h = pi<T>() / omega0 / 50;
  Simulation<SpringDashpot, T> sim(s, p, h);
  const T u = std::numeric_limits<T>::epsilon() / 2, resolvable = 100 * u * sim.system().particles.position[1].x();
  int checked = 0;
  for (int n = 1; n <= 2000; ++n) {
    ASSERT_EQ(hard::guarded_run(sim, hard::run_stage(to_decimal(h))), "") << "step " << n;
    const T t = sim.system().time, exact = w / W * exp(-eta * t) * sinh(W * t);
    if (exact <= resolvable) continue;
    ++checked;
    int contacts = 0;
    for_each_contact<SpringDashpot>(sim.system(), sim.cells(), sim.params(),
                                    [&](std::size_t, std::size_t, const Vec3<T>&, const PairGeometry<T>&, const T&) { ++contacts; });
    ASSERT_EQ(contacts, 1) << "step " << n << ": separated, exact overlap " << double(exact);
  }
  std::printf("[%s] in contact at all %d steps where the exact overlap is resolvable\n",
              std::string(precision_name<T>()).c_str(), checked);
  EXPECT_GT(checked, 100);
}

}  // namespace test_overdamped
}  // namespace veridem
