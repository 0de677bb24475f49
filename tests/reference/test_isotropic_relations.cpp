// Micro-macro identities, eq. (1) deviatoric magnitude, closed-form symmetric
// eigenvalues and the Goncu-form fits (isotropic_relations.hpp).
#include "reference/affine_stiffness.hpp"
#include "reference/isotropic_relations.hpp"

#include "test_support.hpp"

#include <boost/multiprecision/float128.hpp>

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace veridem::reference::testing {
namespace test_isotropic_relations {

Tensor2<Real> random_symmetric(std::mt19937_64& rng, const Real& isotropic_part, const Real& deviatoric_size) {
  std::normal_distribution<double> gauss;
  Tensor2<Real> a{};
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) a[i][j] = a[j][i] = deviatoric_size * Real(gauss(rng));
  for (int i = 0; i < 3; ++i) a[i][i] += isotropic_part;
  return a;
}

Real frobenius(const Tensor2<Real>& a) {
  using std::sqrt;
  Real s = 0;
  for (const auto& row : a)
    for (const auto& x : row) s += x * x;
  return sqrt(s);
}

// The simulator's invariant form sqrt(3/2 s:s).
Real invariant_deviatoric_magnitude(const Tensor2<Real>& a) {
  using std::sqrt;
  const Real q = (a[0][0] + a[1][1] + a[2][2]) / 3;
  Real ss = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Real s = a[i][j] - (i == j ? q : Real(0));
      ss += s * s;
    }
  return sqrt(Real(3) / 2 * ss);
}

// Eigenvalues reproduce the invariants tr, |A|_F^2, det to rounding (each is a
// short sum of products: <= 64 eps |A|^n).
TEST(SymmetricEigenvalues, ReproduceInvariants) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Tensor2<Real> a = random_symmetric(rng, Real(trial % 3), Real(1));
    const auto ev = symmetric_eigenvalues(a);
    const Real n = frobenius(a);
    const Real det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    EXPECT_TRUE(near(ev[0] + ev[1] + ev[2], a[0][0] + a[1][1] + a[2][2], 64 * kEps * n));
    EXPECT_TRUE(near(ev[0] * ev[0] + ev[1] * ev[1] + ev[2] * ev[2], n * n, 64 * kEps * n * n));
    EXPECT_TRUE(near(ev[0] * ev[1] * ev[2], det, 64 * kEps * n * n * n));
    EXPECT_LE(ev[0], ev[1]);
    EXPECT_LE(ev[1], ev[2]);
  }
}

// A rotated diag(2, 2, 5): the repeated eigenvalue is found to rounding.
TEST(SymmetricEigenvalues, RepeatedEigenvalue) {
  using std::cos;
  using std::sin;
  const Real c = cos(Real("0.7")), s = sin(Real("0.7"));
  const Real R[3][3] = {{c, -s, Real(0)}, {s, c, Real(0)}, {Real(0), Real(0), Real(1)}};
  const Real d[3] = {Real(2), Real(5), Real(2)};
  Tensor2<Real> a{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) a[i][j] += R[i][k] * d[k] * R[j][k];
  const auto ev = symmetric_eigenvalues(a);
  EXPECT_TRUE(near(ev[0], Real(2), 1000 * kEps * 5));
  EXPECT_TRUE(near(ev[1], Real(2), 1000 * kEps * 5));
  EXPECT_TRUE(near(ev[2], Real(5), 1000 * kEps * 5));
}

// Eq. (1) from eigenvalues equals sqrt(3/2 s:s); both subtract the mean, so the
// bound is absolute in |A|: 64 eps |A|_F. Includes nearly isotropic tensors.
TEST(DeviatoricMagnitude, EigenvalueFormEqualsInvariantForm) {
  std::mt19937_64 rng(9);
  for (const Real& dev : {Real(1), Real("1e-8"), Real("1e-30")}) {
    for (int trial = 0; trial < 10; ++trial) {
      const Tensor2<Real> a = random_symmetric(rng, Real(3), dev);
      EXPECT_TRUE(near(deviatoric_magnitude(a), invariant_deviatoric_magnitude(a), 64 * kEps * frobenius(a)));
    }
  }
  // Pure-shear diag(e, 0, -e): magnitude sqrt3 e.
  using std::sqrt;
  const Real e("1e-4");
  EXPECT_TRUE(near(deviatoric_magnitude(std::array<Real, 3>{e, Real(0), -e}), sqrt(Real(3)) * e, 8 * kEps * e));
}

TEST(DeviatoricMagnitude, DoubleAndFloat128Instantiate) {
  using boost::multiprecision::float128;
  const Tensor2<double> a{{{1.0, 0.2, 0.0}, {0.2, 2.0, 0.1}, {0.0, 0.1, 3.0}}};
  Tensor2<Real> ar{};
  Tensor2<float128> aq{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      ar[i][j] = a[i][j];
      aq[i][j] = a[i][j];
    }
  const Real ref = deviatoric_magnitude(ar);
  EXPECT_TRUE(near(Real(deviatoric_magnitude(a)), ref, 64 * Real(std::numeric_limits<double>::epsilon()) * 4));
  EXPECT_TRUE(near(Real(deviatoric_magnitude(aq)), ref, 64 * Real(std::numeric_limits<float128>::epsilon()) * 4));
}

