// Isotropic and deviatoric parts of a symmetric tensor (paper eq. 1).
//
// Eq. (1) defines Q_dev from the eigenvalues Q1..Q3:
//     Q_dev = sqrt(((Q1-Q2)^2 + (Q2-Q3)^2 + (Q3-Q1)^2) / 2).
// Since sum_{a<b} (Qa-Qb)^2 = 3 sum_a (Qa - tr Q/3)^2 and s:s is invariant,
//     Q_dev = sqrt(3/2 s:s),   s = Q - (tr Q / 3) I,
// which needs no eigen-decomposition and uses all components (so it also
// holds when the off-diagonal parts the paper neglects are not zero).
#pragma once

#include "veridem/linalg.hpp"

namespace veridem {

template <class T> Mat3<T> deviator(const Mat3<T>& q) { return q - (q.trace() / 3) * Mat3<T>::Identity(); }

template <class T> T deviatoric_magnitude(const Mat3<T>& q) {
  using std::sqrt;
  const Mat3<T> s = deviator(q);
  return sqrt(3 * s.cwiseProduct(s).sum() / 2);
}

// Q_dev^s = (sqrt3/2)(Q_xx - Q_zz), the signed deviatoric part: it equals
// eq. (1) whenever the deviator of Q is e (1, 0, -1) with e > 0 (the paper's
// pure-shear path), and it is linear in Q, so it has a derivative at an
// isotropic state where eq. (1) has none (moduli/moduli.hpp).
template <class T> T signed_deviatoric(const Mat3<T>& q) {
  using std::sqrt;
  return sqrt(T(3)) / 2 * (q(0, 0) - q(2, 2));
}

}  // namespace veridem
