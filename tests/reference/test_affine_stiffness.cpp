// The affine stiffness (affine_stiffness.hpp) against finite differences of
// the stress of an explicitly deformed contact network, and its isotropic
// projections against the Voigt formulas.
#include "reference/affine_stiffness.hpp"

#include "test_support.hpp"

#include <boost/multiprecision/float128.hpp>

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace veridem::reference::testing {
namespace test_affine_stiffness {

using Contacts = std::vector<ContactData<Real>>;

// A random pre-stressed network: normals uniform on the sphere, branch lengths
// 0.8..1.2 mm, stiffnesses 0.5..2 x 1e8 N/m, overlaps 0..1 % of the branch.
Contacts random_network(unsigned seed, int n) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> unit(0, 1);
  Contacts contacts;
  for (int c = 0; c < n; ++c) {
    using std::sqrt;
    std::array<Real, 3> v{Real(gauss(rng)), Real(gauss(rng)), Real(gauss(rng))};
    const Real norm = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (auto& x : v) x /= norm;
    const Real l = Real("1e-3") * (Real("0.8") + Real(unit(rng)) * Real("0.4"));
    const Real k = Real("1e8") * (Real("0.5") + Real(unit(rng)) * Real("1.5"));
    contacts.push_back({l, v, k * l * Real(unit(rng)) / 100, k});
  }
  return contacts;
}

// Natural stress scale S = (1/V) sum (k l^2 + |f| l).
Real stress_scale(const Contacts& contacts, const Real& V) {
  using std::abs;
  Real s = 0;
  for (const auto& c : contacts) s += (c.stiffness * c.branch_length + abs(c.normal_force)) * c.branch_length;
  return s / V;
}

Real det3(const Tensor2<Real>& a) {
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

// Cauchy stress after the affine, compression-positive strain eps: every branch
// l -> (I - eps) l, force f + k (l - l'), current volume V det(I - eps).
Tensor2<Real> deformed_stress(const Contacts& contacts, const Real& V, const Tensor2<Real>& eps) {
  using std::sqrt;
  Tensor2<Real> F{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) F[i][j] = (i == j ? Real(1) : Real(0)) - eps[i][j];
  Contacts deformed;
  for (const auto& c : contacts) {
    std::array<Real, 3> l{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) l[i] += F[i][j] * c.normal[j] * c.branch_length;
    const Real length = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    deformed.push_back({length, {l[0] / length, l[1] / length, l[2] / length},
                        c.normal_force + c.stiffness * (c.branch_length - length), c.stiffness});
  }
  return contact_stress(deformed, V * det3(F));
}

// 4th-order central difference of sigma along the unit symmetric strain E
// (E_kl = E_lk = 1), against C : E. Step h = 1e-10. The stress of the deformed
// network is a rational function of eps whose n-th derivatives are bounded by
// ~ n! S, so the truncation error is <= h^4 5! S/30 = 4 h^4 S, and rounding
// (~10 eps S per stress) contributes (18/12) 10 eps S / h; tolerance 10x the sum.
TEST(AffineStiffness, MatchesFiniteDifferencesOfDeformedNetwork) {
  const Contacts contacts = random_network(7, 40);
  const Real V("1e-8");
  const Tensor4<Real> C = affine_stiffness(contacts, V);
  const Real S = stress_scale(contacts, V);
  const Real h("1e-10");
  const Real tol = 10 * (4 * h * h * h * h + 15 * kEps / h) * S;
  for (int k = 0; k < 3; ++k) {
    for (int l = k; l < 3; ++l) {
      Tensor2<Real> E{};
      E[k][l] = E[l][k] = 1;
      const auto at = [&](int steps) {
        Tensor2<Real> eps{};
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) eps[i][j] = E[i][j] * h * steps;
        return deformed_stress(contacts, V, eps);
      };
      const auto s_m2 = at(-2), s_m1 = at(-1), s_p1 = at(1), s_p2 = at(2);
      const Tensor2<Real> predicted = double_contraction(C, E);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const Real fd = (-s_p2[i][j] + 8 * s_p1[i][j] - 8 * s_m1[i][j] + s_m2[i][j]) / (12 * h);
          EXPECT_TRUE(near(fd, predicted[i][j], tol)) << "ij = " << i << j << ", kl = " << k << l;
        }
    }
  }
}

