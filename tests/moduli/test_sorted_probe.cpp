// Probes of a scene that sorts its particles in space ([pair_search]
// sort_every, partition/spatial_sort.hpp): their relaxations sort as the
// stages do, by either method, and give the moduli and contact changes of
// relaxations that do not.
#include "moduli/fixture_packing.hpp"
#include "support/packing.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace veridem {
namespace test_sorted_probe {

ProbeResult<double> probe(const System<double>& start, RelaxationMethod method, std::size_t sort_every) {
  const ProbeSettings<double> settings{1e-6, {1e-10, 1e-2, method}, sort_every};
  return probe_moduli<PaperModel>(start, testing::paper_params<double>(), testing::paper_time_step<double>(), settings);
}

// The fixture packing with every position moved by up to 1e-9 m (about 1e-4
// of a mean overlap): the base relaxation then takes steps, back to the
// same static state.
System<double> nudged_packing() {
  System<double> s = testing::fixture_packing();
  std::mt19937_64 stream(20261225);
  for (auto& x : s.particles.position)
    for (int a = 0; a < 3; ++a) x[a] += testing::symmetric_unit(stream) * 1e-9;
  return s;
}

class SortedProbe : public ::testing::TestWithParam<RelaxationMethod> {};

// Sorting changes only the order of the force sums, so both relaxations
// reach the static state within the criterion, and the moduli differ by at
// most 4 tau |sigma| / e (test_fire_vs_damped.cpp derives this bound for
// two relaxations of the same state).
TEST_P(SortedProbe, GivesTheModuliAndContactChangesOfAnUnsortedOne) {
  const double e = 1e-6, tau = 1e-10;
  const std::size_t every = 7;  // several sorts in each relaxation
  const System<double> start = nudged_packing();
  const ProbeResult<double> plain = probe(start, GetParam(), 0), sorted = probe(start, GetParam(), every);
  ASSERT_TRUE(plain.relaxed());
  ASSERT_TRUE(sorted.relaxed());
  EXPECT_TRUE(plain.base.particles.id.empty()) << "sort_every = 0 never sorts";
  ASSERT_GT(sorted.base_relaxation.steps, every);
  ASSERT_EQ(sorted.base.particles.id.size(), sorted.base.particles.size()) << "the base relaxation must have sorted";
  EXPECT_EQ(sorted.base_contacts, plain.base_contacts);
  for (int k = 0; k < 2; ++k) {
    ASSERT_GT(sorted.modes[k].relaxation.steps, every) << "mode " << k << " must sort";
    EXPECT_EQ(sorted.modes[k].opened, plain.modes[k].opened) << "mode " << k;
    EXPECT_EQ(sorted.modes[k].closed, plain.modes[k].closed) << "mode " << k;
  }
  const double tolerance = 4 * tau * plain.base_stress.norm() / e;
  const double p[] = {plain.moduli.B, plain.moduli.A1, plain.moduli.A2, plain.moduli.G};
  const double s[] = {sorted.moduli.B, sorted.moduli.A1, sorted.moduli.A2, sorted.moduli.G};
  const char* names[] = {"B", "A1", "A2", "G"};
  for (int k = 0; k < 4; ++k) {
    std::printf("  %-2s unsorted %.9e  sorted %.9e  difference %.1e  tolerance %.1e\n", names[k], p[k], s[k],
                std::abs(s[k] - p[k]), tolerance);
    EXPECT_NEAR(s[k], p[k], tolerance) << names[k];
  }
}

// From the fixture packing itself the base is relaxed already (no step, so
// no sort): the probes start from the same slots sorted or not, and would
// give bit-identical moduli unless the probes' own relaxations sorted.  Here
// the base's contacts are listed in generation order and a sorted probe's
// in Z-order, so they must be compared by particle id: by slot, most
// contacts would count as opened and as closed.  (In the test above both
// are in Z-order, which a probe's small strain hardly changes.)
TEST_P(SortedProbe, SortsInTheProbesRelaxationsTooAndComparesContactsById) {
  const ProbeResult<double> plain = probe(testing::fixture_packing(), GetParam(), 0),
                            sorted = probe(testing::fixture_packing(), GetParam(), 7);
  ASSERT_EQ(sorted.base_relaxation.steps, 0u) << "the claim needs a base that takes no step";
  EXPECT_TRUE(sorted.base.particles.id.empty());
  const bool same = plain.moduli.B == sorted.moduli.B && plain.moduli.A1 == sorted.moduli.A1 &&
                    plain.moduli.A2 == sorted.moduli.A2 && plain.moduli.G == sorted.moduli.G;
  EXPECT_FALSE(same) << "the probes' relaxations did not sort";
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(sorted.modes[k].opened, plain.modes[k].opened) << "mode " << k;
    EXPECT_EQ(sorted.modes[k].closed, plain.modes[k].closed) << "mode " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(BothMethods, SortedProbe, ::testing::Values(RelaxationMethod::damped, RelaxationMethod::fire),
                         [](const auto& info) { return info.param == RelaxationMethod::fire ? "fire" : "damped"; });

}  // namespace test_sorted_probe
}  // namespace veridem
