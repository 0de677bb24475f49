// Sorting the particles in space (partition/spatial_sort.hpp, [pair_search]
// sort_every): the Z-order code against a bit-by-bit interleave, a sort
// moves every particle with its id and force and changes no value, the
// list is rebuilt for the new slots, the slots end in Z-order, the interval
// outlives a restart, and a sorting run is the unsorted run bit for bit
// whenever the order of the force sums cannot matter.
//
// That last test is exact, not a tolerance: a sort changes only which slot
// a particle is in, and so the order of the terms of each particle's force
// sum.  With at most one contact per particle, a sum has a single contact
// term and the order cannot matter; the pair may also be visited the other
// way round (i and j swap slots), which negates the branch vector, the
// normal and the relative velocity exactly (IEEE subtraction is
// antisymmetric, and minimum_image's wrap is symmetric), so each particle
// gets the same force to the bit.  Every other operation of a step is per
// particle.  A dilute gas under shear, in which no particle ever touches
// two others (asserted every step), therefore runs bit-identically with or
// without sorting, in any precision.
#include "veridem/contact/law_registry.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/integrate/velocity_verlet.hpp"
#include "veridem/partition/all_pairs.hpp"
#include "veridem/partition/spatial_sort.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/initial_state.hpp"
#include "veridem/relax/relax_to_equilibrium.hpp"
#include "support/fast_gas.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>
#include <utility>
#include <vector>

