// Closed forms for the head-on linear spring-dashpot collision (SI units),
// docs/model.md "Binary collision". Independent of the general solver in two_body_collision.hpp
// (which must not use them); the tests compare the two.
//
// Without background damping the overlap obeys
//   m_red delta'' + gamma delta' + k delta = 0,  delta(0) = 0, delta'(0) = v0 > 0,
//   m_red = m1 m2/(m1+m2), eta = gamma/(2 m_red) [1/s], w0^2 = k/m_red,
//   w = sqrt(w0^2 - eta^2)  (underdamped),  W = sqrt(eta^2 - w0^2)  (overdamped):
//   delta = (v0/w) e^{-eta t} sin(w t)      or      (v0/W) e^{-eta t} sinh(W t).
// Contact ends at delta = 0:  t_c = pi/w for eta < w0; never for eta >= w0.
// Contact ends at f = k delta + gamma delta' = 0 (Schwager & Poschel 2007,
// Granular Matter 9:465, their eqs. for the three regimes):
//   eta < w0/sqrt2:         t_c = [pi - arctan(2 eta w/(w^2 - eta^2))]/w
//   w0/sqrt2 < eta < w0:    t_c = arctan(2 eta w/(eta^2 - w^2))/w
//   eta > w0:               t_c = ln[(eta + W)/(eta - W)]/W
//   (limits: pi/(2w) at eta = w0/sqrt2, 2/eta at eta = w0).
// Restitution e = -delta'(t_c)/v0 = exp(-eta t_c) in every case.
// Maximum overlap at delta' = 0: t_max = atan2(w, eta)/w (atanh(W/eta)/W overdamped,
// 1/eta critical), delta_max = (v0/w0) e^{-eta t_max}.
// Identity (derived here): the force-end contact time is exactly twice the
// time of maximum overlap, t_c = 2 t_max, in every regime. Underdamped, with
// tan(phi) = eta/w: t_max = (pi/2 - phi)/w and tan(2 phi) = 2 eta w/(w^2 - eta^2),
// so t_c = (pi - 2 phi)/w; overdamped, (eta+W)/(eta-W) = (eta+W)^2/w0^2 gives
// t_c = 2 ln[(eta+W)/w0]/W = 2 atanh(W/eta)/W; critical, 2/eta and 1/eta.
//
// Equal masses m with background damping gamma_b (derived here): with
// X = (x1+x2)/2 and u = x2 - x1 the equations of collision_model.hpp give
//   m X'' = -gamma_b X'   and   (m/2) delta'' + (gamma + gamma_b/2) delta' + k delta = 0,
// so the relative motion decouples and sees the damping gamma + gamma_b/2.
// (For m1 != m2 it does not decouple: the term gamma_b (1/m2 - 1/m1) X' remains.)
// The overlap-end results therefore hold with gamma -> gamma + gamma_b/2. The
// force criterion, however, still uses gamma alone: f = k delta + gamma delta'.
// With eta = (gamma + gamma_b/2)/m (m_red = m/2) the end time solves
//   (k - gamma eta) sin(w t) + gamma w cos(w t) = 0
//     => t_c = [pi - atan2(gamma w, k - gamma eta)]/w                      (E1)
//   critically damped: t_c = gamma/(gamma eta - k);
//   overdamped: tanh(W t_c) = gamma W/(gamma eta - k)                      (E2)
// (no end if the right-hand side is not in (0,1)), and
//   e = -e^{-eta t_c} [cos(w t_c) - (eta/w) sin(w t_c)]
// (cosh/sinh when overdamped, 1 - eta t_c when critical), which equals
// e^{-eta t_c} only for gamma_b = 0. So "gamma -> gamma + gamma_b/2" in the
// Schwager-Poschel formulas is wrong for the force criterion.
#pragma once

#include "reference/collision_model.hpp"

#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/atanh.hpp>
#include <boost/math/special_functions/log1p.hpp>

#include <limits>

