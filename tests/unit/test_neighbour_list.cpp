// The Verlet neighbour list (partition/cell_list.hpp) against the all-pairs
// search, every step of long runs, and its rebuild criterion
// (partition/skin.hpp) against configurations where a missed contact
// appears exactly at the criterion's limit.
//
// Runs: 200 spheres with the paper's width ratio w = r_max / r_min = 3
// (0.5 .. 1.5 mm), placed without overlap at volume fraction 0.3 with
// velocity components up to 100 m/s (collision overlaps stay below 1 % of r_min), the paper's law and dt = t_c,min / 50; pure shear to
// a true strain of 0.7 per axis (x shrinks by half, z doubles) and
// isotropic compression to twice the volume fraction.  Particles cross the
// periodic boundary and the list is rebuilt many times (both asserted).
#include "veridem/contact/forces.hpp"
#include "veridem/contact/law_registry.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/integrate/velocity_verlet.hpp"
#include "veridem/partition/all_pairs.hpp"
#include "veridem/protocol/compiled_models.hpp"
#include "veridem/protocol/initial_state.hpp"
#include "support/fast_gas.hpp"
#include "support/hand_built.hpp"

#include <gtest/gtest.h>

#include <tuple>
#include <vector>

namespace veridem {
namespace test_neighbour_list {

using Paper = PaperModel;

template <class T> using PairList = std::vector<std::tuple<std::size_t, std::size_t, T, T, T>>;

template <class T> PairList<T> all_pairs(const System<T>& s) {
  PairList<T> out;
  for_each_overlapping_pair_all_pairs(s, [&](std::size_t i, std::size_t j, const Vec3<T>& l) {
    out.emplace_back(i, j, l.x(), l.y(), l.z());
  });
  return out;
}

// In visiting order (not sorted): the order must be the all-pairs order too.
template <class T> PairList<T> listed_pairs(const System<T>& s, const CellList<T>& cells) {
  PairList<T> out;
  cells.for_each_overlapping_pair(s, [&](std::size_t i, std::size_t j, const Vec3<T>& l) {
    out.emplace_back(i, j, l.x(), l.y(), l.z());
  });
  return out;
}

struct RunResult {
  int steps, contacts_seen, crossings;
  std::size_t builds;
  bool stale_list_missed_a_contact;
};

// Steps a run of the paper's law for `strain` (true strain per axis along
// `direction`, in `steps` steps) and compares the list with all pairs after
// every step.  A list built once and never rebuilt is compared too: it must
// go wrong somewhere, or the run would not test the rebuilds.
template <class T> RunResult run_and_compare(const Vec3<T>& direction, const T& strain, int steps) {
  const System<T> s0 = testing::fast_gas<T>(200, 7);
  const T dt = testing::fast_gas_dt<T>();
  Simulation<Paper, T> sim(s0, make_params<Paper>(T(100000000), T(1), T(1) / 10), dt);
  sim.set_strain_rate(direction * (strain / (steps * dt)));
  CellList<T> stale;
  stale.build(s0, T(15) / 10000);
  RunResult r{steps, 0, 0, 0, false};
  std::vector<Vec3<T>> previous = s0.particles.position;
  for (int n = 0; n < steps; ++n) {
    sim.step();
    const System<T>& s = sim.system();
    const PairList<T> expected = all_pairs(s);
    const PairList<T> listed = listed_pairs(s, sim.cells());
    if (listed != expected) {
      ADD_FAILURE() << "step " << n << ": list has " << listed.size() << " contacts, all pairs " << expected.size();
      return r;
    }
    r.contacts_seen += static_cast<int>(expected.size());
    if (listed_pairs(s, stale) != expected) r.stale_list_missed_a_contact = true;
    const Vec3<T> L = s.box.edges();
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        using std::abs;
        // A jump of more than half the edge in one step is a crossing.
        if (abs(s.particles.position[i][k] - previous[i][k]) > L[k] / 2) ++r.crossings;
      }
    previous = s.particles.position;
  }
  r.builds = sim.cells().builds();
  return r;
}

// (Measured in double, 4000 steps: 18 and 84 contacts per step, 35 and 76
// crossings, 153 and 169 builds for shear and compression.)
template <class T> void expect_list_equals_all_pairs(const Vec3<T>& direction, const T& strain, int steps) {
  const RunResult r = run_and_compare<T>(direction, strain, steps);
  EXPECT_GT(r.contacts_seen, r.steps);  // on average more than one contact per step
  EXPECT_GT(r.crossings, 10);
  EXPECT_GT(r.builds, 10u);
  EXPECT_TRUE(r.stale_list_missed_a_contact);
}

const Vec3<double> shear(1, 0, -1), compress(-1, -1, -1);

TEST(NeighbourList, EqualsAllPairsEveryStepUnderPureShearInDouble) {
  expect_list_equals_all_pairs<double>(-shear, 0.7, 4000);  // x shrinks to exp(-0.7) = 0.50
}
TEST(NeighbourList, EqualsAllPairsEveryStepUnderCompressionInDouble) {
  expect_list_equals_all_pairs<double>(compress, std::log(2.0) / 3, 4000);  // twice the volume fraction
}
TEST(NeighbourList, EqualsAllPairsEveryStepUnderPureShearInLongDouble) {
  expect_list_equals_all_pairs<long double>(-shear.cast<long double>(), 0.7L, 2000);  // x87: half the steps
}
TEST(NeighbourList, EqualsAllPairsEveryStepUnderCompressionInLongDouble) {
  expect_list_equals_all_pairs<long double>(compress.cast<long double>(), std::log(2.0L) / 3, 2000);
}

// Two spheres of radius r_max at distance 2 r_max + s along x (just outside
// the list), far from everything else.  The criterion is sharp: one part in
// 10^6 beyond its limit the pair touches, one part in 10^6 inside it does
// not, so any weaker criterion would keep a list that misses a contact.
struct Pair {
  System<double> s;
  CellList<double> cells;
  double r_max = 1e-3, skin = 0.2e-3;
};

// The two spheres at rest at x = x0 and x1 (y = z = 10 mm) in a 20 mm box,
// with the list built.
Pair pair_at(double x0, double x1) {
  Pair p;
  p.s = testing::resting_pair_on_x(20e-3, p.r_max, x0, x1);
  p.cells.build(p.s, p.r_max, p.skin);
  return p;
}

Pair pair_just_outside_the_list() {
  const Pair shape;
  Pair p = pair_at(5e-3, 5e-3 + 2 * shape.r_max + shape.skin * (1 + 1e-9));
  EXPECT_EQ(p.cells.candidates(), 0u);
  return p;
}

bool touching(const System<double>& s) { return !all_pairs(s).empty(); }

TEST(SkinCriterion, DisplacementLimitIsHalfTheSkinEachAndSharp) {
  for (double factor : {1 - 1e-6, 1 + 1e-6}) {
    Pair p = pair_just_outside_the_list();
    const double d = factor * p.skin / 2;  // both move towards each other by d
    p.s.particles.position[0].x() += d;
    p.s.particles.position[1].x() -= d;
    EXPECT_EQ(touching(p.s), factor > 1);
    EXPECT_EQ(p.cells.still_valid(p.s), factor < 1) << "factor " << factor;
  }
}

TEST(SkinCriterion, BoxStrainUsesUpTheSkinAndIsSharp) {
  // Compressing x by lambda brings the pair to lambda (2 r_max + s): it
  // touches below lambda* = 2 r_max / (2 r_max + s), with no particle moving
  // in box-scaled coordinates.  A displacement-only criterion misses this.
  for (double factor : {1 - 1e-6, 1 + 1e-6}) {
    Pair p = pair_just_outside_the_list();
    const double lambda = factor * 2 * p.r_max / (2 * p.r_max + p.skin);
    p.s.box.strain.x() = std::log(lambda);
    for (auto& x : p.s.particles.position) x.x() *= p.s.box.edges().x() / p.s.box.reference_edges.x();
    EXPECT_EQ(touching(p.s), factor < 1);
    EXPECT_EQ(p.cells.still_valid(p.s), factor > 1) << "factor " << factor;
  }
}

TEST(SkinCriterion, BudgetIsTheSkinWithoutStrainAndShrinksWithIt) {
  const double s = 0.2e-3, r_max = 1e-3;
  EXPECT_EQ(skin_budget(s, 1.0, r_max, 0.0), s);
  EXPECT_NEAR(skin_budget(s, 2 * r_max / (2 * r_max + s), r_max, 0.0), 0.0, 1e-18);  // zero up to rounding
  EXPECT_LT(skin_budget(s, 0.9, r_max, 0.0), 0.0);
  EXPECT_EQ(skin_budget(s, 1.5, r_max, 0.0), 1.5 * s);  // expansion only separates pairs
}

// Two spheres of radius r_max, 2 r_max + s/2 apart along x in a 20 mm box:
// within the list's reach, so a candidate.  Cells 2 r_max + s wide (9 along
// x, 2.22 mm) put them in adjacent cells; cells only 2 r_max wide (10, of
// exactly 2 mm) would put them two cells apart (x = 1.95 and 4.05 mm), where
// the stencil does not look.  Then both move 0.06 mm towards each other:
// they touch, the skin criterion (0.12 mm of 0.2) keeps the list, and the
// list must find the contact.
TEST(NeighbourList, HoldsAPairWithinTheSkinThatCellsOfOneContactWidthWouldSeparate) {
  Pair p = pair_at(1.95e-3, 4.05e-3);
  EXPECT_EQ(p.cells.candidates(), 1u);
  p.s.particles.position[0].x() += 0.06e-3;
  p.s.particles.position[1].x() -= 0.06e-3;
  ASSERT_TRUE(touching(p.s));
  ASSERT_TRUE(p.cells.still_valid(p.s));
  std::size_t found = 0;
  p.cells.for_each_overlapping_pair(p.s, [&](std::size_t, std::size_t, const Vec3<double>&) { ++found; });
  EXPECT_EQ(found, 1u);
}

TEST(SkinCriterion, ACrossingOfThePeriodicBoundaryIsNotADisplacement) {
  Pair p = pair_just_outside_the_list();
  p.s.particles.position[0].x() = 1e-9;  // 1 nm inside the lower face
  p.s.particles.position[1].x() = 1e-9 + 2 * p.r_max + 2 * p.skin;
  p.cells.build(p.s, p.r_max, p.skin);
  const double L = p.s.box.edges().x();
  p.s.particles.position[0].x() = L - 1e-9;  // moved by -2 nm, wrapped to the upper face
  EXPECT_TRUE(p.cells.still_valid(p.s));
  p.s.particles.position[0].x() = L - p.skin;  // moved by -(s + 1 nm): a real displacement
  EXPECT_FALSE(p.cells.still_valid(p.s));
}

}  // namespace test_neighbour_list
}  // namespace veridem
