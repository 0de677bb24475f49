// Cubic-lattice elastic constants (lattice_elastic_constants.hpp) re-derived
// by evaluating the general affine formula (affine_stiffness.hpp) on explicitly
// built neighbour shells.
#include "reference/affine_stiffness.hpp"
#include "reference/lattice_elastic_constants.hpp"

#include "test_support.hpp"

#include <boost/multiprecision/float128.hpp>

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace veridem::reference::testing {
namespace test_lattice_elastic_constants {

const Real kRadius("0.5e-3"), kSpring("1e8");

// FCC nearest-neighbour shell: all permutations of (+-1, +-1, 0)/sqrt2.
std::vector<std::array<Real, 3>> fcc_shell() {
  using std::sqrt;
  const Real s = 1 / sqrt(Real(2));
  std::vector<std::array<Real, 3>> shell;
  for (int zero_axis = 0; zero_axis < 3; ++zero_axis)
    for (const int a : {-1, 1})
      for (const int b : {-1, 1}) {
        std::array<Real, 3> n{};
        const int i = (zero_axis + 1) % 3, j = (zero_axis + 2) % 3;
        n[i] = a * s;
        n[j] = b * s;
        shell.push_back(n);
      }
  return shell;
}

std::vector<std::array<Real, 3>> simple_cubic_shell() {
  std::vector<std::array<Real, 3>> shell;
  for (int axis = 0; axis < 3; ++axis)
    for (const int sign : {-1, 1}) {
      std::array<Real, 3> n{};
      n[axis] = Real(sign);
      shell.push_back(n);
    }
  return shell;
}

// BCC nearest-neighbour shell: the eight (+-1, +-1, +-1)/sqrt3.
std::vector<std::array<Real, 3>> bcc_shell() {
  using std::sqrt;
  const Real s = 1 / sqrt(Real(3));
  std::vector<std::array<Real, 3>> shell;
  for (const int a : {-1, 1})
    for (const int b : {-1, 1})
      for (const int c : {-1, 1}) shell.push_back({a * s, b * s, c * s});
  return shell;
}

// One particle's contacts: half the shell (each contact is shared by two particles).
std::vector<ContactData<Real>> contacts_of_one_particle(const std::vector<std::array<Real, 3>>& shell,
                                                         const Real& overlap) {
  const Real r = 2 * kRadius - overlap;
  std::vector<ContactData<Real>> contacts;
  for (const auto& n : shell) {
    const bool first_of_pair = n[0] > 0 || (n[0] == 0 && (n[1] > 0 || (n[1] == 0 && n[2] > 0)));
    if (first_of_pair) contacts.push_back({r, n, kSpring * overlap, kSpring});
  }
  return contacts;
}

// Compare the general formula on the shell with the closed forms. Entries of
// C are sums of <= 6 terms of size ~k/r with a few roundings each, the closed
// forms ~8 roundings: 100 eps k/r bounds the difference (~1e-45 relative).
void expect_cubic(const Tensor4<Real>& C, const Tensor2<Real>& sigma0, const CubicElasticConstants<Real>& c,
                  const Real& scale) {
  const Real tol = 100 * kEps * scale;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_TRUE(near(sigma0[i][j], i == j ? c.p0 : Real(0), tol));
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          Real expected = 0;
          if (i == j && k == l) expected = (i == k) ? c.C11 : c.C12;
          else if ((i == k && j == l) || (i == l && j == k)) expected = c.C44;
          EXPECT_TRUE(near(C[i][j][k][l], expected, tol)) << "ijkl = " << i << j << k << l;
        }
    }
}

TEST(LatticeElasticConstants, FccShellIsTwelveUnitVectorsClosedUnderInversion) {
  const auto shell = fcc_shell();
  ASSERT_EQ(shell.size(), 12u);
  std::set<std::array<Real, 3>> unique(shell.begin(), shell.end());
  EXPECT_EQ(unique.size(), 12u);
  for (const auto& n : shell) {
    EXPECT_TRUE(near(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], Real(1), 4 * kEps));
    EXPECT_EQ(unique.count({-n[0], -n[1], -n[2]}), 1u);
  }
}

// FCC: V_p = a^3/4 with cubic cell a = r sqrt2 (4 particles per cell) = r^3/sqrt2.
TEST(LatticeElasticConstants, FccClosedFormsMatchGeneralAffineFormula) {
  using std::sqrt;
  for (const Real& overlap : {Real(0), kRadius / 100, kRadius / 7}) {
    const Real r = 2 * kRadius - overlap;
    const auto contacts = contacts_of_one_particle(fcc_shell(), overlap);
    ASSERT_EQ(contacts.size(), 6u);
    const Real V = r * r * r / sqrt(Real(2));
    const auto c = fcc_elastic_constants(kRadius, kSpring, overlap);
    expect_cubic(affine_stiffness(contacts, V), contact_stress(contacts, V), c, kSpring / r);
    // K = (C11 + 2 C12)/3, and the Voigt moduli of affine_stiffness.hpp: for a
    // cubic crystal K_aff = K and G_aff = (C11 - C12 + 3 C44)/5.
    const Real tol = 100 * kEps * kSpring / r;
    EXPECT_TRUE(near(c.K, (c.C11 + 2 * c.C12) / 3, tol));
    EXPECT_TRUE(near(affine_bulk_modulus(contacts, V), c.K, tol));
    EXPECT_TRUE(near(affine_shear_modulus(contacts, V), (c.C11 - c.C12 + 3 * c.C44) / 5, tol));
  }
}

