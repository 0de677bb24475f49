// Long undamped runs: bounded energy error, no drift.  tests/physics/
// test_energy.cpp checks second order and no drift over 20000 steps; this
// runs the same kind of system, a persistent jittered FCC network of 32
// spheres (the force is smooth, so velocity Verlet's energy error is a
// bounded O(h^2) oscillation with no secular term), at h = P / 20 for 1e5
// steps (default) and 1e7 steps (slow).  E = E_kin + E_el is sampled every
// 100 steps; e = E / E_0 - 1.  Asserted:
//   * the network persists (6 N contacts at every sample);
//   * no drift: the least-squares slope b of e over the run (e = a + b t /
//     t_end) is at most A / 20, A = max |e - fit|, the criterion of
//     test_energy.cpp (derived there: quasi-periodic components up to
//     t_end / 20 give |b| ~ A P_s / t_end; a drift grows linearly);
//   * bounded: max |e| over the whole run is at most twice max |e| over its
//     first tenth, plus the round-off random walk 4 sqrt(n) eps E-scale
//     (test_energy.cpp: ~1e-11 at n = 2e4 in double, so ~2e-10 at 1e7,
//     against A ~ 1e-6): an error that grew with time would break it.
#include "hard/hard_support.hpp"
#include "physics/physics_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace veridem {
namespace test_long_undamped_run {

void long_run(long steps) {
  using T = double;
  const System<T> s = physics::build_fcc<T>(physics::FccRecipe{{2, 2, 2}, 20, 2, 1, 150, 11});
  const T h = 2 * pi<T>() / physics::omega_bound(s, hard::stiffness<T>()) / 20;
  Simulation<hard::Spring, T> sim(s, make_params<hard::Spring>(hard::stiffness<T>(), T(0), T(0)), h);
  const long every = 100;
  std::vector<double> e;
  const Snapshot<T> first = snapshot(sim);
  const double E0 = first.kinetic_energy + first.elastic_energy;
  for (long n = 0; n <= steps; ++n) {
    if (n % every == 0) {
      const Snapshot<T> x = snapshot(sim);
      ASSERT_EQ(x.contacts, 6 * s.particles.size()) << "step " << n;
      e.push_back((x.kinetic_energy + x.elastic_energy) / E0 - 1);
    }
    if (n < steps) sim.step();
  }
  const double count = double(e.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t n = 0; n < e.size(); ++n) {
    const double x = double(n) / (count - 1);
    sx += x, sy += e[n], sxx += x * x, sxy += x * e[n];
  }
  const double b = (count * sxy - sx * sy) / (count * sxx - sx * sx), a = (sy - b * sx) / count;
  double amplitude = 0, early = 0, all = 0;
  for (std::size_t n = 0; n < e.size(); ++n) {
    amplitude = std::max(amplitude, std::abs(e[n] - a - b * double(n) / (count - 1)));
    all = std::max(all, std::abs(e[n]));
    if (n < e.size() / 10) early = std::max(early, std::abs(e[n]));
  }
  const double walk = 4 * std::sqrt(double(steps)) * std::numeric_limits<double>::epsilon();
  std::printf("%ld steps: max |e| = %.3e (first tenth %.3e), slope b = %.3e, amplitude A = %.3e, |b|/A = %.2e\n", steps,
              all, early, b, amplitude, std::abs(b) / amplitude);
  EXPECT_LE(std::abs(b), amplitude / 20);
  EXPECT_LE(all, 2 * early + walk);
}

TEST(LongUndampedRun, HundredThousandSteps) { long_run(100000); }
TEST(LongUndampedRun, TenMillionSteps) { long_run(10000000); }

}  // namespace test_long_undamped_run
}  // namespace veridem
