// Closed form of the undamped head-on Hertzian collision (SI units;
// docs/model.md, "Hertzian spring").  Independent of src/.
//
// Force f = K delta^(3/2) with K = (4/3) E* sqrt(R*), R* = r1 r2/(r1 + r2),
// reduced mass m_red = m1 m2/(m1 + m2), approach speed v0.  Energy:
//   (1/2) m_red delta'^2 + (2/5) K delta^(5/2) = (1/2) m_red v0^2,
// so the largest overlap is delta_max = (5 m_red v0^2 / (4 K))^(2/5)
// = (15 m_red v0^2 / (16 E* sqrt(R*)))^(2/5), and the
// time from contact to delta_max is
//   integral_0^delta_max d delta / sqrt(v0^2 - (4K/(5 m_red)) delta^(5/2))
//     = (delta_max / v0) integral_0^1 dx / sqrt(1 - x^(5/2))
//     = (delta_max / v0) (2/5) B(2/5, 1/2)            (substituting u = x^(5/2)),
// with B(a, b) = Gamma(a) Gamma(b) / Gamma(a + b).  The contact is symmetric
// in time (no dissipation), so
//   t_c = 2 (delta_max / v0) (2/5) Gamma(2/5) Gamma(1/2) / Gamma(9/10)
//       = 2.9432... delta_max / v0,          and e = 1.
#pragma once

#include "reference/real.hpp"

#include <boost/math/special_functions/gamma.hpp>

namespace veridem::reference {

template <class T> struct HertzCollision {
  T t_c;        // contact time [s]
  T max_overlap;  // delta_max [m]
};

template <class T>
HertzCollision<T> hertz_collision(const T& effective_modulus, const T& r1, const T& r2, const T& m1, const T& m2,
                                  const T& v0) {
  using boost::math::tgamma;
  using std::pow;
  using std::sqrt;
  const T reduced_radius = r1 * r2 / (r1 + r2);
  const T m_red = m1 * m2 / (m1 + m2);
  const T K = 4 * effective_modulus * sqrt(reduced_radius) / 3;
  const T max_overlap = pow(5 * m_red * v0 * v0 / (4 * K), T(2) / 5);
  const T shape = 2 * tgamma(T(2) / 5) * tgamma(T(1) / 2) / (5 * tgamma(T(9) / 10));
  return {2 * max_overlap / v0 * shape, max_overlap};
}

}  // namespace veridem::reference
