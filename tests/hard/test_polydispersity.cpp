// Extreme polydispersity, w = r_max / r_min = 10 and 30 (the paper: 3).
// 300 spheres, radii uniform in [r_min, w r_min], placed without overlap at
// volume fraction 0.3 (protocol/initial_state.hpp), velocity components up
// to 10 m/s, the paper's model.  Asserted:
//   * dt = t_c / 50 of the two LIGHTEST spheres (contact/time_step.hpp):
//     every other pair is heavier, so its omega0 is lower and its own
//     stability limit larger (omega0^2 = k / m_red falls with m_red);
//   * 20000 guarded steps (the loop of `veridem run`) finish: no overlap
//     beyond the smaller radius, nothing non-finite;
//   * the neighbour list stays lean: its length is at most the number of
//     pairs an ideal gas would have within r_i + r_j + s,
//     sum_{i<j} (4 pi / 3) (r_i + r_j + s)^3 / V (placement without overlap
//     only removes pairs closer than r_i + r_j);
//   * the grid's work stays O(N): the cells are 2 r_max + s wide, so a build
//     scans about (N / 2) * 27 nbar pairs, nbar = N / cells the mean
//     occupancy (fewer stencil cells below 3 cells per edge): a constant
//     per sphere, 27 nu (2 r_max + s)^3 / <V_sphere>, that grows like w^3
//     at fixed volume fraction.  Asserted: at most twice that (the
//     occupancy fluctuates: E[n^2] = nbar^2 + nbar for random placement).
#include "hard/hard_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace veridem {
namespace test_polydispersity {

using hard::Paper;

// Pairs in the same or adjacent cells of width 2 r_max + s (cell_grid.hpp's
// rule), i.e. what one build scans.
std::size_t scanned_pairs(const System<double>& s, double width) {
  const Vec3<double> L = s.box.edges();
  const int n = std::max(1, int(std::floor(L[0] / width)));
  std::vector<int> count(n * n * n, 0);
  for (const auto& x : s.particles.position) {
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(int(std::floor(x[k] / L[k] * n)), 0, n - 1);
    ++count[(c[2] * n + c[1]) * n + c[0]];
  }
  double pairs = 0;
  for (int cz = 0; cz < n; ++cz)
    for (int cy = 0; cy < n; ++cy)
      for (int cx = 0; cx < n; ++cx) {
        std::vector<int> seen;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              seen.push_back((((cz + dz + n) % n) * n + (cy + dy + n) % n) * n + (cx + dx + n) % n);
        std::sort(seen.begin(), seen.end());
        seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
        const int self = (cz * n + cy) * n + cx;
        for (int other : seen) pairs += other == self ? count[self] * (count[self] - 1) / 2.0 : count[self] * count[other] / 2.0;
      }
  return std::size_t(pairs);
}

void polydisperse_run(double w) {
  const std::size_t count = 300;
  const double r_min = 1e-4, r_max = w * r_min, k = 1e8, gamma = 1, gamma_b = 0.1;
  RandomStream random(20261216);
  System<double> s;
  double solid = 0;
  for (std::size_t i = 0; i < count; ++i) {
    s.particles.radius.push_back(r_min + random.uniform() * (r_max - r_min));
    solid += sphere_volume(s.particles.radius.back());
  }
  s.particles.radius[0] = r_min;  // the lightest pair exists: two of r_min
  s.particles.radius[1] = r_min;
  const double edge = std::cbrt(solid / 0.3);
  s.box.reference_edges = Vec3<double>(edge, edge, edge);
  s.particles.position.assign(count, Vec3<double>::Zero());
  s.particles.velocity.assign(count, Vec3<double>::Zero());
  set_masses(s.particles, 2000.0);
  randomise_positions(s, random);
  randomise_velocities(s, random, 10.0);

  const auto p = make_params<Paper>(k, gamma, gamma_b);
  const double m_min = *std::min_element(s.particles.mass.begin(), s.particles.mass.end());
  const TimeStep<double> step = resolve_time_step<typename Paper::contact_law>(std::optional<double>(), std::optional<double>(50), m_min, p.contact);
  ASSERT_EQ(step.problem, TimeStepProblem::none);
  EXPECT_EQ(step.dt, contact_duration(reduced_mass(m_min, m_min), k, gamma) / 50);
  ASSERT_LT(step.dt, *step.stability_limit);

  Simulation<Paper, double> sim(s, p, step.dt);
  const std::string problem = hard::guarded_run(sim, hard::run_stage(to_decimal(20000 * step.dt)));
  EXPECT_EQ(problem, "");

  const double skin = double(sim.cells().skin()), V = s.box.volume();
  double ideal = 0;
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j)
      ideal += 4 * pi<double>() / 3 * std::pow(s.particles.radius[i] + s.particles.radius[j] + skin, 3) / V;
  const std::size_t listed = sim.cells().candidates();
  const double width = 2 * r_max + skin;
  const std::size_t scanned = scanned_pairs(sim.system(), width);
  const int cells = std::max(1, int(std::floor(edge / width)));
  const double stencil = std::pow(std::min(cells, 3), 3), occupancy = count / std::pow(cells, 3);
  const double expected_scan = count / 2.0 * stencil * occupancy;
  std::printf("w = %g: dt = %.4g s (limit %.4g s), list %zu pairs (%.2f per sphere; ideal gas %.0f), grid scans %zu of "
              "%zu pairs per build (expected %.0f), %zu builds in 20000 steps\n",
              w, step.dt, *step.stability_limit, listed, double(listed) / count, ideal, scanned,
              count * (count - 1) / 2, expected_scan, sim.cells().builds());
  EXPECT_LE(double(listed), ideal);
  EXPECT_LE(double(scanned), 2 * expected_scan);
}

TEST(Polydispersity, WidthRatioTen) { polydisperse_run(10); }
TEST(Polydispersity, WidthRatioThirty) { polydisperse_run(30); }

}  // namespace test_polydispersity
}  // namespace veridem
