// The Hertzian spring (contact/effects/hertz_spring.hpp), the effect added to
// prove that the effect list is the single source of truth: its undamped
// head-on collision against the closed form of reference/hertz_collision.hpp,
// whose inputs (masses, reduced radius, approach speed) are computed here from
// the documented parameters, never read from the simulator.
//
// Tolerances:
// - t_c: velocity Verlet's phase error for an oscillator of angular frequency
//   omega is (omega dt)^2 / 24 per unit phase (second order).  Hertz's
//   omega^2 = (df/d delta) / m_red grows from 0 at contact to its largest
//   value omega_max^2 = 2 E* sqrt(R* delta_max) / m_red at delta_max, so the
//   relative error of t_c is at most (omega_max dt)^2 / 24; the bound asserted
//   is that plus the crossing interpolation (the overlap is linear in t to
//   O(t^(7/2)) at the contact's ends, so it adds less than u: 0 here) and the
//   round-off floor F_T = sqrt(steps) eps_T x / delta_max of the restitution
//   tests (test_restitution.cpp).
// - e: without dissipation the exact e is 1; velocity Verlet is time-
//   reversible and conserves a shadow energy that equals the true energy
//   where the force vanishes (before and after the contact), so e = 1 up to
//   the crossing interpolation and round-off: the same bound as t_c, which is
//   far looser than what is observed (printed), and first-order or O(1) errors
//   (a lost factor in the potential, a sign) exceed it by orders of magnitude.
#include "reference/hertz_collision.hpp"
#include "support/precisions.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/protocol/collision.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace veridem {
namespace test_hertz {

using Hertz = HertzModel;

struct HertzPair {
  const char* r1;
  const char* r2;
  const char* effective_modulus;
  const char* v0;
};

struct Errors {
  double t_c, e, bound;
};

// A head-on collision of `pair` at dt = t_c / divisor: the oracle's inputs,
// in 50 digits, from the documented parameters, and the simulated collision
// set up from the same decimal text.
template <class T> struct HertzProblem {
  reference::Real r1, r2, m_red, omega_max;  // omega_max^2 = 2 E* sqrt(R* delta_max) / m_red
  reference::HertzCollision<reference::Real> exact;
  CollisionSetup<T> setup;
  typename Hertz::template Params<T> params;
};

template <class T> HertzProblem<T> hertz_problem(const HertzPair& pair, int divisor) {
  using reference::Real;
  const Real r1(pair.r1), r2(pair.r2), E(pair.effective_modulus), v0(pair.v0), rho(2000);
  const Real pi = boost::math::constants::pi<Real>();
  const Real m1 = 4 * pi * r1 * r1 * r1 * rho / 3, m2 = 4 * pi * r2 * r2 * r2 * rho / 3;
  const reference::HertzCollision<Real> exact = reference::hertz_collision(E, r1, r2, m1, m2, v0);
  const Real reduced_radius = r1 * r2 / (r1 + r2), m_red = m1 * m2 / (m1 + m2);

  CollisionSetup<T> c;
  c.r1 = from_decimal<T>(pair.r1), c.r2 = from_decimal<T>(pair.r2);
  c.m1 = sphere_volume(c.r1) * T(2000), c.m2 = sphere_volume(c.r2) * T(2000);
  const T speed = from_decimal<T>(pair.v0);
  c.v1 = speed * c.m2 / (c.m1 + c.m2), c.v2 = -speed * c.m1 / (c.m1 + c.m2);
  c.dt = T(exact.t_c) / divisor;
  c.gap = speed * T(exact.t_c) * 3 / 10 + speed * c.dt / 3;  // contact starts a third of a step into a step
  const T modulus = from_decimal<T>(pair.effective_modulus);
  const auto params = model_parameters<Hertz, T>([&](std::string_view, std::string_view) { return modulus; });
  return {r1, r2, m_red, sqrt(2 * E * sqrt(reduced_radius * exact.max_overlap) / m_red), exact, c, params};
}

template <class T> Errors hertz_errors(const HertzPair& pair, int divisor) {
  using reference::Real;
  const HertzProblem<T> x = hertz_problem<T>(pair, divisor);
  const CollisionMeasurement<T> m = measure_collision<Hertz>(x.setup, x.params, T(10 * x.exact.t_c));
  const double dt = double(x.exact.t_c) / divisor;
  const double floor = std::sqrt(double(m.steps)) * double(eps<T>()) * double(2 * (x.r1 + x.r2) / x.exact.max_overlap);
  return {std::abs(double(Real(m.t_c) / x.exact.t_c - 1)), std::abs(double(m.e) - 1),
          std::pow(double(x.omega_max) * dt, 2) / 24 + floor};
}

// Unequal radii (w = 3, as in the paper), two moduli and speeds.
const HertzPair pairs[] = {{"0.5e-3", "1.5e-3", "7e10", "1"}, {"1e-3", "1e-3", "1e8", "0.1"}, {"0.7e-3", "1.2e-3", "1e9", "10"}};

template <class T> class HertzCollisionTest : public ::testing::Test {};
using WideEnough = ::testing::Types<double, long double, float128, bin50>;
TYPED_TEST_SUITE(HertzCollisionTest, WideEnough, testing::PrecisionName);

TYPED_TEST(HertzCollisionTest, ContactTimeAndRestitutionMatchTheClosedForm) {
  for (const HertzPair& pair : pairs)
    for (int divisor : {50, 400}) {
      const Errors err = hertz_errors<TypeParam>(pair, divisor);
      EXPECT_LE(err.t_c, err.bound) << pair.r1 << " + " << pair.r2 << ", E* " << pair.effective_modulus << ", N " << divisor;
      EXPECT_LE(err.e, err.bound) << pair.r1 << " + " << pair.r2 << ", E* " << pair.effective_modulus << ", N " << divisor;
      std::printf("%s + %s m, E* %s, v0 %s, N %d: t_c error %.3g, e error %.3g, bound %.3g\n", pair.r1, pair.r2,
                  pair.effective_modulus, pair.v0, divisor, err.t_c, err.e, err.bound);
    }
}

// The Hertzian potential energy against the work of its force, through the
// dynamics: over an undamped collision E = E_kin + E_el (the snapshot's,
// observables/snapshot.hpp) is conserved up to velocity Verlet's energy
// error.  Velocity Verlet conserves the shadow energy H + dt^2 H2 with
// H2 = V'' v^2 / 12 - |V'|^2 / (24 m_red) (Hairer, Lubich & Wanner,
// "Geometric Numerical Integration", IX.8) up to O(dt^4), and H2 = 0 in
// free flight (V' = V'' = 0 at delta = 0 for Hertz), so E_n - E_0 = -dt^2 H2.
// With V'' <= k_max = m_red omega_max^2, v <= v0 and, at the peak,
// f_max = (5/4) m_red v0^2 / delta_max (since (2/5) f_max delta_max =
// m_red v0^2 / 2) and omega_max^2 = (3/2) f_max / (m_red delta_max):
//   |E_n - E_0| / E_0 <= (1/6 + 1/12 * (25/16)(8/15)) (omega_max dt)^2
//                      < 0.24 (omega_max dt)^2;
// asserted: (omega_max dt)^2 / 2 (the O(dt^4) remainder inside the factor
// 2) plus the round-off floor.  A potential that is not the integral of
// the force (e.g. f delta / 2) is off by 25 % at the peak.
template <class T> class HertzEnergy : public ::testing::Test {};
TYPED_TEST_SUITE(HertzEnergy, WideEnough, testing::PrecisionName);

TYPED_TEST(HertzEnergy, KineticPlusElasticIsConservedThroughAnUndampedCollision) {
  using T = TypeParam;
  for (const HertzPair& pair : pairs) {
    const HertzProblem<T> x = hertz_problem<T>(pair, 100);
    Simulation<Hertz, T> sim(collision_system(x.setup), x.params, x.setup.dt);
    auto energy = [&] {
      const Snapshot<T> s = snapshot(sim);
      return double(s.kinetic_energy + s.elastic_energy);
    };
    const double e0 = energy();
    double largest = 0;
    const int steps = 150;  // the approach (30.3 steps), the contact (100), beyond
    for (int n = 0; n < steps; ++n) {
      sim.step();
      largest = std::max(largest, std::abs(energy() - e0) / e0);
    }
    const double floor = std::sqrt(double(steps)) * double(eps<T>()) * double(2 * (x.r1 + x.r2) / x.exact.max_overlap);
    const double bound = std::pow(double(x.omega_max) * double(x.setup.dt), 2) / 2 + floor;
    EXPECT_LE(largest, bound) << pair.r1 << " + " << pair.r2 << ", E* " << pair.effective_modulus;
    EXPECT_TRUE(snapshot(sim).contacts == 0) << "the run must end after the contact";
    std::printf("%s + %s m, E* %s: max |E - E0| / E0 = %.3g, bound %.3g\n", pair.r1, pair.r2, pair.effective_modulus,
                largest, bound);
  }
}

}  // namespace test_hertz
}  // namespace veridem
