// The rules of the relaxation (relax/), which only decide how a static state
// is reached, so a final state alone cannot show them wrong:
//   - FIRE's update (relax/fire.hpp), step by step, against a second FIRE
//     written here from Bitzek et al. (2006) as docs/model.md,
//     "Relaxation", states it, on a system whose forces are a closed form;
//   - the equilibrium criterion r_F <= tau and r_K <= tau^2 at its edges.
#include "veridem/contact/effects/linear_spring.hpp"
#include "veridem/contact/model.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/relax/fire.hpp"
#include "veridem/relax/relax_to_equilibrium.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>

namespace veridem {
namespace test_relaxation_rules {

// ------------------------------------------------------------ the chain
// Four spheres of radius r on a periodic ring along x: neighbours i, i+1
// (mod 4) overlap by delta0 at rest, the other edges are wide enough that
// nothing else touches.  Only x moves; the force of a linear spring
// k * overlap pushes each neighbouring pair apart.
constexpr double radius = 1e-3, k = 1e8, density = 2000, overlap0 = 2e-5;  // overlap 1 % of the diameter
constexpr int n = 4;
const double pi = veridem::pi<double>();
const double spacing = 2 * radius - overlap0, Lx = n * spacing, L_side = 10 * radius;
const double mass = 4 * pi * radius * radius * radius * density / 3;

using Coordinates = std::array<double, n>;

Coordinates chain_forces(const Coordinates& x) {
  Coordinates f{};
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    double gap = x[j] - x[i];  // the minimum image along x
    if (gap > Lx / 2) gap -= Lx;
    else if (gap < -Lx / 2) gap += Lx;
    const double overlap = 2 * radius - gap;
    if (overlap > 0) {
      f[i] -= k * overlap;
      f[j] += k * overlap;
    }
  }
  return f;
}

// FIRE as docs/model.md states it: a velocity-Verlet step at dt_F, then,
// with P = F.v, v <- (1 - alpha) v + alpha |v| F/|F| while P > 0, the step
// growing by f_inc (up to dt_max) and alpha shrinking by f_alpha after more
// than N_min such steps in a row; at P <= 0, v <- 0, dt_F <- f_dec dt_F,
// alpha <- alpha_start and the count starts again.
struct ReferenceFire {
  static constexpr int n_min = 5;
  static constexpr double f_inc = 1.1, f_dec = 0.5, alpha_start = 0.1, f_alpha = 0.99;
  Coordinates x, v{}, f;
  double dt, dt_max, alpha = alpha_start, time = 0;
  int downhill = 0;
  // What the run went through, so the test can require every branch.
  int uphill_after_growth = 0, steps_at_dt_max = 0;

  ReferenceFire(const Coordinates& x0, double dt0) : x(x0), f(chain_forces(x0)), dt(dt0), dt_max(10 * dt0) {}

  void step() {
    for (int i = 0; i < n; ++i) v[i] += dt / 2 * f[i] / mass;
    for (int i = 0; i < n; ++i) x[i] += dt * v[i];
    f = chain_forces(x);
    for (int i = 0; i < n; ++i) v[i] += dt / 2 * f[i] / mass;
    time += dt;
    double power = 0, v2 = 0, f2 = 0;
    for (int i = 0; i < n; ++i) {
      power += f[i] * v[i];
      v2 += v[i] * v[i];
      f2 += f[i] * f[i];
    }
    if (power > 0) {
      for (int i = 0; i < n; ++i) v[i] = (1 - alpha) * v[i] + alpha * std::sqrt(v2) * f[i] / std::sqrt(f2);
      if (++downhill > n_min) {
        dt = std::min(f_inc * dt, dt_max);
        alpha *= f_alpha;
      }
    } else {
      if (downhill > n_min) ++uphill_after_growth;
      v.fill(0);
      dt *= f_dec;
      alpha = alpha_start;
      downhill = 0;
    }
    if (dt == dt_max) ++steps_at_dt_max;
  }
};

System<double> chain_system(const Coordinates& x) {
  System<double> s;
  s.box.reference_edges = Vec3<double>(Lx, L_side, L_side);
  for (int i = 0; i < n; ++i) {
    s.particles.position.push_back(Vec3<double>(x[i], L_side / 2, L_side / 2));
    s.particles.velocity.push_back(Vec3<double>::Zero());
    s.particles.radius.push_back(radius);
    s.particles.mass.push_back(mass);
  }
  return s;
}

TEST(FireUpdate, FollowsTheDocumentedRuleStepByStep) {
  // Rest positions at (i + 1/2) spacing (no sphere near a face, so neither
  // code wraps one), displaced by up to 0.3 delta0: every contact stays.
  Coordinates x0;
  const double displacement[n] = {0, 0.3, -0.2, 0.1};
  for (int i = 0; i < n; ++i) x0[i] = (i + 0.5) * spacing + displacement[i] * overlap0;
  // A step far below the usual t_c / 50 makes each descent long (a quarter
  // period of the slowest mode is about 1000 steps): the step grows to
  // dt_max and the descent overshoots, so every branch of the rule runs.
  const double t_c = pi * std::sqrt(mass / 2 / k), dt = t_c / 2000;
  const int steps = 800;
  Fire<SpringModel, double> fire(chain_system(x0), make_params<SpringModel>(k, 0.0, 0.0), dt);
  ReferenceFire reference(x0, dt);
  // Tolerance: both perform the same operations, perhaps in another order
  // (sums over contacts and particles), so each step differs by a few
  // rounding errors of the positions, at most 4 eps Lx; the map does not
  // expand differences (a stable Verlet step of a linear chain; steering
  // and zeroing velocities only contract), so after K steps they differ by
  // at most 4 K eps Lx.  The time is a sum of K steps: K eps t.
  const double eps = std::numeric_limits<double>::epsilon();
  double largest = 0;
  for (int step = 1; step <= steps; ++step) {
    fire.step();
    reference.step();
    for (int i = 0; i < n; ++i) largest = std::max(largest, std::abs(fire.system().particles.position[i].x() - reference.x[i]));
    ASSERT_LE(largest, 4 * step * eps * Lx) << "step " << step << ": the positions part";
    ASSERT_LE(std::abs(fire.system().time - reference.time), step * eps * reference.time) << "step " << step;
  }
  std::printf("  %d steps: %d at dt_max, %d overshoots after the step grew; largest |dx| %.1e m (delta0 %.0e m)\n", steps,
              reference.steps_at_dt_max, reference.uphill_after_growth, largest, overlap0);
  EXPECT_GT(reference.steps_at_dt_max, 0) << "the run must reach the cap dt_max";
  EXPECT_GE(reference.uphill_after_growth, 2) << "the run must overshoot, and start again, after the step grew";
}

// -------------------------------------------------------- the criterion
TEST(EquilibriumCriterion, IsTheForceRatioAtMostTauAndTheKineticRatioAtMostTauSquared) {
  const double tau = 1e-6, above = 1 + 1e-9;
  const auto balance = [](double r_F, double r_K) { return ForceBalance<double>{r_F, r_K, 10}; };
  EXPECT_TRUE(in_equilibrium(balance(tau, tau * tau), tau));  // both limits included
  EXPECT_FALSE(in_equilibrium(balance(tau * above, 0), tau));
  EXPECT_FALSE(in_equilibrium(balance(0, tau * tau * above), tau));
  EXPECT_FALSE(in_equilibrium(balance(tau / 2, tau / 2), tau)) << "r_K is compared with tau^2, not tau";
}

}  // namespace test_relaxation_rules
}  // namespace veridem
