// The HCP moduli (reference/hcp_lattice_moduli.hpp) against the general
// affine formula (A2) of affine_stiffness.hpp on the 12-bond shell, and the
// structural facts the header derives: the volumetric probe loads nothing
// (B, A2 affine), the deviatoric relaxation leaves the pressure alone (A1
// affine), it lowers G (and only G), B equals FCC's.  A1 = A2 = 0 here: the
// pressure response of ideal HCP is isotropic (C11 + C12 + C13 = 2 C13 + C33
// with central nearest-neighbour springs, measured to 1e-48 below), so
// I : C : D = 0 for every traceless D — in any orientation.  HCP's value as an
// oracle is G, the first lattice modulus with a nonzero non-affine part.
#include "reference/affine_stiffness.hpp"
#include "reference/hcp_lattice_moduli.hpp"
#include "reference/lattice_elastic_constants.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace veridem::reference::testing {
namespace test_hcp_lattice_moduli {

const Real kRadius("1e-3"), kSpring("1e8");
Real k_star() { return kSpring / (2 * kRadius); }
Real roundoff() { return 1000 * kEps * k_star(); }  // sums of 12 terms <= 2 k/d, tens of roundings each

TEST(HcpLatticeModuli, ShellIsTwelveNeighboursAtTheContactDistance) {
  using std::sqrt;
  const Real d = 2 * kRadius - kRadius / 50;
  const auto shell = hcp_shell_of_a(d);
  ASSERT_EQ(shell.size(), 12u);
  std::array<Real, 3> sum{};
  for (const auto& l : shell) {
    EXPECT_TRUE(near(sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]), d, 10 * kEps * d));
    for (int a = 0; a < 3; ++a) sum[a] += l[a];
  }
  for (int a = 0; a < 3; ++a) EXPECT_TRUE(near(sum[a], Real(0), 10 * kEps * d));
}

TEST(HcpLatticeModuli, AffinePartEqualsTheGeneralFormula) {
  using std::sqrt;
  for (const Real& delta0 : {Real(0), kRadius / 100, kRadius / 10}) {
    const Real d = 2 * kRadius - delta0;
    std::vector<ContactData<Real>> contacts;  // one sphere's 12 bonds, each with weight 1/2: halve k and f
    for (const auto& l : hcp_shell_of_a(d))
      contacts.push_back({d, {l[0] / d, l[1] / d, l[2] / d}, kSpring * delta0 / 2, kSpring / 2});
    const Tensor4<Real> C = affine_stiffness(contacts, d * d * d / sqrt(Real(2)));
    for (const auto& dir : {volumetric_direction, deviatoric_direction}) {
      Tensor2<Real> D{};
      for (int a = 0; a < 3; ++a) D[a][a] = Real(dir[a]);
      const Tensor2<Real> general = double_contraction(C, D);
      const HcpResponse<Real> r = hcp_stress_response(kRadius, kSpring, delta0, as_real<Real>(dir));
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) EXPECT_TRUE(near(r.affine[a][b], general[a][b], roundoff())) << a << b;
    }
  }
}

TEST(HcpLatticeModuli, OnlyTheShearModulusRelaxes) {
  for (const Real& delta0 : {kRadius / 100, kRadius / 10}) {
    const HcpResponse<Real> vol = hcp_stress_response(kRadius, kSpring, delta0, as_real<Real>(volumetric_direction));
    const HcpResponse<Real> dev = hcp_stress_response(kRadius, kSpring, delta0, as_real<Real>(deviatoric_direction));
    for (int a = 0; a < 3; ++a) EXPECT_TRUE(near(vol.w[a], Real(0), 1000 * kEps * kRadius)) << "b_B = 0 for D = I";
    using std::abs;
    EXPECT_GT(abs(dev.w[0]) + abs(dev.w[1]), kRadius / 100) << "the deviatoric step shifts B in the basal plane";
    const auto m = hcp_lattice_moduli(kRadius, kSpring, delta0);
    EXPECT_TRUE(near(m.relaxed.B, m.affine.B, roundoff()));
    EXPECT_TRUE(near(m.relaxed.A1, m.affine.A1, roundoff()));
    EXPECT_TRUE(near(m.relaxed.A2, m.affine.A2, roundoff()));
    EXPECT_LT(m.relaxed.G, m.affine.G - k_star() / 100);
    EXPECT_GT(m.relaxed.G, 0);
    // close-packed: the same radial sums as FCC, so the same bulk modulus
    EXPECT_TRUE(near(m.relaxed.B, fcc_elastic_constants(kRadius, kSpring, delta0).K, roundoff()));
    // isotropic pressure response: no cross moduli
    EXPECT_TRUE(near(m.relaxed.A1, Real(0), roundoff()));
    EXPECT_TRUE(near(m.relaxed.A2, Real(0), roundoff()));
    std::printf("[measured] hcp delta0/2R = %s: B/k* %.9f A1/k* %.9f A2/k* %.9f G/k* %.9f (affine G/k* %.9f), "
                "B shift per unit e / d (%.4g, %.4g, %.4g)\n",
                str(delta0 / (2 * kRadius)).c_str(), double(m.relaxed.B / k_star()), double(m.relaxed.A1 / k_star()),
                double(m.relaxed.A2 / k_star()), double(m.relaxed.G / k_star()), double(m.affine.G / k_star()),
                double(dev.w[0] / (2 * kRadius - delta0)), double(dev.w[1] / (2 * kRadius - delta0)),
                double(dev.w[2] / (2 * kRadius - delta0)));
  }
}

}  // namespace test_hcp_lattice_moduli
}  // namespace veridem::reference::testing
