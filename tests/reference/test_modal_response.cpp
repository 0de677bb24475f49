// Unit tests of the closed-form modal machinery behind the two-body solver
// (detail/characteristic_cubic.hpp, detail/modal_response.hpp).
#include "reference/detail/characteristic_cubic.hpp"
#include "reference/detail/linear_system3.hpp"
#include "reference/detail/modal_response.hpp"

#include "test_support.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace veridem::reference::testing {
namespace test_modal_response {

using detail::factor_characteristic_cubic;
using detail::FactoredCubic;
using detail::ScalarResponse;

// Coefficients of (l - l0)[(l + alpha)^2 - D].
std::array<Real, 3> expand(const FactoredCubic& f) {
  const Real b1 = 2 * f.alpha, b0 = f.alpha * f.alpha - f.D;  // pair: l^2 + b1 l + b0
  return {b1 - f.lambda0, b0 - f.lambda0 * b1, -f.lambda0 * b0};
}

// The factorisation reproduces the coefficients (Vieta) to rounding: each
// coefficient is a sum of <= 3 products of roots, ~8 eps relative to the
// largest product, bounded here by B^n with B the root bound.
TEST(CharacteristicCubic, FactorisationReproducesCoefficients) {
  using std::abs;
  using std::max;
  struct Case {
    Real a2, a1, a0;
  };
  // complex pair; three distinct real roots (-1,-2,-7); a double root (-1,-1,-5);
  // a zero root; a stiff mixture of scales
  const Case cases[] = {{Real(3), Real(10), Real(2)},  {Real(10), Real(23), Real(14)}, {Real(7), Real(11), Real(5)},
                        {Real(4), Real(13), Real(0)},  {Real("2e6"), Real("2e14"), Real("4e17")}};
  for (const auto& c : cases) {
    const FactoredCubic f = factor_characteristic_cubic(c.a2, c.a1, c.a0);
    const auto a = expand(f);
    const Real B = max({c.a2, Real(sqrt(c.a1)), Real(cbrt(c.a0))}) * 2;
    EXPECT_TRUE(near(a[0], c.a2, 64 * kEps * B));
    EXPECT_TRUE(near(a[1], c.a1, 64 * kEps * B * B));
    EXPECT_TRUE(near(a[2], c.a0, 64 * kEps * B * B * B));
  }
  // The double root (-1,-1,-5) becomes the pair (D = 0), -5 the isolated root.
  const FactoredCubic f = factor_characteristic_cubic(Real(7), Real(11), Real(5));
  EXPECT_TRUE(near(f.lambda0, Real(-5), 64 * kEps * 5));
  EXPECT_TRUE(near(f.D, Real(0), 64 * kEps * 25));
}

// The characteristic coefficients of the contact matrix (C1) of
// two_body_collision.hpp equal the closed forms quoted there:
//   a2 = (gamma+gamma_b)(1/m1+1/m2), a1 = k/m_red + gamma_b(gamma_b+2 gamma)/(m1 m2),
//   a0 = 2 k gamma_b/(m1 m2).
TEST(CharacteristicCubic, ContactMatrixCoefficients) {
  const Real m1("1.3e-6"), m2("2.9e-5"), k("1e8"), g("0.7"), gb("0.2");
  const detail::Mat3 A{{{Real(0), Real(1), Real(-1)},
                        {-k / m1, -(g + gb) / m1, g / m1},
                        {k / m2, g / m2, -(g + gb) / m2}}};
  const auto c = detail::characteristic_coefficients(A);
  const Real m_red = m1 * m2 / (m1 + m2);
  EXPECT_TRUE(near_rel(c.a2, (g + gb) * (1 / m1 + 1 / m2), 64 * kEps));
  // a1 and a0 are differences of products ~ (gamma/m)^2 and k gamma/m^2: rounding relative to those.
  EXPECT_TRUE(near(c.a1, k / m_red + gb * (gb + 2 * g) / (m1 * m2), 64 * kEps * (k / m_red + (g + gb) * (g + gb) / (m1 * m2))));
  EXPECT_TRUE(near(c.a0, 2 * k * gb / (m1 * m2), 64 * kEps * k * (g + gb) / (m1 * m1)));
}

TEST(CharacteristicCubic, RejectsTripleRoot) {
  EXPECT_THROW(factor_characteristic_cubic(Real(3), Real(3), Real(1)), std::domain_error);  // (l+1)^3
}

// g = e^{-alpha t}(a cos wt + b sin wt) (g0 = 0): zeros at w t = atan2(-a, b) + n pi.
TEST(ScalarResponse, OscillatoryZerosAreExact) {
  using std::atan2;
  using std::exp;
  const Real alpha("0.3"), w(2), a(1), b("0.5");
  const FactoredCubic roots{Real(-1), alpha, -w * w};
  // g(0) = a, g'(0) = -alpha a + w b, g''(0) = (alpha^2 - w^2) a - 2 alpha w b
  const ScalarResponse g(roots, a, -alpha * a + w * b, (alpha * alpha - w * w) * a - 2 * alpha * w * b);
  const auto z = g.zeros(5, false);
  ASSERT_EQ(z.size(), 5u);
  const Real pi = boost::math::constants::pi<Real>();
  Real first = atan2(-a, b);
  if (first <= 0) first += pi;
  for (int n = 0; n < 5; ++n) EXPECT_TRUE(near(z[n], (first + n * pi) / w, 64 * kEps * (n + 1)));
  EXPECT_TRUE(near(g.value(Real("0.7")), exp(-alpha * Real("0.7")) * (a * cos(w * Real("0.7")) + b * sin(w * Real("0.7"))),
                   16 * kEps));
}

// g = c + cos t with c = 1 - 1e-30: two zeros 2.8e-15 apart around t = pi,
// which any sampling scheme would miss; the monotone pieces separate them.
TEST(ScalarResponse, FindsNearlyTangentPairOfZeros) {
  using std::acos;
  const Real c = 1 - Real("1e-30");
  const FactoredCubic roots{Real(0), Real(0), Real(-1)};  // l (l^2 + 1)
  const ScalarResponse g(roots, c + 1, Real(0), Real(-1));
  const auto z = g.zeros(2, false);
  ASSERT_EQ(z.size(), 2u);
  const Real pi = boost::math::constants::pi<Real>();
  const Real offset = pi - acos(-c);  // zeros at pi -+ offset
  // A double-root-like zero is ill conditioned: rounding eps in g moves it by
  // eps/|g'| with |g'| = sin(offset) ~ 1.4e-15.
  const Real tol = 64 * kEps / offset;
  EXPECT_TRUE(near(z[0], pi - offset, tol));
  EXPECT_TRUE(near(z[1], pi + offset, tol));
}

// Three real modes e^{-t/2}, e^{-t}, e^{-3t} combined to vanish at t = 1 and t = 2.
TEST(ScalarResponse, NonOscillatoryTwoZeros) {
  using std::exp;
  // c1 e^{-1} + c2 e^{-3} = -e^{-1/2},  c1 e^{-2} + c2 e^{-6} = -e^{-1}
  const Real e1 = exp(Real(-1)), e2 = exp(Real(-2)), e3 = exp(Real(-3)), e6 = exp(Real(-6));
  const Real r1 = -exp(-Real(1) / 2), r2 = -e1;
  const Real det = e1 * e6 - e3 * e2;
  const Real c1 = (r1 * e6 - e3 * r2) / det, c2 = (e1 * r2 - r1 * e2) / det;
  const FactoredCubic roots{-Real(1) / 2, Real(2), Real(1)};  // pair -1, -3
  const Real g = 1 + c1 + c2, g1 = -Real(1) / 2 - c1 - 3 * c2, g2 = Real(1) / 4 + c1 + 9 * c2;
  const ScalarResponse resp(roots, g, g1, g2);
  const auto z = resp.zeros(3, false);
  ASSERT_EQ(z.size(), 2u);
  // Coefficients c1, c2 ~ 10 carry ~10 eps each; slopes at the zeros are O(0.1).
  EXPECT_TRUE(near(z[0], Real(1), 2000 * kEps));
  EXPECT_TRUE(near(z[1], Real(2), 2000 * kEps));
}

// Double root (D = 0 exactly): g = e^{-t}(1 - t/2), one zero at t = 2; and
// starting at a zero of a monotone response there is no other.
TEST(ScalarResponse, DoubleRootAndStartAtZero) {
  const FactoredCubic roots{Real(-3), Real(1), Real(0)};
  // g = e^{-t}(1 - t/2): g(0) = 1, g' = -3/2, g'' = 2
  const ScalarResponse g(roots, Real(1), -Real(3) / 2, Real(2));
  const auto z = g.first_zero(false);
  ASSERT_TRUE(z.has_value());
  EXPECT_TRUE(near(*z, Real(2), 64 * kEps));
  // h = t e^{-t}: starts at zero, positive afterwards.
  const ScalarResponse h(roots, Real(0), Real(1), Real(-2));
  EXPECT_FALSE(h.first_zero(true).has_value());
}

// integral() against adaptive Gauss-Kronrod (relative tolerance 1e-46) for an
// oscillatory, an overdamped and a zero-root response.
TEST(ScalarResponse, IntegralMatchesQuadrature) {
  using Quadrature = boost::math::quadrature::gauss_kronrod<Real, 61>;
  const FactoredCubic cases[] = {{Real(-2), Real(1), Real(-4)}, {Real("-0.2"), Real(3), Real(4)}, {Real(0), Real(1), Real(-9)}};
  for (const auto& roots : cases) {
    const ScalarResponse g(roots, Real("0.3"), Real(-2), Real(5));
    const Real T("2.5");
    const Real q = Quadrature::integrate([&](const Real& t) { return g.value(t); }, Real(0), T, 20, Real("1e-46"));
    EXPECT_TRUE(near(g.integral(T), q, Real("1e-44")));  // |integral| ~ 1: quadrature 1e-46, margin 100
  }
}

// The series branch of the damped pair basis (|D t^2| <= 1) joins the closed
// forms, and e^{-sigma t} is applied without overflow for large t.
TEST(ScalarResponse, PairBasisSeriesMatchesClosedForms) {
  for (const Real& D : {Real(4), Real(-4)}) {
    const Real t_in = Real(1) / 2 * (1 - Real("1e-30")), t_out = Real(1) / 2 * (1 + Real("1e-30"));
    Real c_in, s_in, c_out, s_out;
    detail::damped_pair_basis(Real(0), D, t_in, c_in, s_in);
    detail::damped_pair_basis(Real(0), D, t_out, c_out, s_out);
    // C, S change by O(1e-30) across the 2e-30 step; well below that is rounding.
    EXPECT_TRUE(near(c_in, c_out, Real("1e-29")));
    EXPECT_TRUE(near(s_in, s_out, Real("1e-29")));
    Real c, s;
    detail::damped_pair_basis(Real(0), D, Real("0.3"), c, s);
    const Real expected_c = D > 0 ? Real(cosh(Real("0.6"))) : Real(cos(Real("0.6")));
    const Real expected_s = D > 0 ? Real(sinh(Real("0.6")) / 2) : Real(sin(Real("0.6")) / 2);
    EXPECT_TRUE(near(c, expected_c, 16 * kEps));
    EXPECT_TRUE(near(s, expected_s, 16 * kEps));
  }
  // e^{-3t} cosh(2t) at t = 1e9 is e^{-1e9}/2 (plus e^{-5e9}/2, which
  // underflows): within Real's exponent range (|ln| < 1.49e9), although
  // cosh(2e9) alone would overflow. Both sides take exp of the same exact
  // argument: a few eps.
  Real c, s;
  detail::damped_pair_basis(Real(3), Real(4), Real("1e9"), c, s);
  EXPECT_GT(c, Real(0));
  EXPECT_TRUE(near_rel(c, exp(-Real("1e9")) / 2, 16 * kEps));
}

}  // namespace test_modal_response
}  // namespace veridem::reference::testing
