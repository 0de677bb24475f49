// The box strain of a deforming stage is computed from the stage's start
// and its step count (integrate/velocity_verlet.hpp, space/periodic_box.hpp
// strain_after_steps), not summed step by step.  Summed, every step added a
// rounding of the strain's size, so after n steps the error grew like n u
// (u the unit round-off): in float a compression from volume fraction 0.3
// to 0.6 over 2 000 steps ended at 0.60001.  From the step count, it is one
// product and one sum.
//
// Bound on the final volume fraction, u = eps / 2 of the precision, s the
// stage's strain per edge, n its steps (protocol/stage_schedule.hpp):
//   rate   = s / (n dt)              computed with 2 roundings (n dt, quotient)
//   strain = e0 + (n dt) rate        2 more (product, sum), e0 = 0 here
//   so strain = s (1 + theta), |theta| <= 4u (plus O(u^2)): off by 4u |s|;
//   L = L0 exp(strain): exp and the product, 2u relative, plus 4u |s| from
//   the strain; V = L^3: 3 (2u + 4u |s|) + 2u for the two products;
//   nu = V_solid / V: V_solid = sum of n_p volumes, each (4/3) pi r^3 with
//   5 roundings, summed with n_p - 1 more: <= (n_p + 4) u, and the quotient u.
//   |nu / nu_target - 1| <= (8 + 12 |s| + n_p + 5) u, and the target itself,
//   a decimal read into T, is off by u: (n_p + 14 + 12 |s|) u.
// The summed strain exceeded this for float: that is what the test guards.
#include "hard/hard_support.hpp"
#include "support/precisions.hpp"

#include "veridem/observables/snapshot.hpp"
#include "veridem/protocol/stage_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace veridem {
namespace test_box_strain {

template <class T> class BoxStrain : public ::testing::Test {};
TYPED_TEST_SUITE(BoxStrain, testing::AllPrecisions, testing::PrecisionName);

// n_p spheres of radius 1 mm on a simple cubic grid at volume fraction
// `fraction`, at rest (no contacts: only the box matters here).
template <class T> System<T> sparse_grid(int per_edge, const T& fraction) {
  using std::cbrt;
  const T r = T(1) / 1000;
  const T solid = T(per_edge * per_edge * per_edge) * sphere_volume(r);
  const T L = cbrt(solid / fraction), step = L / T(per_edge);
  std::vector<T> radii;
  std::vector<Vec3<T>> x, v;
  for (int i = 0; i < per_edge; ++i)
    for (int j = 0; j < per_edge; ++j)
      for (int k = 0; k < per_edge; ++k) {
        radii.push_back(r);
        x.emplace_back(step * (T(i) + T(1) / 2), step * (T(j) + T(1) / 2), step * (T(k) + T(1) / 2));
        v.emplace_back(T(0), T(0), T(0));
      }
  return hard::spheres<T>(L, radii, x, v);
}

TYPED_TEST(BoxStrain, CompressionEndsOnItsTargetToRoundOffWhateverTheStepCount) {
  using T = TypeParam;
  using std::abs;
  using std::exp;
  using std::log;
  const int per_edge = 4;  // 64 spheres; the box stays wider than 4 r_max
  const T start = T(3) / 10, target = T(6) / 10;
  for (const long steps_wanted : {2000L, 20000L}) {
    Simulation<hard::Spring, T> sim(sparse_grid<T>(per_edge, start), make_params<hard::Spring>(hard::stiffness<T>(), T(0), T(0)),
                                    T(1) / 1000000000);
    const T dt = sim.dt();
    // the rate that reaches the target in about steps_wanted steps
    const T strain = log(start / target) / 3, rate = abs(strain) / (T(steps_wanted) * dt);
    const StageSchedule<T> plan = compress_schedule(snapshot(sim).volume_fraction, target, rate, dt);
    sim.set_strain_rate(plan.strain_rate);
    const T nu0 = snapshot(sim).volume_fraction;
    T summed = 0;  // the strain as it was summed before, for the printout only
    for (std::size_t n = 0; n < plan.steps; ++n) {
      sim.step();
      summed += dt * plan.strain_rate.x();
    }
    const T reached = snapshot(sim).volume_fraction;
    const T summed_error = abs(nu0 / exp(3 * summed) / target - 1);
    const T u = std::numeric_limits<T>::epsilon() / 2;
    const T bound = (T(per_edge * per_edge * per_edge) + 14 + 12 * abs(strain)) * u;
    const T error = abs(reached / target - 1);
    std::printf("%s, %zu steps: |nu/0.6 - 1| = %.3g = %.3g u (bound %.3g u); summed step by step it would be %.3g u\n",
                precision_name<T>().data(), plan.steps, double(error), double(error / u), double(bound / u),
                double(summed_error / u));
    EXPECT_LE(error, bound) << plan.steps << " steps";
  }
}

// A pure-shear stage (protocol/stage_schedule.hpp, shear_schedule) ends
// with the deviatoric strain it was asked for: eq. (1) of the box's true
// strain E, computed here from the eigenvalue form
// sqrt(((E_x - E_y)^2 + (E_y - E_z)^2 + (E_z - E_x)^2) / 2), equals the
// stage's eps_dev, the x edge strains with the sign of the scene's rate and
// z against it, y not at all.  Bound: E_x = a (1 + theta) with a =
// eps_dev / sqrt(3), |theta| <= 6u (sqrt and quotient in the amplitude, the
// rate's product and quotient, the strain's product and sum), and eq. (1)
// here adds 6 roundings: 12u relative; 16u is stated.  At rates of
// +-1.2e4 1/s, so that the stage is about 2000 steps (no contacts: the
// rate does not matter to the box).
TYPED_TEST(BoxStrain, ShearEndsOnItsDeviatoricStrainWithTheRatesSign) {
  using T = TypeParam;
  using std::abs;
  using std::sqrt;
  const T deviatoric = T(4) / 100, u = std::numeric_limits<T>::epsilon() / 2;
  for (const T& rate : {T(12000), T(-12000)}) {
    Simulation<hard::Spring, T> sim(sparse_grid<T>(4, T(3) / 10), make_params<hard::Spring>(hard::stiffness<T>(), T(0), T(0)),
                                    T(1) / 1000000000);
    const StageSchedule<T> plan = shear_schedule(rate, deviatoric, sim.dt());
    sim.set_strain_rate(plan.strain_rate);
    for (std::size_t n = 0; n < plan.steps; ++n) sim.step();
    const Vec3<T> E = sim.system().box.strain;
    const T dxy = E.x() - E.y(), dyz = E.y() - E.z(), dzx = E.z() - E.x();
    const T reached = sqrt((dxy * dxy + dyz * dyz + dzx * dzx) / 2);
    EXPECT_LE(abs(reached / deviatoric - 1), 16 * u) << "rate " << double(rate) << ", " << plan.steps << " steps";
    EXPECT_EQ(E.x() > 0, rate > 0);
    EXPECT_EQ(E.z() > 0, rate < 0);
    EXPECT_EQ(E.y(), T(0));
  }
}

}  // namespace test_box_strain
}  // namespace veridem
