// Eigenvalues of a real symmetric 3x3 matrix in closed form (trigonometric
// solution of the characteristic cubic; O. K. Smith 1961, Commun. ACM 4:168).
//
//   q = tr(A)/3,  p = sqrt(|A - q I|_F^2 / 6),  B = (A - q I)/p,
//   phi = arccos(det(B)/2)/3 in [0, pi/3],
//   lambda = q + 2p cos(phi), q + 2p cos(phi + 2pi/3), q + 2p cos(phi + 4pi/3).
// Returned ascending. Differences of eigenvalues are accurate relative to p,
// i.e. to the deviatoric size, even for a nearly isotropic tensor.
#pragma once

#include "reference/contact_data.hpp"

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <array>

namespace veridem::reference {

template <class T>
std::array<T, 3> symmetric_eigenvalues(const Tensor2<T>& A) {
  using std::acos;
  using std::cos;
  using std::sqrt;
  const T q = (A[0][0] + A[1][1] + A[2][2]) / 3;
  const T off = A[0][1] * A[0][1] + A[0][2] * A[0][2] + A[1][2] * A[1][2];
  const T d0 = A[0][0] - q, d1 = A[1][1] - q, d2 = A[2][2] - q;
  const T p = sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2 * off) / 6);
  if (p == 0) return {q, q, q};
  const T b00 = d0 / p, b11 = d1 / p, b22 = d2 / p;
  const T b01 = A[0][1] / p, b02 = A[0][2] / p, b12 = A[1][2] / p;
  const T det_B = b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  const T half_det = std::clamp(det_B / 2, T(-1), T(1));  // |det B|/2 <= 1 up to rounding
  const T phi = acos(half_det) / 3;
  const T third_turn = 2 * boost::math::constants::pi<T>() / 3;
  std::array<T, 3> ev{q + 2 * p * cos(phi), q + 2 * p * cos(phi + third_turn), q + 2 * p * cos(phi + 2 * third_turn)};
  std::sort(ev.begin(), ev.end());
  return ev;
}

}  // namespace veridem::reference
