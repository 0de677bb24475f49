// Isotropic pressure and fabric forms of Goncu, Duran & Luding 2010
// (C. R. Mecanique 338:570), with every constant a parameter: the fitted values
// of that paper were not available (we found no source for them), so the constants are
// fitted to our own data with the routines below.
//
//   p     = 2<r> P / k                     dimensionless pressure
//   eps_v = ln(nu_c / nu)                  volumetric strain from jamming (< 0 above nu_c)
//   p(nu) = A (nu C / nu_c) (-eps_v) [1 - gamma_p (-eps_v)]               (G1)
//   F_v   = g3 nu C                                                       (G2)
// nu volume fraction, C coordination number (measured, one per sample),
// A amplitude, nu_c jamming volume fraction, gamma_p nonlinearity, g3 a ratio
// of size moments.
//
// Fit of (G1). With u = ln nu and u_c = ln nu_c, (G1) reads
//   y = p / (nu C) = (A/nu_c)(u - u_c) - (A gamma_p/nu_c)(u - u_c)^2,
// a quadratic y = c0 + c1 u + c2 u^2. The fit is the linear least-squares
// quadratic (minimising sum_i [y_i - y(u_i)]^2, i.e. the residuals of p weighted
// by 1/(nu_i C_i)); then u_c is its root with positive slope s = y'(u_c), and
//   nu_c = e^{u_c},  A = s nu_c,  gamma_p = -c2 / s.
// The problem is linear, so the fit is unique and recovers exact data exactly.
// Fit of (G2): g3 = sum F_v,i w_i / sum w_i^2 with w_i = nu_i C_i.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace veridem::reference {

template <class T>
struct GoncuPressureLaw {
  T amplitude;  // A
  T nu_c;       // jamming volume fraction
  T gamma_p;
};

template <class T>
T goncu_volumetric_strain(const T& nu, const T& nu_c) {
  using std::log;
  return log(nu_c / nu);
}

// (G1)
template <class T>
T goncu_pressure(const GoncuPressureLaw<T>& law, const T& nu, const T& coordination) {
  const T compression = -goncu_volumetric_strain(nu, law.nu_c);
  return law.amplitude * (nu * coordination / law.nu_c) * compression * (1 - law.gamma_p * compression);
}

template <class T>
struct PressureSample {
  T nu;            // volume fraction
  T coordination;  // C
  T p;             // 2<r>P/k
};

template <class T>
GoncuPressureLaw<T> fit_goncu_pressure(const std::vector<PressureSample<T>>& samples) {
  using std::abs;
  using std::exp;
  using std::log;
  using std::sqrt;
  const std::size_t n = samples.size();
  if (n < 3) throw std::invalid_argument("fit_goncu_pressure: need at least 3 samples");
  // Centre and scale u = ln nu to w = (u - u_mean)/u_scale for a well-conditioned fit.
  T u_mean = 0;
  for (const auto& s : samples) u_mean += log(s.nu);
  u_mean /= T(n);
  T u_scale = 0;
  for (const auto& s : samples) u_scale = std::max(u_scale, T(abs(log(s.nu) - u_mean)));
  if (u_scale == 0) throw std::invalid_argument("fit_goncu_pressure: need distinct volume fractions");

  // Normal equations M d = rhs for y = d0 + d1 w + d2 w^2.
  std::array<std::array<T, 4>, 3> M{};  // augmented [M | rhs]
  for (const auto& s : samples) {
    const T w = (log(s.nu) - u_mean) / u_scale;
    const std::array<T, 3> basis{T(1), w, w * w};
    const T y = s.p / (s.nu * s.coordination);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) M[i][j] += basis[i] * basis[j];
      M[i][3] += basis[i] * y;
    }
  }
  // Gaussian elimination with partial pivoting.
  for (int col = 0; col < 3; ++col) {
    int pivot = col;
    for (int row = col + 1; row < 3; ++row)
      if (abs(M[row][col]) > abs(M[pivot][col])) pivot = row;
    std::swap(M[col], M[pivot]);
    if (M[col][col] == 0) throw std::invalid_argument("fit_goncu_pressure: singular fit (need 3 distinct nu)");
    for (int row = col + 1; row < 3; ++row) {
      const T factor = M[row][col] / M[col][col];
      for (int j = col; j < 4; ++j) M[row][j] -= factor * M[col][j];
    }
  }
  std::array<T, 3> d{};
  for (int row = 2; row >= 0; --row) {
    T r = M[row][3];
    for (int j = row + 1; j < 3; ++j) r -= M[row][j] * d[j];
    d[row] = r / M[row][row];
  }
  // Root w_c of d0 + d1 w + d2 w^2 with positive slope d1 + 2 d2 w_c = sqrt(disc),
  // in the form without cancellation.
  const T disc = d[1] * d[1] - 4 * d[2] * d[0];
  if (disc <= 0 || (d[1] < 0 && d[2] == 0))
    throw std::domain_error("fit_goncu_pressure: fitted p(nu) has no rising zero crossing");
  const T root_disc = sqrt(disc);
  const T w_c = (d[1] >= 0) ? T(-2 * d[0] / (d[1] + root_disc)) : T((root_disc - d[1]) / (2 * d[2]));
  const T slope_u = root_disc / u_scale;           // dy/du at u_c
  const T c2 = d[2] / (u_scale * u_scale);         // d^2y/du^2 / 2
  GoncuPressureLaw<T> law;
  law.nu_c = exp(u_mean + u_scale * w_c);
  law.amplitude = slope_u * law.nu_c;
  law.gamma_p = -c2 / slope_u;
  return law;
}

template <class T>
struct FabricSample {
  T nu;
  T coordination;
  T F_v;
};

// (G2)
template <class T>
T fit_fabric_prefactor(const std::vector<FabricSample<T>>& samples) {
  T num = 0, den = 0;
  for (const auto& s : samples) {
    const T w = s.nu * s.coordination;
    num += s.F_v * w;
    den += w * w;
  }
  if (den == 0) throw std::invalid_argument("fit_fabric_prefactor: no data");
  return num / den;
}

}  // namespace veridem::reference
