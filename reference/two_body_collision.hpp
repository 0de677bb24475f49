// Exact head-on collision of two spheres: linear spring-dashpot contact plus
// background damping, solved in closed form phase by phase (SI units).
//
// Model and conventions: see collision_model.hpp. With the state
// y = (delta, v1, v2), delta = r1 + r2 - (x2 - x1), each phase is linear:
//   delta' = v1 - v2
//   v1'    = (-k delta - gamma (v1 - v2) - gamma_b v1) / m1                 (C1)
//   v2'    = (+k delta + gamma (v1 - v2) - gamma_b v2) / m2
// in contact, and the same with k = gamma = 0 in free flight. The positions
// follow from x1(t) = x1(t0) + int v1 and x2 = x1 + r1 + r2 - delta.
//
// Contact phase: the characteristic polynomial of (C1) is
//   l^3 + (gamma+gamma_b)(1/m1+1/m2) l^2 + [k/m_red + gamma_b(gamma_b+2 gamma)/(m1 m2)] l
//       + 2 k gamma_b/(m1 m2)
// (for gamma_b = 0 it is l (l^2 + 2 eta l + w0^2), eta = gamma/(2 m_red),
// w0^2 = k/m_red; for gamma_b > 0 and m1 != m2 the centre of mass couples in).
// It is factored (characteristic_cubic.hpp) and every output — delta, v1, v2,
// delta', f — is a closed-form modal response (modal_response.hpp), valid in
// the under-, critically and overdamped regimes alike.
// Free flight: the roots are 0, -gamma_b/m1, -gamma_b/m2, known exactly.
//
// Events, all found as bracketed zeros of modal responses to full precision:
//   first touch:   delta = 0 in free flight from delta(0) = -gap;
//   contact end:   delta = 0 (ContactEnd::overlap) or f = 0 (ContactEnd::force);
//   max overlap:   delta' = 0.
// Overdamped contact in the overlap convention: delta may decay to zero only
// asymptotically (for gamma_b = 0 this is eta >= w0: delta = v0 e^{-eta t}
// sinh(W t)/W > 0). The contact then never ends: t_c = +inf, e = 0, and the
// dissipated works are integrated to t = inf. With gamma_b > 0 and m1 != m2
// the answer also depends on the lab-frame velocities: the background damping
// slows the lighter particle faster, which can pull an overdamped pair apart
// after a long creep (t_c finite, e ~ 1e-3 .. 1e-5) or keep it together.
// After the contact, background damping can make the particles meet again
// (it slows the lighter particle faster); the time is reported as t_recontact
// and the reference does not follow a second collision.
//
// Dissipated work: the free-flight background work before the touch in closed
// form (free_flight.hpp); during contact int gamma delta'^2 dt and
// int gamma_b (v1^2 + v2^2) dt by adaptive 61-point Gauss-Kronrod quadrature
// of the closed-form trajectory to ~1e-46 of the total (in effect to t = inf
// if the contact never ends; see contact_integral). The energy balance
//   KE(0) = KE(end) + k delta_end^2/2 + W_dashpot + W_background
// is not imposed anywhere and is a test of the whole solution.
#pragma once

#include "reference/collision_model.hpp"
#include "reference/detail/characteristic_cubic.hpp"
#include "reference/detail/free_flight.hpp"
#include "reference/detail/linear_system3.hpp"
#include "reference/detail/modal_response.hpp"
#include "reference/real.hpp"

#include <limits>
#include <optional>
#include <vector>

namespace veridem::reference {

class TwoBodyCollision {
 public:
  explicit TwoBodyCollision(const CollisionSetup& setup);

  bool contact_ends() const { return t_c_ < std::numeric_limits<Real>::infinity(); }

  // The exact trajectory, t >= 0 from the initial state (x1(0) = 0), valid up
  // to the end of this collision's aftermath (t < t_recontact).
  TwoBodyState state_at(const Real& t) const;

  // Work::skip leaves the dissipated works NaN and saves the quadratures
  // (most of the cost) when only times, restitution and states are needed.
  enum class Work { compute, skip };

  CollisionResult result(Work work = Work::compute) const;

 private:
  CollisionSetup s_;
  TwoBodyState initial_{}, at_start_{}, at_end_{};
  Real t_start_, t_c_, t_max_overlap_, overlap_at_end_, t_recontact_;
  detail::Mat3 contact_matrix_{};
  detail::FactoredCubic contact_roots_{};
  std::optional<detail::ScalarResponse> delta_, v1_, v2_, rate_;  // contact phase, local time

  // Output rows c of g = c . y for y = (delta, v1, v2).
  static detail::Vec3 c_delta() { return {Real(1), Real(0), Real(0)}; }
  static detail::Vec3 c_rate() { return {Real(0), Real(1), Real(-1)}; }  // delta' = v1 - v2
  detail::Vec3 c_force() const { return {s_.k, s_.gamma, -s_.gamma}; }  // f = k delta + gamma delta'

  void validate() const;

  // Matrix of (C1); k = gamma = 0 gives free flight.
  detail::Mat3 phase_matrix(const Real& k, const Real& gamma) const;

  detail::ScalarResponse contact_response(const detail::Vec3& y0, const detail::Vec3& c) const;

  // Free-flight outputs (gamma_b > 0): roots 0, -gamma_b/m1, -gamma_b/m2, i.e.
  // lambda0 = 0, alpha = (gb/m1 + gb/m2)/2, D = ((gb/m1 - gb/m2)/2)^2.
  detail::ScalarResponse free_response(const detail::Vec3& y0, const detail::Vec3& c) const;

  TwoBodyState free_flight_state(const TwoBodyState& from, const Real& t) const;

  TwoBodyState contact_state(const Real& tau) const;

  // Time after the contact end at which the contact condition holds again:
  // delta > 0 (overlap convention), delta > 0 and f > 0 (force convention).
  // Without background damping the relative velocity stays constant and
  // separating, so never.
  Real recontact_delay() const;

  // int_0^{t_c} F(tau) d tau over the contact phase, for integrands quadratic
  // in the outputs. The integrand decays at least like e^{-2 r tau}, r the
  // slowest decay rate of the modes it contains, so beyond T_cut = 60/r the
  // rest is below e^{-120} ~ 1e-52 of the total and is dropped; this also
  // covers the never-ending (overdamped) contact, whose integral runs to inf.
  // (With gamma_b = 0 the mode lambda0 = 0 is the uniform translation: it
  // carries no delta' and its gamma_b term vanishes, so it does not count.)
  // The range is cut into pieces [0, 8/s], then doubling in length, s the
  // fastest rate, so that each piece sees a single time scale; each piece is
  // integrated by adaptive 61-point Gauss-Kronrod to an absolute accuracy of
  // 1e-47 times the running total (not relative to the piece: far in the tail
  // the integrand is rounding residue that no relative tolerance can meet).
  // With <= 20 pieces the relative error of the total stays below ~1e-46.
  template <class F> Real contact_integral(F integrand) const;
};

inline CollisionResult collide(const CollisionSetup& setup) { return TwoBodyCollision(setup).result(); }

inline TwoBodyState state_at(const CollisionSetup& setup, const Real& t) { return TwoBodyCollision(setup).state_at(t); }

}  // namespace veridem::reference