TEST(LatticeElasticConstants, SimpleCubicClosedFormsMatchGeneralAffineFormula) {
  for (const Real& overlap : {Real(0), kRadius / 100, kRadius / 7}) {
    const Real r = 2 * kRadius - overlap;
    const auto contacts = contacts_of_one_particle(simple_cubic_shell(), overlap);
    ASSERT_EQ(contacts.size(), 3u);
    const Real V = r * r * r;
    const auto c = simple_cubic_elastic_constants(kRadius, kSpring, overlap);
    expect_cubic(affine_stiffness(contacts, V), contact_stress(contacts, V), c, kSpring / r);
    EXPECT_TRUE(near(c.K, (c.C11 + 2 * c.C12) / 3, 100 * kEps * kSpring / r));
  }
}

// BCC: cube a = 2r/sqrt3, 2 particles per cube, V_p = a^3/2 = 4 r^3/(3 sqrt3).
TEST(LatticeElasticConstants, BccClosedFormsMatchGeneralAffineFormula) {
  using std::sqrt;
  for (const Real& overlap : {Real(0), kRadius / 100, kRadius / 7}) {
    const Real r = 2 * kRadius - overlap;
    const auto contacts = contacts_of_one_particle(bcc_shell(), overlap);
    ASSERT_EQ(contacts.size(), 4u);
    const Real V = 4 * r * r * r / (3 * sqrt(Real(3)));
    const auto c = bcc_elastic_constants(kRadius, kSpring, overlap);
    expect_cubic(affine_stiffness(contacts, V), contact_stress(contacts, V), c, kSpring / r);
    EXPECT_TRUE(near(c.K, (c.C11 + 2 * c.C12) / 3, 100 * kEps * kSpring / r));
    EXPECT_TRUE(near(c.C11 - c.C12, -2 * c.p0, 100 * kEps * kSpring / r));  // no tetragonal shear rigidity
  }
}

// The probe helpers equal C : d eps of the full tensor; dP = 0 for pure shear.
TEST(LatticeElasticConstants, ProbeResponsesMatchTensorContraction) {
  using std::sqrt;
  const Real overlap = kRadius / 50, r = 2 * kRadius - overlap;
  const auto contacts = contacts_of_one_particle(fcc_shell(), overlap);
  const auto C = affine_stiffness(contacts, r * r * r / sqrt(Real(2)));
  const auto c = fcc_elastic_constants(kRadius, kSpring, overlap);
  const Real e("1e-6");
  const Real tol = 100 * kEps * kSpring / r * e;
  Tensor2<Real> shear{}, volumetric{};
  shear[0][0] = e;
  shear[2][2] = -e;
  for (int i = 0; i < 3; ++i) volumetric[i][i] = e;
  const auto s = double_contraction(C, shear);
  const auto v = double_contraction(C, volumetric);
  const auto ps = pure_shear_response(c, e);
  const auto pv = volumetric_response(c, e);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(near(s[i][i], ps.d_sigma[i], tol));
    EXPECT_TRUE(near(v[i][i], pv.d_sigma[i], tol));
  }
  EXPECT_EQ(ps.d_pressure, Real(0));
  EXPECT_TRUE(near((v[0][0] + v[1][1] + v[2][2]) / 3, pv.d_pressure, tol));
}

// At vanishing overlap, in units of k* = k/(2R) = k/r: K/k* = 2 sqrt2/3.
TEST(LatticeElasticConstants, FccBulkModulusAtContact) {
  using std::sqrt;
  const auto c = fcc_elastic_constants(kRadius, kSpring, Real(0));
  EXPECT_TRUE(near(c.K / (kSpring / (2 * kRadius)), 2 * sqrt(Real(2)) / 3, 16 * kEps));
}

// The templates in double and float128 agree with 50 digits to a few of their epsilons.
TEST(LatticeElasticConstants, DoubleAndFloat128Agree) {
  using boost::multiprecision::float128;
  const Real overlap = kRadius / 30;
  const auto ref = fcc_elastic_constants(kRadius, kSpring, overlap);
  const auto d = fcc_elastic_constants(static_cast<double>(kRadius), static_cast<double>(kSpring),
                                       static_cast<double>(overlap));
  const auto q = fcc_elastic_constants(static_cast<float128>(kRadius), static_cast<float128>(kSpring),
                                       static_cast<float128>(overlap));
  const Real scale = kSpring / (2 * kRadius);
  const Real tol_d = 32 * Real(std::numeric_limits<double>::epsilon()) * scale;
  const Real tol_q = 32 * Real(std::numeric_limits<float128>::epsilon()) * scale;
  EXPECT_TRUE(near(Real(d.C11), ref.C11, tol_d));
  EXPECT_TRUE(near(Real(d.C44), ref.C44, tol_d));
  EXPECT_TRUE(near(Real(q.C11), ref.C11, tol_q));
  EXPECT_TRUE(near(Real(q.C12), ref.C12, tol_q));
  EXPECT_TRUE(near(Real(q.K), ref.K, tol_q));
}

}  // namespace test_lattice_elastic_constants
}  // namespace veridem::reference::testing
