// For the types wider than double the neighbour list does its own
// arithmetic in double (partition/cell_list.hpp): the screening of
// candidates at a build and the displacements of the rebuild criterion.
// Its margins must keep every pair the wide type itself would list, and the
// criterion must stay sharp.  (That the contacts stay those of the all-pairs
// search in the wide type, every step of long runs, is
// NeighbourList.EqualsAllPairsEveryStep…InLongDouble.)
#include "support/hand_built.hpp"
#include "support/precisions.hpp"
#include "veridem/partition/all_pairs.hpp"
#include "veridem/partition/cell_list.hpp"

#include <gtest/gtest.h>

namespace veridem {
namespace test_wide_screen {

template <class T> class WideScreen : public ::testing::Test {};
using WideTypes = ::testing::Types<long double, float128, bin50>;
TYPED_TEST_SUITE(WideScreen, WideTypes, testing::PrecisionName);

// Two spheres of radius r = 1/3 mm (a value with bits beyond double's), at
// rest on a line along x at x0 and x0 + distance, y = z = L/2, L = 20 mm.
template <class T> struct TwoSpheres {
  T r = T(1) / 3000, skin = r / 5, L = T(20) / 1000;
  System<T> s;
  TwoSpheres(const T& x0, const T& distance) : s(testing::resting_pair_on_x(L, r, x0, x0 + distance)) {}
  T shell() const { return 2 * r + skin; }
};

// Whether the candidate test `|l|^2 < (r_i + r_j + s)^2` passes when done
// in U on the values of T rounded to U.
template <class U, class T> bool within_shell_in(const TwoSpheres<T>& p) {
  const auto& x = p.s.particles.position;
  const Vec3<U> L = p.s.box.edges().template cast<U>();
  const U reach = U(p.r) + U(p.r) + U(p.skin);
  const Vec3<U> a = x[0].template cast<U>(), b = x[1].template cast<U>();
  return minimum_image(a, b, L).squaredNorm() < reach * reach;
}

// A pair 4 eps_T inside the shell, placed where the same test rounded to
// double puts it on or beyond the shell (the rounding of the positions to
// double moves the distance by up to about 10^-15 of it, either way), must
// be listed; 100 such placements are tried.
TYPED_TEST(WideScreen, ListsAPairThatDoubleRoundingWouldPutOutsideTheShell) {
  using T = TypeParam;
  int tried = 0;
  for (int k = 0; k < 1000 && tried < 100; ++k) {
    const T x0 = T(1) / 300 + T(k) / 7000000;  // 3.33 mm and a little more each time
    const TwoSpheres<T> p(x0, TwoSpheres<T>(0, 0).shell() * (1 - 4 * std::numeric_limits<T>::epsilon()));
    if (!within_shell_in<T>(p) || within_shell_in<double>(p)) continue;
    ++tried;
    CellList<T> cells;
    cells.build(p.s, p.r, p.skin);
    EXPECT_EQ(cells.candidates(), 1u) << "placement " << k;
  }
  EXPECT_EQ(tried, 100) << "too few placements where rounding to double would lose the pair: the test shows nothing";
}

// The margin is round-off, not slack: a pair 10^-12 of the shell outside it
// (10^-16 m) is not listed.
TYPED_TEST(WideScreen, DoesNotListAPairJustOutsideTheShell) {
  using T = TypeParam;
  const TwoSpheres<T> p(T(1) / 300, TwoSpheres<T>(0, 0).shell() * (1 + T(1) / 1000000000000));
  CellList<T> cells;
  cells.build(p.s, p.r, p.skin);
  EXPECT_EQ(cells.candidates(), 0u);
}

// The criterion in double is still sharp: the pair just outside the shell,
// both spheres moving towards each other by (1 -+ 10^-6) s/2, touches only
// beyond the limit, and the list is kept only within it.
TYPED_TEST(WideScreen, TheRebuildCriterionIsSharpAtHalfTheSkinEach) {
  using T = TypeParam;
  for (const T& factor : {T(1) - T(1) / 1000000, T(1) + T(1) / 1000000}) {
    TwoSpheres<T> p(T(1) / 300, TwoSpheres<T>(0, 0).shell() * (1 + T(1) / 1000000000000));
    CellList<T> cells;
    cells.build(p.s, p.r, p.skin);
    ASSERT_EQ(cells.candidates(), 0u);
    const T d = factor * p.skin / 2;
    p.s.particles.position[0].x() += d;
    p.s.particles.position[1].x() -= d;
    bool touching = false;
    for_each_overlapping_pair_all_pairs(p.s, [&](std::size_t, std::size_t, const Vec3<T>&) { touching = true; });
    EXPECT_EQ(touching, factor > 1);
    EXPECT_EQ(cells.still_valid(p.s), factor < 1) << "factor " << to_decimal(factor);
  }
}

}  // namespace test_wide_screen
}  // namespace veridem