namespace veridem {
namespace test_spatial_sort {

using Paper = PaperModel;

// Bit b of each index goes to bit 3b + k (k = 0, 1, 2 for x, y, z), one bit at a time.
std::uint64_t interleaved(std::uint64_t x, std::uint64_t y, std::uint64_t z) {
  std::uint64_t code = 0;
  const std::uint64_t c[3] = {x, y, z};
  for (int bit = 0; bit < 21; ++bit)
    for (int k = 0; k < 3; ++k) code |= ((c[k] >> bit) & 1u) << (3 * bit + k);
  return code;
}

RC_GTEST_PROP(MortonCode, InterleavesTheBitsOfTheThreeCellIndices, ()) {
  const auto index = [] { return *rc::gen::inRange<std::uint64_t>(0, std::uint64_t{1} << 21); };
  const std::uint64_t x = index(), y = index(), z = index();
  RC_ASSERT(detail::morton_code(x, y, z) == interleaved(x, y, z));
}

TEST(MortonCode, ExtremesOfTheTwentyOneBits) {
  const std::uint64_t top = (std::uint64_t{1} << 21) - 1;
  EXPECT_EQ(detail::morton_code(top, top, top), (std::uint64_t{1} << 63) - 1);
  EXPECT_EQ(detail::morton_code(1, 0, 0), 1u);
  EXPECT_EQ(detail::morton_code(0, 1, 0), 2u);
  EXPECT_EQ(detail::morton_code(0, 0, 1), 4u);
}

template <class T> Simulation<Paper, T> paper_simulation(const System<T>& s) {
  return Simulation<Paper, T>(s, make_params<Paper>(T(100000000), T(1), T(1) / 10), testing::fast_gas_dt<T>());
}

template <class T> void expect_same_state(const System<T>& a, const System<T>& b, const std::string& when) {
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    ASSERT_TRUE(a.particles.position[i] == b.particles.position[i]) << when << ": position of particle " << i;
    ASSERT_TRUE(a.particles.velocity[i] == b.particles.velocity[i]) << when << ": velocity of particle " << i;
    ASSERT_TRUE(a.particles.radius[i] == b.particles.radius[i]) << when << ": radius of particle " << i;
    ASSERT_TRUE(a.particles.mass[i] == b.particles.mass[i]) << when << ": mass of particle " << i;
  }
  ASSERT_TRUE(a.box.strain == b.box.strain) << when;
  ASSERT_TRUE(a.time == b.time) << when;
}

// The forces of sim, listed by particle id.
template <class T> std::vector<Vec3<T>> forces_by_id(const Simulation<Paper, T>& sim) {
  std::vector<Vec3<T>> out(sim.forces().size());
  for (std::size_t slot = 0; slot < out.size(); ++slot) out[sim.system().particles.id_of(slot)] = sim.forces()[slot];
  return out;
}

TEST(SpatialSort, MovesEveryParticleWithItsIdAndItsForce) {
  const System<double> gas = testing::fast_gas<double>(400, 3);
  Simulation<Paper, double> sim = paper_simulation(gas);
  for (int n = 0; n < 20; ++n) sim.step();
  const System<double> before = sim.system();
  const std::vector<Vec3<double>> force_before = sim.forces();
  sim.sort_spatially();
  const std::vector<std::size_t>& id = sim.system().particles.id;
  ASSERT_EQ(id.size(), gas.particles.size());
  std::vector<std::size_t> sorted_ids = id;
  std::sort(sorted_ids.begin(), sorted_ids.end());
  std::vector<std::size_t> all(id.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  EXPECT_EQ(sorted_ids, all) << "the ids are a permutation";
  EXPECT_NE(id, all) << "a random gas is not already in Z-order";
  expect_same_state(in_id_order(sim.system()), before, "after the sort");
  const std::vector<Vec3<double>> force_after = forces_by_id(sim);
  for (std::size_t i = 0; i < force_after.size(); ++i) EXPECT_TRUE(force_after[i] == force_before[i]) << "force of particle " << i;
}

// The contacts after a sort: the list is built for the new slots, so it
// finds the all-pairs contact set of the sorted system, which is the
// unsorted system's contact set under the ids.  Observers that run right
// after a sorting step (snapshots, the force balance) read this list.
TEST(SpatialSort, LeavesAListOfTheNewSlots) {
  System<double> squeezed = testing::fast_gas<double>(400, 6);  // at volume fraction 0.3, squeezed to 0.6
  const double factor = std::cbrt(0.5);
  squeezed.box.reference_edges *= factor;
  for (auto& x : squeezed.particles.position) x *= factor;
  Simulation<Paper, double> sim = paper_simulation(squeezed);
  const auto contacts_by_id = [&] {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    const Particles<double>& p = sim.system().particles;
    sim.cells().for_each_overlapping_pair(sim.system(), [&](std::size_t i, std::size_t j, const Vec3<double>&) {
      pairs.emplace_back(std::min(p.id_of(i), p.id_of(j)), std::max(p.id_of(i), p.id_of(j)));
    });
    std::sort(pairs.begin(), pairs.end());
    return pairs;
  };
  const auto before = contacts_by_id();
  ASSERT_GT(before.size(), 100u) << "too few contacts to test anything";
  sim.sort_spatially();
  std::vector<std::tuple<std::size_t, std::size_t, Vec3<double>>> listed, all;
  sim.cells().for_each_overlapping_pair(sim.system(), [&](std::size_t i, std::size_t j, const Vec3<double>& l) {
    listed.emplace_back(i, j, l);
  });
  for_each_overlapping_pair_all_pairs(sim.system(), [&](std::size_t i, std::size_t j, const Vec3<double>& l) {
    all.emplace_back(i, j, l);
  });
  EXPECT_TRUE(listed == all) << "the list after a sort is not the all-pairs search of the sorted slots";
  EXPECT_EQ(contacts_by_id(), before);
}

// The slots in Z-order of cells r_max + s/2 wide (s the list's skin), as
// docs/model.md says: the codes of consecutive slots never decrease.
TEST(SpatialSort, LeavesTheSlotsInZOrderOfCells) {
  Simulation<Paper, double> sim = paper_simulation(testing::fast_gas<double>(400, 4));
  sim.sort_spatially();
  const System<double>& s = sim.system();
  const double r_max = s.particles.largest_radius();
  const double width = r_max + sim.cells().skin() / 2;
  const Vec3<double> L = s.box.edges();
  std::uint64_t previous = 0;
  for (std::size_t slot = 0; slot < s.particles.size(); ++slot) {
    std::uint64_t c[3];
    for (int k = 0; k < 3; ++k) {
      const double cells = std::floor(L[k] / width);
      c[k] = static_cast<std::uint64_t>(std::min(std::floor(s.particles.position[slot][k] / L[k] * cells), cells - 1));
    }
    const std::uint64_t code = interleaved(c[0], c[1], c[2]);
    ASSERT_GE(code, previous) << "slot " << slot;
    previous = code;
  }
}

TEST(SpatialSort, IsDueAfterEveryNSteps) {
  Simulation<Paper, double> sim = paper_simulation(testing::fast_gas<double>(100, 5));
  sim.sort_spatially_every(5);
  for (int n = 0; n < 4; ++n) sim.step();
  EXPECT_TRUE(sim.system().particles.id.empty()) << "sorted before step 5";
  sim.step();
  EXPECT_FALSE(sim.system().particles.id.empty()) << "not sorted at step 5";
  EXPECT_EQ(sim.motion().steps_since_sort, 0u);
  sim.step();
  EXPECT_EQ(sim.motion().steps_since_sort, 1u);
}

// A simulation started again from another state (what a FIRE relaxation
// hands back, relax/relax_to_equilibrium.hpp) keeps its sort interval; the
// count restarts with the state.
TEST(SpatialSort, IntervalOutlivesARestartAndAFireRelaxation) {
  Simulation<Paper, double> sim = paper_simulation(testing::fast_gas<double>(100, 5));
  sim.sort_spatially_every(5);
  for (int n = 0; n < 3; ++n) sim.step();
  sim.restart_from(testing::fast_gas<double>(100, 6));
  EXPECT_EQ(sim.sort_every(), 5u);
  EXPECT_EQ(sim.motion().steps_since_sort, 0u) << "a new state counts from its start";
  const double dt = testing::fast_gas_dt<double>();
  relax_to_equilibrium(sim, EquilibriumCriterion<double>{1e-9, 100 * dt, RelaxationMethod::fire});
  EXPECT_EQ(sim.sort_every(), 5u) << "lost in the FIRE relaxation";
}

TEST(SpatialSort, IsRefusedForTheEventScheme) {
  const System<double> gas = testing::fast_gas<double>(100, 5);
  Simulation<Paper, double> sim(gas, make_params<Paper>(1e8, 1.0, 0.1), testing::fast_gas_dt<double>(), Scheme::rk4_events);
  EXPECT_THROW(sim.sort_spatially_every(10), std::invalid_argument);
  EXPECT_NO_THROW(sim.sort_spatially_every(0));
}

template <class T> std::size_t most_contacts_of_a_particle(const Simulation<Paper, T>& sim, std::size_t& contacts) {
  std::vector<std::size_t> count(sim.system().particles.size(), 0);
  sim.cells().for_each_overlapping_pair(sim.system(), [&](std::size_t i, std::size_t j, const Vec3<T>&) {
    ++count[i];
    ++count[j];
    ++contacts;
  });
  return *std::max_element(count.begin(), count.end());
}

template <class T> void sorting_changes_no_bit_without_competing_contacts() {
  const System<T> gas = testing::fast_gas<T>(300, 11, 1, 50);  // volume fraction 0.02
  Simulation<Paper, T> plain = paper_simulation(gas), sorted = paper_simulation(gas);
  sorted.sort_spatially_every(13);
  const Vec3<T> shear(T(200), T(0), T(-200));  // pure shear [1/s]: particles cross and re-sort
  plain.set_strain_rate(shear);
  sorted.set_strain_rate(shear);
  std::size_t contacts = 0;
  const int steps = 3000;
  for (int n = 1; n <= steps; ++n) {
    plain.step();
    sorted.step();
    ASSERT_LE(most_contacts_of_a_particle(plain, contacts), 1u) << "step " << n << ": the test's premise fails";
    expect_same_state(in_id_order(sorted.system()), plain.system(), "step " + std::to_string(n));
    const std::vector<Vec3<T>> f = forces_by_id(sorted);
    for (std::size_t i = 0; i < f.size(); ++i) ASSERT_TRUE(f[i] == plain.forces()[i]) << "step " << n << ", force of particle " << i;
  }
  EXPECT_GT(contacts, 100u) << "too few collisions to test anything";
  EXPECT_FALSE(sorted.system().particles.id.empty());
}

TEST(SpatialSort, ChangesNoBitWithoutCompetingContactsDouble) { sorting_changes_no_bit_without_competing_contacts<double>(); }
TEST(SpatialSort, ChangesNoBitWithoutCompetingContactsLongDouble) {
  sorting_changes_no_bit_without_competing_contacts<long double>();
}

}  // namespace test_spatial_sort
}  // namespace veridem
