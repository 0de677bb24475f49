// The cell list finds exactly the all-pairs contact set, with the same
// branch vectors bit for bit, on random packings in strongly strained boxes
// with 1 to 6 cells per edge (1 and 2 exercise the de-duplicated stencil).
#include "support/random_system.hpp"
#include "veridem/partition/all_pairs.hpp"
#include "veridem/partition/cell_list.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <tuple>

namespace veridem {
namespace test_partition {

template <class T> using PairList = std::vector<std::tuple<std::size_t, std::size_t, T, T, T>>;

template <class T> PairList<T> all_pairs(const System<T>& s) {
  PairList<T> out;
  for_each_overlapping_pair_all_pairs(s, [&](std::size_t i, std::size_t j, const Vec3<T>& l) {
    out.emplace_back(i, j, l.x(), l.y(), l.z());
  });
  return out;
}

template <class T> PairList<T> cell_list_pairs(const System<T>& s, const T& r_max) {
  CellList<T> cells;
  cells.build(s, r_max);
  PairList<T> out;
  cells.for_each_overlapping_pair(s, [&](std::size_t i, std::size_t j, const Vec3<T>& l) {
    out.emplace_back(i, j, l.x(), l.y(), l.z());
  });
  std::sort(out.begin(), out.end());
  return out;
}

template <class T> void check_equal_sets(const testing::SystemRecipe& recipe) {
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  const T r_max = s.particles.largest_radius();
  const PairList<T> expected = all_pairs(s);  // already in (i, j) order
  RC_LOG() << "contacts: " << expected.size() << "\nthe system as a scene (rerun with veridem run):\n"
           << testing::as_scene_toml(s, "linear_spring = { k = 1e8 }\n");
  RC_ASSERT(cell_list_pairs(s, r_max) == expected);
}

RC_GTEST_PROP(CellList, EqualsAllPairsInDouble, ()) { check_equal_sets<double>(*testing::system_recipes()); }
RC_GTEST_PROP(CellList, EqualsAllPairsInFloat128, ()) { check_equal_sets<float128>(*testing::system_recipes(60)); }

TEST(CellList, RefusesABoxTooSmallForUniqueMinimumImages) {
  testing::SystemRecipe r{10, 500, 500, {1, 1, 1}, {0, 0, 0}, 7};
  System<double> s = testing::build_system<double>(r);
  s.box.reference_edges.y() = 4 * 500e-6;  // exactly 4 r_max: a contact could reach two images
  CellList<double> cells;
  EXPECT_THROW(cells.build(s, 500e-6), std::runtime_error);
}

}  // namespace test_partition
}  // namespace veridem
