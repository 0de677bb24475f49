// The tangent moduli of a pre-strained cubic lattice
// (reference/prestrained_lattice_moduli.hpp, (P1)-(P2)) against two other
// derivations inside reference/: the general affine formula (A2) of
// affine_stiffness.hpp evaluated on the strained shell, and the central
// difference of the exact finite-strain stress (strained_lattice.hpp).  And
// the property that makes it an oracle for cross moduli: A1 and A2 are
// nonzero and differ from each other and from G at a pure-shear pre-strain.
#include "reference/affine_stiffness.hpp"
#include "reference/lattice_elastic_constants.hpp"
#include "reference/prestrained_lattice_moduli.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace veridem::reference::testing {
namespace test_prestrained_lattice {

const Real kRadius("1e-3"), kSpring("1e8");
constexpr CubicLattice lattices[] = {CubicLattice::fcc, CubicLattice::simple_cubic, CubicLattice::bcc};
const char* name(CubicLattice l) { return l == CubicLattice::fcc ? "fcc" : l == CubicLattice::bcc ? "bcc" : "sc"; }

// A volume-conserving pure-shear pre-strain along the paper's axes (x
// compressed, z extended, compression positive): eps0 = s (1, 0, -1).
std::array<Real, 3> pure_shear(const Real& s) { return {s, Real(0), -s}; }

// The strained shell as contact data for affine_stiffness.hpp.
std::vector<ContactData<Real>> shell_contacts(CubicLattice lattice, const Real& delta0, const std::array<Real, 3>& eps0) {
  using std::sqrt;
  std::vector<ContactData<Real>> contacts;
  for (const auto& l : strained_shell(lattice, kRadius, delta0, eps0).branch) {
    const Real length = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    contacts.push_back({length, {l[0] / length, l[1] / length, l[2] / length}, kSpring * (2 * kRadius - length), kSpring});
  }
  return contacts;
}

Tensor2<Real> diagonal(const std::array<int, 3>& d) {
  Tensor2<Real> t{};
  for (int a = 0; a < 3; ++a) t[a][a] = Real(d[a]);
  return t;
}

// Entries are sums of <= 6 bond terms of size <= 2 k/d (|n_a| <= 1) with a
// few tens of roundings each: 1000 eps k/d bounds any difference of two
// evaluations in Real (~5e-48 relative).
Real roundoff_scale() { return 1000 * kEps * kSpring / (2 * kRadius); }

TEST(PrestrainedLattice, TangentEqualsTheGeneralAffineFormulaOnTheStrainedShell) {
  for (CubicLattice lattice : lattices)
    for (const Real& s : {Real(0), Real("0.004"), Real("-0.02")}) {
      const Real delta0 = kRadius / 10;  // delta0/d ~ 0.05: every bond still overlaps at |s| = 0.02
      ASSERT_GT(min_overlap(lattice, kRadius, delta0, pure_shear(s)), 0);
      const auto eps0 = pure_shear(s);
      const auto contacts = shell_contacts(lattice, delta0, eps0);
      const Tensor4<Real> C = affine_stiffness(contacts, strained_shell(lattice, kRadius, delta0, eps0).volume);
      for (const auto& d : {volumetric_direction, deviatoric_direction}) {
        const Tensor2<Real> general = double_contraction(C, diagonal(d));
        const Tensor2<Real> p2 = tangent_stress_response(lattice, kRadius, kSpring, delta0, eps0, as_real<Real>(d));
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            EXPECT_TRUE(near(p2[a][b], general[a][b], roundoff_scale())) << name(lattice) << " s " << str(s) << " " << a << b;
      }
    }
}

// sigma(eps0 + h d) - sigma(eps0 - h d) = 2 h sigma' + (h^3/3) sigma''' + ...:
// with h = 1e-12 the truncation is ~1e-24 sigma''' (sigma''' ~ 10 k/d, a
// few derivatives of exp and |l|), the cancellation eps |sigma| / h ~ 1e-39:
// tolerance 1e-22 k/d.
TEST(PrestrainedLattice, TangentIsTheDerivativeOfTheExactFiniteStrainStress) {
  const Real h("1e-12");
  for (CubicLattice lattice : lattices)
    for (const Real& s : {Real(0), Real("0.004"), Real("-0.02")}) {
      const Real delta0 = kRadius / 10;
      const auto eps0 = pure_shear(s);
      for (const auto& d : {volumetric_direction, deviatoric_direction}) {
        const auto dr = as_real<Real>(d);
        const Tensor2<Real> plus = secant_stress_response(lattice, kRadius, kSpring, delta0, eps0, dr, h);
        const Tensor2<Real> minus = secant_stress_response(lattice, kRadius, kSpring, delta0, eps0, dr, Real(-h));
        const Tensor2<Real> p2 = tangent_stress_response(lattice, kRadius, kSpring, delta0, eps0, dr);
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            EXPECT_TRUE(near(p2[a][b], (plus[a][b] + minus[a][b]) / 2, Real("1e-22") * kSpring / (2 * kRadius)))
                << name(lattice) << " s " << str(s) << " " << a << b;
      }
    }
}

// At zero pre-strain eq. (3) of the cubic constants: B = K, G = C11 - C12, A1 = A2 = 0.
TEST(PrestrainedLattice, ZeroPrestrainGivesTheCubicConstants) {
  for (const Real& delta0 : {Real(0), kRadius / 100, kRadius / 10}) {
    const std::array<Real, 3> zero{};
    const auto fcc = prestrained_lattice_moduli(CubicLattice::fcc, kRadius, kSpring, delta0, zero);
    const auto sc = prestrained_lattice_moduli(CubicLattice::simple_cubic, kRadius, kSpring, delta0, zero);
    const auto bcc = prestrained_lattice_moduli(CubicLattice::bcc, kRadius, kSpring, delta0, zero);
    const auto cf = fcc_elastic_constants(kRadius, kSpring, delta0), cs = simple_cubic_elastic_constants(kRadius, kSpring, delta0),
               cb = bcc_elastic_constants(kRadius, kSpring, delta0);
    for (const auto& [m, c] : {std::pair{fcc, cf}, std::pair{sc, cs}, std::pair{bcc, cb}}) {
      EXPECT_TRUE(near(m.B, c.K, roundoff_scale()));
      EXPECT_TRUE(near(m.G, c.C11 - c.C12, roundoff_scale()));
      EXPECT_TRUE(near(m.A1, Real(0), roundoff_scale()));
      EXPECT_TRUE(near(m.A2, Real(0), roundoff_scale()));
    }
  }
}

// The oracle's point: under a pure-shear pre-strain s, A1 and A2 are of
// order s k* and differ from each other (and from zero and G) by more than a
// million times any round-off tolerance used against them, so a swap, a
// dropped factor or a sign error between them fails.  The ratio A1/A2 is not
// 1: for the major-symmetric (Born) part of C, A1/A2 = 2/3 by eq. (3)'s
// normalisations (tr(C:D)/(3 sqrt3) against (sqrt3/2) D:C:I/3); the
// pre-stress terms, not major-symmetric, move it away from 2/3.
TEST(PrestrainedLattice, CrossModuliAreNonzeroAndDistinctUnderAPureShearPrestrain) {
  const Real k_star = kSpring / (2 * kRadius);
  for (const Real& s : {Real("0.004"), Real("-0.004"), Real("0.02")}) {
    const Real delta0 = kRadius / 10;
    const auto m = prestrained_lattice_moduli(CubicLattice::fcc, kRadius, kSpring, delta0, pure_shear(s));
    std::printf("[measured] fcc delta0/2R = 0.05, pre-strain s = %s: B/k* %.9f  A1/k* %.9f  A2/k* %.9f  G/k* %.9f  A1/A2 %.6f\n",
                str(s).c_str(), double(m.B / k_star), double(m.A1 / k_star), double(m.A2 / k_star), double(m.G / k_star),
                double(m.A1 / m.A2));
    using std::abs;
    EXPECT_GT(abs(m.A1), abs(s) * k_star / 10);
    EXPECT_GT(abs(m.A2), abs(s) * k_star / 10);
    EXPECT_GT(abs(m.A1 - m.A2), abs(s) * k_star / 100);
    EXPECT_GT(abs(m.A1 + m.A2), abs(s) * k_star / 100);  // a sign error between them shows as well
    EXPECT_GT(abs(m.G - m.A1), k_star / 10);
  }
}

// docs/model.md, "The cross moduli": at an equilibrium the tangent moduli obey
// A2 = (3/2) A1 + sigma_dev^s (a symmetric stiffness in the work-conjugate
// pairs (P, 3 eps_v), (2/3 sigma_dev, eps_dev), plus the pre-stress).  A
// Bravais lattice is an exact equilibrium, so the identity holds to the
// round-off of the moduli's sums, in every lattice and at every pre-strain,
// stable or not: a check of (P1)-(P2) derived independently of them.
TEST(PrestrainedLattice, CrossModuliObeyTheWorkConjugacyIdentity) {
  using std::abs;
  using std::sqrt;
  for (CubicLattice lattice : lattices)
    for (const Real& s : {Real(0), Real("0.004"), Real("-0.02")}) {
      const Real delta0 = kRadius / 10;
      const auto m = prestrained_lattice_moduli(lattice, kRadius, kSpring, delta0, pure_shear(s));
      const Tensor2<Real> sigma = lattice_stress_at_strain(lattice, kRadius, kSpring, delta0, pure_shear(s));
      const Real stress_dev_signed = sqrt(Real(3)) / 2 * (sigma[0][0] - sigma[2][2]);
      EXPECT_LE(abs(m.A2 - Real(3) / 2 * m.A1 - stress_dev_signed), roundoff_scale())
          << name(lattice) << " s = " << str(s) << ": A1 " << str(m.A1) << " A2 " << str(m.A2) << " sigma_dev^s "
          << str(stress_dev_signed);
      if (s != 0) {
        EXPECT_GT(abs(stress_dev_signed), 1e6 * roundoff_scale()) << "a pre-stress too small to test";
      }
    }
}

}  // namespace test_prestrained_lattice
}  // namespace veridem::reference::testing
