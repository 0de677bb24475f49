// The Fourier count of unstable modes (reference/lattice_modes.hpp) against
// the counts derived by hand: SC 3 (n^2 - 1) (lambda_a(q) = 2k c_a - 2(f/d)(c_b + c_c),
// negative where c_a = 0 and (c_b, c_c) != 0), BCC 6 (n - 1) (the transverse
// face-diagonal modes polarised normal to the only two bonds with a phase),
// FCC 0; none of them floppy while the bonds are loaded.
#include "reference/lattice_modes.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

namespace veridem::reference::testing {
namespace test_lattice_modes {

// Zero within 1e-20 k: the trigonometric eigenvalue formula loses up to
// about sqrt(eps) ~ 1e-25 on (near-)degenerate triples; the unstable
// eigenvalues are O(f/d) >= 5e-4 k here.
const Real kRadius("1e-3"), kSpring("1e8"), kZero("1e-20");

TEST(LatticeModes, CountsEqualTheHandDerivations) {
  for (int n : {2, 3, 4})
    for (const Real& delta0 : {kRadius / 1000, kRadius / 10}) {
      const std::array<Real, 3> none{};
      const auto sc = lattice_mode_count(CubicLattice::simple_cubic, kRadius, kSpring, delta0, none, n, kZero);
      const auto bcc = lattice_mode_count(CubicLattice::bcc, kRadius, kSpring, delta0, none, n, kZero);
      const auto fcc = lattice_mode_count(CubicLattice::fcc, kRadius, kSpring, delta0, none, n, kZero);
      EXPECT_EQ(sc.negative, 3 * (n * n - 1)) << n;
      EXPECT_EQ(bcc.negative, 6 * (n - 1)) << n;
      EXPECT_EQ(fcc.negative, 0) << n;
      EXPECT_EQ(sc.zero + bcc.zero + fcc.zero, 0) << n;
    }
}

// Unloaded bonds (delta0 = 0) have no pre-stress term: the unstable modes
// become floppy (zero) ones, and FCC stays rigid.
TEST(LatticeModes, UnloadedBondsTurnTheUnstableModesFloppy) {
  const std::array<Real, 3> none{};
  const int n = 3;
  const auto sc = lattice_mode_count(CubicLattice::simple_cubic, kRadius, kSpring, Real(0), none, n, kZero);
  const auto bcc = lattice_mode_count(CubicLattice::bcc, kRadius, kSpring, Real(0), none, n, kZero);
  const auto fcc = lattice_mode_count(CubicLattice::fcc, kRadius, kSpring, Real(0), none, n, kZero);
  EXPECT_EQ(sc.negative + bcc.negative + fcc.negative, 0);
  EXPECT_EQ(sc.zero, 3 * (n * n - 1));
  EXPECT_EQ(bcc.zero, 6 * (n - 1));
  EXPECT_EQ(fcc.zero, 0);
}

}  // namespace test_lattice_modes
}  // namespace veridem::reference::testing