// P = (1/3V) sum f l equals tr(sigma)/3 of the contact stress.
TEST(MicroMacro, PressureIsTraceOfContactStress) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<ContactData<Real>> contacts;
  for (int c = 0; c < 30; ++c) {
    using std::sqrt;
    std::array<Real, 3> n{Real(unit(rng)) - Real(1) / 2, Real(unit(rng)) - Real(1) / 2, Real(unit(rng))};
    const Real norm = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (auto& x : n) x /= norm;
    contacts.push_back({Real("1e-3") * (1 + Real(unit(rng))), n, Real(unit(rng)), Real("1e8")});
  }
  const Real V("1e-7");
  const auto s = contact_stress(contacts, V);
  const Real P = pressure_from_contacts(contacts, V);
  EXPECT_TRUE(near(P, (s[0][0] + s[1][1] + s[2][2]) / 3, 200 * kEps * P));
}

// FCC at touching: every particle has C = 12 contacts and volume fraction
// nu = V_p / (r^3/sqrt2) = pi/(3 sqrt2), so F_v = nu C (g3 = 1 for equal spheres).
TEST(MicroMacro, FabricAndCoordinationOfFccPacking) {
  using std::sqrt;
  const Real R("0.5e-3"), r = 2 * R;
  const std::size_t N = 4;
  const Real Vp = 4 * boost::math::constants::pi<Real>() * R * R * R / 3;
  const Real V = Real(N) * r * r * r / sqrt(Real(2));
  const std::vector<Real> volumes(N, Vp);
  const std::vector<std::size_t> counts(N, 12);
  const Real nu = boost::math::constants::pi<Real>() / (3 * sqrt(Real(2)));
  EXPECT_TRUE(near(isotropic_fabric(volumes, counts, V), 12 * nu, 64 * kEps * 12));
  EXPECT_EQ(coordination_number<Real>(24, 4), Real(12));
}

// Synthetic data exactly on the Goncu form (arbitrary test parameters, not
// literature values) are recovered. The fit is linear least squares on the
// centred, scaled design (1, w, w^2), w in [-1, 1]: the error is bounded by
// ~cond(M) eps with M the normal matrix (cond(M) computed here with the
// closed-form eigenvalues), times <= 10 for the root and back-transform;
// tolerance 100 cond(M) eps.
template <class T>
void check_goncu_fit(const T& eps) {
  using std::abs;
  using std::log;
  using std::sqrt;
  const GoncuPressureLaw<T> truth{T(123) / 1000, T(6457) / 10000, T(37) / 100};
  std::vector<PressureSample<T>> samples;
  std::vector<FabricSample<T>> fabric;
  Tensor2<T> M{};
  T u_mean = 0;
  const int n = 9;
  for (int i = 0; i < n; ++i) {
    const T nu = T(66) / 100 + T(i) * T(2) / 100;  // 0.66 .. 0.82
    const T C = 6 + 9 * sqrt(nu - truth.nu_c);
    samples.push_back({nu, C, goncu_pressure(truth, nu, C)});
    fabric.push_back({nu, C, T(9) / 10 * nu * C});
    u_mean += log(nu);
  }
  u_mean /= T(n);
  T u_scale = 0;
  for (const auto& s : samples) u_scale = std::max(u_scale, T(abs(log(s.nu) - u_mean)));
  for (const auto& s : samples) {
    const T w = (log(s.nu) - u_mean) / u_scale;
    const std::array<T, 3> b{T(1), w, w * w};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M[i][j] += b[i] * b[j];
  }
  const auto ev = symmetric_eigenvalues(M);
  const T tol = 100 * (ev[2] / ev[0]) * eps;
  const auto fit = fit_goncu_pressure(samples);
  EXPECT_LT(abs(fit.nu_c - truth.nu_c), tol * truth.nu_c);
  EXPECT_LT(abs(fit.amplitude - truth.amplitude), tol * truth.amplitude);
  EXPECT_LT(abs(fit.gamma_p - truth.gamma_p), tol * truth.gamma_p);
  EXPECT_LT(abs(fit_fabric_prefactor(fabric) - T(9) / 10), 16 * eps);
  // p vanishes at jamming and is positive above it.
  EXPECT_EQ(goncu_pressure(truth, truth.nu_c, T(6)), T(0));
  EXPECT_GT(goncu_pressure(truth, T(7) / 10, T(6)), T(0));
}

TEST(GoncuRelations, FitRecoversExactData) {
  check_goncu_fit<Real>(kEps);
  check_goncu_fit<double>(std::numeric_limits<double>::epsilon());
}

TEST(GoncuRelations, FitRejectsTooFewSamples) {
  const std::vector<PressureSample<double>> two{{0.7, 6.5, 0.01}, {0.8, 8.0, 0.02}};
  EXPECT_THROW(fit_goncu_pressure(two), std::invalid_argument);
}

}  // namespace test_isotropic_relations
}  // namespace veridem::reference::testing