namespace veridem::reference {

template <class T>
struct ContactTimeAndRestitution {
  T t_c;  // [s], +inf if the contact never ends
  T e;    // 0 if the contact never ends
};

template <class T>
T underdamped_contact_time_overlap(const T& m_red, const T& k, const T& gamma) {
  using std::sqrt;
  const T eta = gamma / (2 * m_red);
  const T w0_sq = k / m_red;
  if (eta * eta >= w0_sq) return std::numeric_limits<T>::infinity();
  return boost::math::constants::pi<T>() / sqrt(w0_sq - eta * eta);
}

template <class T>
T contact_time_force(const T& m_red, const T& k, const T& gamma) {
  using std::atan;
  using std::sqrt;
  const T pi = boost::math::constants::pi<T>();
  const T eta = gamma / (2 * m_red);
  const T w0_sq = k / m_red;
  const T eta_sq = eta * eta;
  if (eta_sq < w0_sq) {
    const T w = sqrt(w0_sq - eta_sq);
    const T w_sq = w * w;
    if (eta_sq < w_sq) return (pi - atan(2 * eta * w / (w_sq - eta_sq))) / w;  // eta < w0/sqrt2
    if (eta_sq > w_sq) return atan(2 * eta * w / (eta_sq - w_sq)) / w;         // w0/sqrt2 < eta < w0
    return pi / (2 * w);                                                       // eta = w0/sqrt2
  }
  if (eta_sq == w0_sq) return 2 / eta;  // critical damping
  // ln[(eta+W)/(eta-W)]/W with eta - W = w0^2/(eta + W): no cancellation.
  const T W = sqrt(eta_sq - w0_sq);
  return boost::math::log1p(2 * W * (eta + W) / w0_sq) / W;
}

template <class T>
T restitution(const T& m_red, const T& k, const T& gamma, ContactEnd end) {
  using std::exp;
  const T t_c = (end == ContactEnd::overlap) ? underdamped_contact_time_overlap(m_red, k, gamma)
                                             : contact_time_force(m_red, k, gamma);
  if (t_c == std::numeric_limits<T>::infinity()) return T(0);
  return exp(-gamma / (2 * m_red) * t_c);
}

template <class T>
T max_overlap_time(const T& m_red, const T& k, const T& gamma) {
  using std::atan2;
  using std::sqrt;
  const T eta = gamma / (2 * m_red);
  const T w0_sq = k / m_red;
  if (eta * eta < w0_sq) {
    const T w = sqrt(w0_sq - eta * eta);
    return atan2(w, eta) / w;
  }
  if (eta * eta == w0_sq) return 1 / eta;
  // atanh(W/eta)/W = ln[(eta+W)/(eta-W)]/(2W), evaluated as in contact_time_force.
  const T W = sqrt(eta * eta - w0_sq);
  return boost::math::log1p(2 * W * (eta + W) / w0_sq) / (2 * W);
}

template <class T>
T max_overlap(const T& m_red, const T& k, const T& gamma, const T& v0) {
  using std::exp;
  using std::sqrt;
  return v0 / sqrt(k / m_red) * exp(-gamma / (2 * m_red) * max_overlap_time(m_red, k, gamma));
}

// Equal masses m, background damping gamma_b: (E1), (E2) above.
template <class T>
ContactTimeAndRestitution<T> equal_mass_collision_with_background(const T& m, const T& k, const T& gamma,
                                                                  const T& gamma_b, ContactEnd end) {
  using std::atan2;
  using std::cos;
  using std::cosh;
  using std::exp;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  const T inf = std::numeric_limits<T>::infinity();
  const T m_red = m / 2;
  const T gamma_motion = gamma + gamma_b / 2;
  const T eta = gamma_motion / (2 * m_red);
  if (end == ContactEnd::overlap) {
    const T t_c = underdamped_contact_time_overlap(m_red, k, gamma_motion);
    return {t_c, t_c == inf ? T(0) : T(exp(-eta * t_c))};
  }
  const T w0_sq = k / m_red;
  const T eta_sq = eta * eta;
  if (eta_sq < w0_sq) {
    const T w = sqrt(w0_sq - eta_sq);
    const T t_c = (boost::math::constants::pi<T>() - atan2(gamma * w, k - gamma * eta)) / w;
    return {t_c, -exp(-eta * t_c) * (cos(w * t_c) - eta / w * sin(w * t_c))};
  }
  if (eta_sq == w0_sq) {
    if (!(gamma * eta > k)) return {inf, T(0)};
    const T t_c = gamma / (gamma * eta - k);
    return {t_c, -exp(-eta * t_c) * (1 - eta * t_c)};
  }
  const T W = sqrt(eta_sq - w0_sq);
  const T x = gamma * W / (gamma * eta - k);
  if (!(x > 0 && x < 1)) return {inf, T(0)};
  const T t_c = boost::math::atanh(x) / W;
  return {t_c, -exp(-eta * t_c) * (cosh(W * t_c) - eta / W * sinh(W * t_c))};
}

}  // namespace veridem::reference
