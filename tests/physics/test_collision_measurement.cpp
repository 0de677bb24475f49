// The collision measurement (protocol/collision.hpp) where its
// interpolation of the crossings decides the result.  The a-priori bounds
// of the restitution tests are first order in dt (the dashpot's jumps), so
// they cannot see a crossing taken at a whole step; an elastic pair can:
// there the only first-order effects are the crossings themselves.
//
// An elastic pair (no dashpot, no background) in contact is a harmonic
// oscillator in the overlap, and velocity Verlet advances its phase by
// theta per step with sin(theta / 2) = omega0 dt / 2 (omega0^2 = k / m_red):
// the half period in contact is pi dt / theta, not pi / omega0
// (relatively (omega0 dt)^2 / 24 shorter).  What remains of the measured
// t_c - pi dt / theta comes from the two crossing steps, in which the force
// switches on or off inside a step:
//   - the step misses or gains a force of at most k u dt (u the approach
//     speed) over at most dt: a velocity change of at most omega0^2 u dt^2,
//     a position change of at most omega0^2 u dt^3, so the crossing moves
//     by at most omega0^2 dt^3;
//   - the linear interpolation of the overlap across the crossing step errs
//     by at most delta'' dt^2 / 8 <= omega0^2 u dt^3 / 8 in overlap, i.e.
//     omega0^2 dt^3 / 8 in time.
// Both crossings together: (9/4) omega0^2 dt^3, relative to t_c = pi /
// omega0 less than (omega0 dt)^3.  Round-off: the floor F_T of
// property/restitution_bound.hpp, sqrt(N) eps x / delta_max.
//
// Taking a crossing at the first step past it instead would move t_c by up
// to one step, 1/N relative: 5e-3 at N = 200 against a bound of 5e-6.  So
// the spheres start at several phases of the step grid (the usual set-up
// puts the start on a step, where no interpolation is needed).
#include "veridem/contact/effects/linear_spring.hpp"
#include "veridem/contact/model.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/protocol/collision.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace veridem {
namespace test_collision_measurement {

constexpr double k = 1e8, density = 2000, u = 1;  // approach speed [m/s]
const double pi = veridem::pi<double>();

double sphere_mass(double r) { return 4 * pi * r * r * r * density / 3; }

struct Measured {
  CollisionMeasurement<double> m;
  double omega0, dt, floor;
};

// Spheres of radii r1, r2 approaching at u with zero total momentum, meeting
// after (60 + phase) steps of dt = (pi / omega0) / n.
Measured collide(double r1, double r2, int n, double phase) {
  const double m1 = sphere_mass(r1), m2 = sphere_mass(r2), m_red = m1 * m2 / (m1 + m2);
  const double omega0 = std::sqrt(k / m_red), dt = pi / omega0 / n;
  CollisionSetup<double> c{r1, r2, m1, m2, (60 + phase) * dt * u, u * m2 / (m1 + m2), -u * m1 / (m1 + m2), dt};
  const auto params = make_params<SpringModel>(k, 0.0, 0.0);
  const auto m = measure_collision<SpringModel>(c, params, 2 * pi / omega0);
  const double delta_max = u / omega0, position = 2 * (r1 + r2);
  return {m, omega0, dt, std::sqrt(double(n)) * std::numeric_limits<double>::epsilon() * position / delta_max};
}

TEST(CollisionMeasurement, ElasticContactTimeIsTheVerletHalfPeriodAtAnyPhaseOfTheSteps) {
  for (double r2 : {0.5e-3, 1.2e-3, 1.5e-3})
    for (int n : {200, 1600})
      for (double phase : {0.1, 0.25, 0.5, 0.75, 0.9}) {
        const Measured x = collide(0.5e-3, r2, n, phase);
        const double w = x.omega0 * x.dt, theta = 2 * std::asin(w / 2), t_c = pi / x.omega0;
        const double verlet_half_period = pi * x.dt / theta;
        const double error = std::abs(x.m.t_c - verlet_half_period) / t_c, bound = w * w * w + x.floor;
        EXPECT_LE(error, bound) << "r2 " << r2 << " N " << n << " phase " << phase;
        if (phase == 0.5)
          std::printf("  r2 %.1e m, N %4d: |t_c - pi dt/theta| / t_c = %.1e (bound %.1e); t_c / (pi/omega0) - 1 = %.2e\n", r2,
                      n, error, bound, x.m.t_c / t_c - 1);
      }
}

// With the overlap end and no background the contact ends when the spheres
// separate, so e and e_separation are the same crossing's rate: equal bit
// for bit (a measurement that took e elsewhere than at the interpolated
// end would differ).
TEST(CollisionMeasurement, OverlapEndGivesEqualEAndSeparationE) {
  for (double r2 : {0.5e-3, 1.5e-3})
    for (double phase : {0.1, 0.5, 0.9}) {
      const Measured x = collide(0.5e-3, r2, 200, phase);
      EXPECT_EQ(x.m.e, x.m.e_separation) << "r2 " << r2 << " phase " << phase;
    }
}

}  // namespace test_collision_measurement
}  // namespace veridem
