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

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace veridem::reference {

class TwoBodyCollision {
 public:
  explicit TwoBodyCollision(const CollisionSetup& setup) : s_(setup) {
    validate();
    const Real inf = std::numeric_limits<Real>::infinity();
    const Real contact_distance = s_.r1 + s_.r2;
    initial_ = {0, contact_distance + s_.gap, s_.v1, s_.v2};

    // First touch.
    if (s_.gap == 0) {
      t_start_ = 0;
    } else if (s_.gamma_b == 0) {
      t_start_ = s_.gap / (s_.v1 - s_.v2);
    } else {
      const auto delta = free_response({-s_.gap, s_.v1, s_.v2}, c_delta());
      const auto t = delta.first_zero(false);
      if (!t) throw std::domain_error("two-body collision: background damping stops the particles before they touch");
      t_start_ = *t;
    }
    at_start_ = free_flight_state(initial_, t_start_);
    if (!(at_start_.v1 > at_start_.v2)) throw std::domain_error("two-body collision: grazing touch (zero approach speed)");

    // Contact phase, local time tau = t - t_start.
    contact_matrix_ = phase_matrix(s_.k, s_.gamma);
    const auto cc = detail::characteristic_coefficients(contact_matrix_);
    contact_roots_ = detail::factor_characteristic_cubic(cc.a2, cc.a1, cc.a0);
    const detail::Vec3 y0{Real(0), at_start_.v1, at_start_.v2};
    delta_.emplace(contact_response(y0, c_delta()));
    v1_.emplace(contact_response(y0, {Real(0), Real(1), Real(0)}));
    v2_.emplace(contact_response(y0, {Real(0), Real(0), Real(1)}));
    rate_.emplace(contact_response(y0, c_rate()));
    const auto force = contact_response(y0, c_force());

    const auto t_max = rate_->first_zero(false);
    if (!t_max) throw std::logic_error("two-body collision: no maximum overlap found");
    t_max_overlap_ = *t_max;

    const auto t_end = (s_.end == ContactEnd::overlap) ? delta_->first_zero(true) : force.first_zero(s_.gamma == 0);
    t_c_ = t_end ? *t_end : inf;
    t_recontact_ = inf;
    if (t_end) {
      at_end_ = contact_state(t_c_);
      // By definition delta(t_c) = 0 in the overlap convention; store it exactly.
      overlap_at_end_ = (s_.end == ContactEnd::overlap) ? Real(0) : delta_->value(t_c_);
      at_end_.x2 = at_end_.x1 + contact_distance - overlap_at_end_;
      t_recontact_ = t_start_ + t_c_ + recontact_delay();
    } else {
      const Real nan = std::numeric_limits<Real>::quiet_NaN();
      at_end_ = {nan, nan, nan, nan};
      overlap_at_end_ = 0;
    }
  }

  bool contact_ends() const { return t_c_ < std::numeric_limits<Real>::infinity(); }

  // The exact trajectory, t >= 0 from the initial state (x1(0) = 0), valid up
  // to the end of this collision's aftermath (t < t_recontact).
  TwoBodyState state_at(const Real& t) const {
    if (!(t >= 0)) throw std::invalid_argument("two-body collision: need t >= 0");
    if (t <= t_start_) return free_flight_state(initial_, t);
    const Real tau = t - t_start_;
    if (!contact_ends() || tau <= t_c_) return contact_state(tau);
    if (t >= t_recontact_) throw std::domain_error("two-body collision: t is beyond the second contact, not modelled");
    return free_flight_state(at_end_, tau - t_c_);
  }

  // Work::skip leaves the dissipated works NaN and saves the quadratures
  // (most of the cost) when only times, restitution and states are needed.
  enum class Work { compute, skip };

  CollisionResult result(Work work = Work::compute) const {
    CollisionResult r;
    r.t_start = t_start_;
    r.t_c = t_c_;
    const Real approach = at_start_.v1 - at_start_.v2;
    // delta' at the end from its own modal response (no cancellation of v1 - v2).
    r.e = contact_ends() ? Real(-rate_->value(t_c_) / approach) : Real(0);
    r.t_max_overlap = t_max_overlap_;
    r.max_overlap = delta_->value(t_max_overlap_);
    r.overlap_at_end = overlap_at_end_;
    r.elastic_energy_at_end = s_.k * overlap_at_end_ * overlap_at_end_ / 2;
    r.at_start = at_start_;
    r.at_end = at_end_;
    r.t_recontact = t_recontact_;
    if (work == Work::skip) {
      r.dissipated_dashpot = r.dissipated_background = std::numeric_limits<Real>::quiet_NaN();
      return r;
    }

    const auto rate = *rate_;
    const auto v1 = *v1_;
    const auto v2 = *v2_;
    r.dissipated_dashpot = contact_integral([&](const Real& tau) {
      const Real d = rate.value(rate.basis(tau));
      return s_.gamma * d * d;
    });
    r.dissipated_background =
        detail::free_flight_background_work(s_.v1, s_.m1, s_.gamma_b, t_start_) +
        detail::free_flight_background_work(s_.v2, s_.m2, s_.gamma_b, t_start_) +
        contact_integral([&](const Real& tau) {
          const auto b = v1.basis(tau);
          const Real a = v1.value(b), c = v2.value(b);
          return s_.gamma_b * (a * a + c * c);
        });
    return r;
  }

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

  void validate() const {
    const bool ok = s_.r1 > 0 && s_.r2 > 0 && s_.m1 > 0 && s_.m2 > 0 && s_.k > 0 && s_.gamma >= 0 &&
                    s_.gamma_b >= 0 && s_.gap >= 0 && s_.v1 > s_.v2;
    if (!ok) throw std::invalid_argument("two-body collision: need r, m, k > 0; gamma, gamma_b, gap >= 0; v1 > v2");
  }

  // Matrix of (C1); k = gamma = 0 gives free flight.
  detail::Mat3 phase_matrix(const Real& k, const Real& gamma) const {
    const Real& m1 = s_.m1;
    const Real& m2 = s_.m2;
    const Real& gb = s_.gamma_b;
    return {{{Real(0), Real(1), Real(-1)},
             {-k / m1, -(gamma + gb) / m1, gamma / m1},
             {k / m2, gamma / m2, -(gamma + gb) / m2}}};
  }

  detail::ScalarResponse contact_response(const detail::Vec3& y0, const detail::Vec3& c) const {
    return detail::output_response(contact_roots_, contact_matrix_, y0, c);
  }

  // Free-flight outputs (gamma_b > 0): roots 0, -gamma_b/m1, -gamma_b/m2, i.e.
  // lambda0 = 0, alpha = (gb/m1 + gb/m2)/2, D = ((gb/m1 - gb/m2)/2)^2.
  detail::ScalarResponse free_response(const detail::Vec3& y0, const detail::Vec3& c) const {
    const Real rate1 = s_.gamma_b / s_.m1, rate2 = s_.gamma_b / s_.m2;
    const detail::FactoredCubic roots{Real(0), (rate1 + rate2) / 2, (rate1 - rate2) * (rate1 - rate2) / 4};
    return detail::output_response(roots, phase_matrix(Real(0), Real(0)), y0, c);
  }

  TwoBodyState free_flight_state(const TwoBodyState& from, const Real& t) const {
    const auto p1 = detail::free_flight(from.x1, from.v1, s_.m1, s_.gamma_b, t);
    const auto p2 = detail::free_flight(from.x2, from.v2, s_.m2, s_.gamma_b, t);
    return {p1.x, p2.x, p1.v, p2.v};
  }

  TwoBodyState contact_state(const Real& tau) const {
    const auto b = delta_->basis(tau);
    TwoBodyState st;
    st.v1 = v1_->value(b);
    st.v2 = v2_->value(b);
    st.x1 = at_start_.x1 + v1_->integral(tau);
    st.x2 = st.x1 + s_.r1 + s_.r2 - delta_->value(b);
    return st;
  }

  // Time after the contact end at which the contact condition holds again:
  // delta > 0 (overlap convention), delta > 0 and f > 0 (force convention).
  // Without background damping the relative velocity stays constant and
  // separating, so never.
  Real recontact_delay() const {
    const Real inf = std::numeric_limits<Real>::infinity();
    if (s_.gamma_b == 0) return inf;
    const detail::Vec3 y_end{overlap_at_end_, at_end_.v1, at_end_.v2};
    const auto delta = free_response(y_end, c_delta());
    if (s_.end == ContactEnd::overlap) {
      const auto t = delta.first_zero(true);
      return t ? *t : inf;
    }
    const auto force = free_response(y_end, c_force());
    // The signs of delta and f are constant between their zeros (at most two
    // each in free flight): test one point per interval.
    std::vector<Real> breaks = delta.zeros(2, false);
    const auto force_zeros = force.zeros(2, true);
    breaks.insert(breaks.end(), force_zeros.begin(), force_zeros.end());
    std::sort(breaks.begin(), breaks.end());
    breaks.insert(breaks.begin(), Real(0));
    const Real time_scale = s_.m1 / s_.gamma_b + s_.m2 / s_.gamma_b;
    for (std::size_t i = 0; i < breaks.size(); ++i) {
      const Real t_test = (i + 1 < breaks.size()) ? Real((breaks[i] + breaks[i + 1]) / 2) : Real(breaks[i] + time_scale);
      if (delta.value(t_test) > 0 && force.value(t_test) > 0) return breaks[i];
    }
    return inf;
  }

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
  template <class F>
  Real contact_integral(F integrand) const {
    using std::abs;
    using std::sqrt;
    const auto& r = contact_roots_;
    Real slowest = (r.D > 0) ? Real(r.alpha - sqrt(r.D)) : r.alpha;
    if (r.lambda0 != 0) slowest = std::min(slowest, -r.lambda0);
    const Real T = std::min(t_c_, 60 / slowest);
    const Real fastest = abs(r.lambda0) + r.alpha + sqrt(abs(r.D));
    // Boost 1.74's Gauss-Kronrod compares an unscaled error estimate with a
    // scaled tolerance, so each piece is mapped onto u in [0, 1].
    using Quadrature = boost::math::quadrature::gauss_kronrod<Real, 61>;
    Real sum = 0, a = 0, b = std::min(T, 8 / fastest);
    while (a < T) {
      const Real length = b - a;
      const auto scaled = [&](const Real& u) { return length * integrand(a + length * u); };
      const Real rough = Quadrature::integrate(scaled, Real(0), Real(1), 0);  // one 61-point pass
      if (rough != 0) {
        const Real relative_tol = Real("1e-47") * std::max(Real(1), abs(sum / rough));
        sum += Quadrature::integrate(scaled, Real(0), Real(1), 20, relative_tol);
      }
      a = b;
      b = std::min(T, a + 2 * length);
    }
    return sum;
  }
};

inline CollisionResult collide(const CollisionSetup& setup) { return TwoBodyCollision(setup).result(); }

inline TwoBodyState state_at(const CollisionSetup& setup, const Real& t) { return TwoBodyCollision(setup).state_at(t); }

}  // namespace veridem::reference