// Minor symmetries, and the Voigt moduli as isotropic projections of C:
// K = C_iijj/9, G = (3 C_ijij - C_iijj)/30. Each entry is a sum of ~40 terms
// with a few roundings each (<= 200 eps S); projections sum 9 entries.
TEST(AffineStiffness, SymmetriesAndVoigtProjections) {
  const Contacts contacts = random_network(11, 40);
  const Real V("1e-8");
  const Tensor4<Real> C = affine_stiffness(contacts, V);
  const Real S = stress_scale(contacts, V);
  Real iijj = 0, ijij = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      iijj += C[i][i][j][j];
      ijij += C[i][j][i][j];
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          EXPECT_TRUE(near(C[i][j][k][l], C[j][i][k][l], 200 * kEps * S));
          EXPECT_TRUE(near(C[i][j][k][l], C[i][j][l][k], 200 * kEps * S));
        }
    }
  EXPECT_TRUE(near(affine_bulk_modulus(contacts, V), iijj / 9, 2000 * kEps * S));
  EXPECT_TRUE(near(affine_shear_modulus(contacts, V), (3 * ijij - iijj) / 30, 2000 * kEps * S));
  EXPECT_GT(iijj, Real(0));  // compression-positive convention: compressing raises the pressure
}

// The templates instantiate in double and float128 and agree with 50 digits
// to a few hundred of their epsilons (relative to S).
TEST(AffineStiffness, DoubleAndFloat128Agree) {
  using boost::multiprecision::float128;
  const Contacts contacts = random_network(3, 20);
  const Real V("1e-8");
  const Real S = stress_scale(contacts, V);
  std::vector<ContactData<double>> cd;
  std::vector<ContactData<float128>> cq;
  for (const auto& c : contacts) {
    cd.push_back({static_cast<double>(c.branch_length),
                  {static_cast<double>(c.normal[0]), static_cast<double>(c.normal[1]), static_cast<double>(c.normal[2])},
                  static_cast<double>(c.normal_force), static_cast<double>(c.stiffness)});
    cq.push_back({static_cast<float128>(c.branch_length),
                  {static_cast<float128>(c.normal[0]), static_cast<float128>(c.normal[1]),
                   static_cast<float128>(c.normal[2])},
                  static_cast<float128>(c.normal_force), static_cast<float128>(c.stiffness)});
  }
  const Real K = affine_bulk_modulus(contacts, V);
  const Real G = affine_shear_modulus(contacts, V);
  const Real eps_d(std::numeric_limits<double>::epsilon());
  const Real eps_q(std::numeric_limits<float128>::epsilon());
  const double Vd = static_cast<double>(V);
  const float128 Vq = static_cast<float128>(V);
  EXPECT_TRUE(near(Real(affine_bulk_modulus(cd, Vd)), K, 500 * eps_d * S));
  EXPECT_TRUE(near(Real(affine_shear_modulus(cd, Vd)), G, 500 * eps_d * S));
  EXPECT_TRUE(near(Real(affine_bulk_modulus(cq, Vq)), K, 500 * eps_q * S));
  EXPECT_TRUE(near(Real(affine_shear_modulus(cq, Vq)), G, 500 * eps_q * S));
  const auto C = affine_stiffness(cd, Vd);
  EXPECT_TRUE(near(Real(C[0][1][0][1]), affine_stiffness(contacts, V)[0][1][0][1], 500 * eps_d * S));
}

}  // namespace test_affine_stiffness
}  // namespace veridem::reference::testing
