// Time scales of one linear visco-elastic contact, for choosing the time
// step (the exact collision, for testing, is in reference/).
//   m_red = m1 m2 / (m1 + m2),  omega0^2 = k / m_red,  eta = gamma / (2 m_red),
//   omega = sqrt(omega0^2 - eta^2),  t_c = pi / omega  (contact ending at zero overlap).
// The paper's t_c = 0.2279 us is this for the two smallest spheres.
#pragma once

#include "veridem/precision.hpp"

namespace veridem {

template <class T> T reduced_mass(const T& m1, const T& m2) { return m1 * m2 / (m1 + m2); }

// Contact duration (zero-overlap end) of an underdamped pair; NaN when the
// pair is critically or over-damped (no oscillation, no finite t_c).
template <class T> T contact_duration(const T& m_red, const T& k, const T& gamma) {
  using std::sqrt;
  const T eta = gamma / (2 * m_red);
  const T omega_sq = k / m_red - eta * eta;
  if (!(omega_sq > 0)) return std::numeric_limits<T>::quiet_NaN();
  return pi<T>() / sqrt(omega_sq);
}

// Velocity Verlet is stable for an undamped spring while dt < 2 / omega0.
template <class T> T verlet_stability_limit(const T& m_red, const T& k) {
  using std::sqrt;
  return 2 / sqrt(k / m_red);
}

}  // namespace veridem
