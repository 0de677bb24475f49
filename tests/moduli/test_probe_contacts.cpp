// What a probe (moduli/probe.hpp) reports besides the moduli, against the
// contract docs/model.md states: the probes start from the relaxed base, and
// the contacts they open and close are counted against that base.
//
// Lattices make the expected answer exact: every sphere is a centre of
// inversion, so a lattice is in equilibrium after any homogeneous step and
// the relaxed probe state is the affinely strained lattice itself.  The
// contacts of that state are listed here by brute force (all pairs, minimum
// image, written from the definition), not by the simulator's search.
#include "veridem/lattice/lattice.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "support/packing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <set>
#include <utility>

namespace veridem {
namespace test_probe_contacts {

using Pairs = std::set<std::pair<std::size_t, std::size_t>>;

// The touching pairs after scaling the box and every position by
// exp(strain_d) along each axis (tension positive, as the box strain).
Pairs touching_pairs(const System<double>& s, const Vec3<double>& strain) {
  Vec3<double> L, scale;
  for (int d = 0; d < 3; ++d) {
    scale[d] = std::exp(strain[d]);
    L[d] = s.box.edges()[d] * scale[d];
  }
  Pairs out;
  const auto& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double distance2 = 0;
      for (int d = 0; d < 3; ++d) {
        double l = (p.position[j][d] - p.position[i][d]) * scale[d];
        l -= L[d] * std::round(l / L[d]);
        distance2 += l * l;
      }
      const double reach = p.radius[i] + p.radius[j];
      if (distance2 < reach * reach) out.emplace(i, j);
    }
  return out;
}

std::size_t missing_from(const Pairs& from, const Pairs& in) {
  std::size_t n = 0;
  for (const auto& pair : from) n += in.count(pair) == 0;
  return n;
}

// A simple cubic arrangement with a gap between neighbours: no contact.
System<double> spaced_simple_cubic(int per_edge, double radius, double gap) {
  System<double> s;
  const double a = 2 * radius + gap;
  s.box.reference_edges = Vec3<double>::Constant(per_edge * a);
  for (int i = 0; i < per_edge; ++i)
    for (int j = 0; j < per_edge; ++j)
      for (int l = 0; l < per_edge; ++l) {
        s.particles.position.push_back(Vec3<double>(i + 0.5, j + 0.5, l + 0.5) * a);
        s.particles.velocity.push_back(Vec3<double>::Zero());
        s.particles.radius.push_back(radius);
      }
  set_masses(s.particles, 2000.0);
  return s;
}

struct Case {
  const char* name;
  System<double> lattice;
  double amplitude;  // e, compression positive
};

TEST(ProbeContacts, OpenedAndClosedAreCountedAgainstTheBase) {
  const double radius = 1e-3;
  const Case cases[] = {
      // 5 % extension parts every fcc neighbour (spacing 0.99 * 2r); the
      // deviatoric step parts only the pairs along x and y.
      {"fcc in extension", cubic_lattice(LatticeKind::fcc, 2, radius, 2 * radius / 100, 2000.0), -0.05},
      // 2 % compression closes every gap of 1 % of a diameter (the
      // volumetric step) or those along x (the deviatoric step).
      {"spaced simple cubic in compression", spaced_simple_cubic(3, radius, 2 * radius / 100), 0.02},
  };
  for (const Case& c : cases) {
    const ProbeSettings<double> settings{c.amplitude, {1e-9, 1e-3}};
    const ProbeResult<double> p =
        probe_moduli<PaperModel>(c.lattice, testing::paper_params<double>(), testing::paper_time_step<double>(), settings);
    const Pairs base = touching_pairs(c.lattice, Vec3<double>::Zero());
    EXPECT_EQ(p.base_contacts, base.size()) << c.name;
    std::size_t changed = 0;
    for (ProbeMode mode : probe_modes) {
      const Pairs after = touching_pairs(c.lattice, -c.amplitude * probe_direction<double>(mode));
      const auto& m = p.modes[static_cast<int>(mode)];
      EXPECT_EQ(m.opened, missing_from(base, after)) << c.name << ", mode " << static_cast<int>(mode);
      EXPECT_EQ(m.closed, missing_from(after, base)) << c.name << ", mode " << static_cast<int>(mode);
      changed += m.opened + m.closed;
    }
    EXPECT_GT(changed, 0u) << c.name << ": the case must change contacts";
  }
}

// A perturbed lattice relaxes (back to the lattice) in the base relaxation;
// a probe step of 1e-12 then changes each contact force by about
// 1e-12 * 2r / delta0 = 1e-11 of itself, far below tau = 1e-9, so a probe
// that starts from the relaxed base is in equilibrium at its first check
// (before any step, relax/relax_loop.hpp) and takes no step at all.
TEST(ProbeStart, TheProbesStartFromTheRelaxedBase) {
  const double radius = 1e-3, delta0 = 2 * radius / 10, dt = testing::paper_time_step<double>();
  System<double> perturbed = cubic_lattice(LatticeKind::fcc, 2, radius, delta0, 2000.0);
  std::mt19937_64 stream(20261223);
  for (auto& x : perturbed.particles.position)
    for (int a = 0; a < 3; ++a) x[a] += testing::symmetric_unit(stream) * delta0 / 5;
  const ProbeSettings<double> settings{1e-12, {1e-9, 100000 * dt}};
  const ProbeResult<double> p = probe_moduli<PaperModel>(perturbed, testing::paper_params<double>(), dt, settings);
  ASSERT_TRUE(p.base_relaxation.relaxed);
  EXPECT_GT(p.base_relaxation.steps, 0u) << "the perturbed start must need relaxing";
  for (ProbeMode mode : probe_modes)
    EXPECT_EQ(p.modes[static_cast<int>(mode)].relaxation.steps, 0u) << "mode " << static_cast<int>(mode);
}

}  // namespace test_probe_contacts
}  // namespace veridem
