// The exact two-body collision (two_body_collision.hpp), compiled once: the
// quadratures and root finding in 50 digits are the slowest code to compile
// in reference/, and every test, the golden generator and the command line use it.
#include "reference/two_body_collision.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

namespace veridem::reference {

template <class F> Real TwoBodyCollision::contact_integral(F integrand) const {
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

TwoBodyCollision::TwoBodyCollision(const CollisionSetup& setup) : s_(setup) {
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

TwoBodyState TwoBodyCollision::state_at(const Real& t) const {
  if (!(t >= 0)) throw std::invalid_argument("two-body collision: need t >= 0");
  if (t <= t_start_) return free_flight_state(initial_, t);
  const Real tau = t - t_start_;
  if (!contact_ends() || tau <= t_c_) return contact_state(tau);
  if (t >= t_recontact_) throw std::domain_error("two-body collision: t is beyond the second contact, not modelled");
  return free_flight_state(at_end_, tau - t_c_);
}

CollisionResult TwoBodyCollision::result(Work work) const {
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

void TwoBodyCollision::validate() const {
  const bool ok = s_.r1 > 0 && s_.r2 > 0 && s_.m1 > 0 && s_.m2 > 0 && s_.k > 0 && s_.gamma >= 0 &&
                  s_.gamma_b >= 0 && s_.gap >= 0 && s_.v1 > s_.v2;
  if (!ok) throw std::invalid_argument("two-body collision: need r, m, k > 0; gamma, gamma_b, gap >= 0; v1 > v2");
}

detail::Mat3 TwoBodyCollision::phase_matrix(const Real& k, const Real& gamma) const {
  const Real& m1 = s_.m1;
  const Real& m2 = s_.m2;
  const Real& gb = s_.gamma_b;
  return {{{Real(0), Real(1), Real(-1)},
           {-k / m1, -(gamma + gb) / m1, gamma / m1},
           {k / m2, gamma / m2, -(gamma + gb) / m2}}};
}

detail::ScalarResponse TwoBodyCollision::contact_response(const detail::Vec3& y0, const detail::Vec3& c) const {
  return detail::output_response(contact_roots_, contact_matrix_, y0, c);
}

detail::ScalarResponse TwoBodyCollision::free_response(const detail::Vec3& y0, const detail::Vec3& c) const {
  const Real rate1 = s_.gamma_b / s_.m1, rate2 = s_.gamma_b / s_.m2;
  const detail::FactoredCubic roots{Real(0), (rate1 + rate2) / 2, (rate1 - rate2) * (rate1 - rate2) / 4};
  return detail::output_response(roots, phase_matrix(Real(0), Real(0)), y0, c);
}

TwoBodyState TwoBodyCollision::free_flight_state(const TwoBodyState& from, const Real& t) const {
  const auto p1 = detail::free_flight(from.x1, from.v1, s_.m1, s_.gamma_b, t);
  const auto p2 = detail::free_flight(from.x2, from.v2, s_.m2, s_.gamma_b, t);
  return {p1.x, p2.x, p1.v, p2.v};
}

TwoBodyState TwoBodyCollision::contact_state(const Real& tau) const {
  const auto b = delta_->basis(tau);
  TwoBodyState st;
  st.v1 = v1_->value(b);
  st.v2 = v2_->value(b);
  st.x1 = at_start_.x1 + v1_->integral(tau);
  st.x2 = st.x1 + s_.r1 + s_.r2 - delta_->value(b);
  return st;
}

Real TwoBodyCollision::recontact_delay() const {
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

}  // namespace veridem::reference
