// Free flight of one particle under background damping (SI units).
//
//   m v' = -gamma_b v   =>   v(t) = v0 e^{-t/tau},
//                            x(t) = x0 + v0 tau (1 - e^{-t/tau}),   tau = m / gamma_b,
//   gamma_b = 0          =>   v = v0, x = x0 + v0 t.
// Work dissipated by the background damping over [0, t]:
//   W = int_0^t gamma_b v^2 ds = gamma_b v0^2 (tau/2) (1 - e^{-2t/tau})
//     = (m v0^2 / 2) (1 - e^{-2t/tau}).
// expm1 keeps full relative precision when t << tau.
#pragma once

#include "reference/real.hpp"

#include <boost/math/special_functions/expm1.hpp>

namespace veridem::reference::detail {

struct ParticleState {
  Real x, v;
};

inline ParticleState free_flight(const Real& x0, const Real& v0, const Real& m, const Real& gamma_b, const Real& t) {
  if (gamma_b == 0) return {x0 + v0 * t, v0};
  const Real tau = m / gamma_b;
  const Real decay_minus_one = boost::math::expm1(-t / tau);  // e^{-t/tau} - 1
  return {x0 - v0 * tau * decay_minus_one, v0 * (1 + decay_minus_one)};
}

inline Real free_flight_background_work(const Real& v0, const Real& m, const Real& gamma_b, const Real& t) {
  if (gamma_b == 0) return 0;
  return -m * v0 * v0 / 2 * boost::math::expm1(-2 * gamma_b * t / m);
}

}  // namespace veridem::reference::detail
