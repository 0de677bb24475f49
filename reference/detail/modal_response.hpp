// Closed-form scalar solutions of a third-order linear ODE with constant
// coefficients, and their zeros.
//
// Every component g(t) of the state of a 3x3 linear system y' = A y whose
// characteristic polynomial is p(l) = (l - lambda0) [(l + alpha)^2 - D]
// (see characteristic_cubic.hpp) is
//
//   g(t) = g0 e^{lambda0 t} + e^{-alpha t} [ a C(t) + b S(t) ]            (M1)
//
// with the pair basis, continuous through D = 0 (critical damping):
//   C(t) = sum_n (D t^2)^n / (2n)!   = cosh(sqrt(D) t)  or cos(sqrt(-D) t)
//   S(t) = t sum_n (D t^2)^n/(2n+1)! = sinh(sqrt(D) t)/sqrt(D) or sin(sqrt(-D) t)/sqrt(-D)
//   C' = D S, S' = C, C(0) = 1, S(0) = 0.
// The coefficients follow from g, g', g'' at t = 0: applying
// q(d/dt) = (d/dt + alpha)^2 - D removes the pair part, so
//   g0 = [g'' + 2 alpha g' + (alpha^2 - D) g] / q(lambda0),
//   a  = g - g0,   b = (g' - lambda0 g0) + alpha a.                       (M2)
// A coefficient below 1e-40 of the response scale is indistinguishable from
// the rounding of (M2) and is set to zero: modes absent by symmetry (the
// centre-of-mass mode in the overlap of equal masses, the translation mode
// without background damping) are then exactly absent.
//
// Zeros. h(t) = g(t) e^{-lambda0 t} = g0 + e^{-kappa t} [a C + b S], kappa = alpha + lambda0,
// has the same zeros as g and h' = e^{-kappa t} [P C + Q S] with P = b - kappa a,
// Q = a D - kappa b. So h is monotone between consecutive zeros of P C + Q S:
// at most one such critical point when D >= 0, and critical points spaced by
// pi/sqrt(-D) when D < 0. Each monotone piece holds at most one zero of g,
// which is bracketed by the piece and polished with TOMS 748. No zero can be
// missed, even a near-tangent pair. On the last (infinite) piece the sign of
// the limit of h decides. Signs and polishing use g e^{-mu t}, mu the largest
// real part of the roots, which neither underflows nor overflows at any t.
#pragma once

#include "reference/detail/characteristic_cubic.hpp"
#include "reference/real.hpp"

#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/atanh.hpp>
#include <boost/math/special_functions/expm1.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace veridem::reference::detail {

// e^{lambda0 t}, e^{-alpha t} C(t), e^{-alpha t} S(t)
struct ModalBasisValues {
  Real e0, ec, es;
};

// e^{-sigma t} C(t) and e^{-sigma t} S(t) of (M1): the series for |D t^2| <= 1
// (no cancellation); else cos/sin, or for D > 0 the exponentials
// e^{(+-W - sigma) t} combined directly, so that no factor overflows.
inline void damped_pair_basis(const Real& sigma, const Real& D, const Real& t, Real& EC, Real& ES) {
  using std::abs;
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  const Real z = D * t * t;
  if (abs(z) <= 1) {
    Real c_term = 1, s_term = 1;  // z^n/(2n)!, z^n/(2n+1)!
    Real C = 1, S = 1;
    for (int n = 1; n < 60; ++n) {
      c_term *= z / ((2 * n - 1) * (2 * n));
      s_term *= z / ((2 * n) * (2 * n + 1));
      C += c_term;
      S += s_term;
      if (abs(c_term) < std::numeric_limits<Real>::epsilon() / 16) break;
    }
    const Real decay = exp(-sigma * t);
    EC = decay * C;
    ES = decay * S * t;
  } else if (D > 0) {
    const Real W = sqrt(D);
    const Real up = exp((W - sigma) * t), down = exp(-(W + sigma) * t);
    EC = (up + down) / 2;
    ES = (up - down) / (2 * W);
  } else {
    const Real w = sqrt(-D);
    const Real decay = exp(-sigma * t);
    EC = decay * cos(w * t);
    ES = decay * sin(w * t) / w;
  }
}

class ScalarResponse {
 public:
  // g, g1, g2: value and first two time derivatives at t = 0.
  ScalarResponse(const FactoredCubic& roots, const Real& g, const Real& g1, const Real& g2) : r_(roots) {
    using std::abs;
    using std::sqrt;
    // (M2), each coefficient set to zero if below its rounding floor (header
    // comment) before the next is derived from it, so that g0 + a = g(0) and
    // b - alpha a + lambda0 g0 = g'(0) hold for the coefficients kept.
    const Real q0 = (r_.lambda0 + r_.alpha) * (r_.lambda0 + r_.alpha) - r_.D;
    const Real s = abs(r_.lambda0) + abs(r_.alpha) + sqrt(abs(r_.D));
    const Real scale = abs(g) + abs(g1) / s + abs(g2) / (s * s);
    floor_a_ = Real("1e-40") * scale * s * s / abs(q0);
    floor_b_ = floor_a_ * s;
    const auto floored = [](const Real& c, const Real& floor) { return abs(c) <= floor ? Real(0) : c; };
    g0_ = floored((g2 + 2 * r_.alpha * g1 + (r_.alpha * r_.alpha - r_.D) * g) / q0, floor_a_);
    a_ = floored(g - g0_, floor_a_);
    b_ = floored((g1 - r_.lambda0 * g0_) + r_.alpha * a_, floor_b_);
    // mu: the largest real part of the three roots.
    mu_ = std::max(r_.lambda0, Real(-r_.alpha + (r_.D > 0 ? Real(sqrt(r_.D)) : Real(0))));
  }

  ModalBasisValues basis(const Real& t) const {
    using std::exp;
    ModalBasisValues v;
    v.e0 = exp(r_.lambda0 * t);
    damped_pair_basis(r_.alpha, r_.D, t, v.ec, v.es);
    return v;
  }

  Real value(const ModalBasisValues& v) const { return g0_ * v.e0 + a_ * v.ec + b_ * v.es; }
  Real value(const Real& t) const { return value(basis(t)); }

  // Integral of g from 0 to t. The pair part u obeys u'' + 2 alpha u' + (alpha^2 - D) u = 0,
  // so its integral is -[u'(t) - u'(0) + 2 alpha (u(t) - u(0))] / (alpha^2 - D);
  // the real mode gives g0 t (e^{lambda0 t} - 1)/(lambda0 t).
  Real integral(const Real& t) const {
    const Real z = r_.lambda0 * t;
    const Real phi1 = (z == 0) ? Real(1) : Real(boost::math::expm1(z) / z);
    const ModalBasisValues v = basis(t);
    const Real u = a_ * v.ec + b_ * v.es;
    const Real u1 = (b_ - r_.alpha * a_) * v.ec + (a_ * r_.D - r_.alpha * b_) * v.es;  // C' = D S, S' = C
    const Real pair_product = r_.alpha * r_.alpha - r_.D;
    if (pair_product == 0) throw std::domain_error("modal integral: zero root in the pair");
    return g0_ * t * phi1 - (u1 - (b_ - r_.alpha * a_) + 2 * r_.alpha * (u - a_)) / pair_product;
  }

  // The first max_count zeros of g in (0, inf), ascending. starts_at_zero:
  // g(0) = 0 analytically (e.g. the overlap at first touch); the first
  // monotone piece then starts at that zero and holds no other.
  std::vector<Real> zeros(std::size_t max_count, bool starts_at_zero) const {
    using std::abs;
    using std::log;
    using std::sqrt;
    std::vector<Real> found;
    const Real kappa = r_.alpha + r_.lambda0;
    // Oscillatory case: beyond t_horizon, |h - g0| <= R e^{-kappa t} < |g0|: no zeros.
    Real t_horizon = std::numeric_limits<Real>::infinity();
    if (r_.D < 0 && g0_ != 0) {
      const Real R = sqrt(a_ * a_ - b_ * b_ / r_.D);  // amplitude of a C + b S
      if (R <= abs(g0_) && kappa >= 0) return found;
      if (kappa > 0) t_horizon = log(R / abs(g0_)) / kappa;
    }
    Real t_lo = 0;
    std::size_t piece = 0;
    if (starts_at_zero) {
      const auto t1 = critical_point(piece++);
      if (!t1) return found;
      t_lo = *t1;
    }
    for (; found.size() < max_count; ++piece) {
      if (piece > 100000) throw std::runtime_error("ScalarResponse::zeros: too many oscillations");
      if (t_lo > t_horizon) return found;
      const auto t_hi = critical_point(piece);
      const Real g_lo = scaled_value(t_lo);
      if (t_hi) {
        const Real g_hi = scaled_value(*t_hi);
        if (g_hi == 0) {
          found.push_back(*t_hi);
        } else if ((g_lo < 0) != (g_hi < 0) && g_lo != 0) {
          found.push_back(polish(t_lo, *t_hi));
        }
        t_lo = *t_hi;
        continue;
      }
      // Last, infinite monotone piece.
      const int limit = limit_sign_of_h();
      if (limit != 0 && g_lo != 0 && (g_lo > 0) != (limit > 0)) {
        Real step = 1 / (abs(r_.lambda0) + abs(r_.alpha) + sqrt(abs(r_.D)));
        Real t_hi_inf = t_lo + step;
        for (int doubling = 0; (scaled_value(t_hi_inf) > 0) != (limit > 0); ++doubling) {
          if (doubling > 10000) throw std::runtime_error("ScalarResponse::zeros: no sign change at large t");
          t_lo = t_hi_inf;
          step *= 2;
          t_hi_inf = t_lo + step;
        }
        found.push_back(polish(t_lo, t_hi_inf));
      }
      return found;
    }
    return found;
  }

  std::optional<Real> first_zero(bool starts_at_zero) const {
    const auto z = zeros(1, starts_at_zero);
    if (z.empty()) return std::nullopt;
    return z.front();
  }

 private:
  FactoredCubic r_;
  Real g0_, a_, b_;
  Real floor_a_, floor_b_;
  Real mu_;

  // g(t) e^{-mu t}: same sign as g, bounded for all t >= 0.
  Real scaled_value(const Real& t) const {
    using std::exp;
    Real EC, ES;
    damped_pair_basis(r_.alpha + mu_, r_.D, t, EC, ES);
    return g0_ * exp((r_.lambda0 - mu_) * t) + a_ * EC + b_ * ES;
  }

  // The n-th (n = 0, 1, ...) positive zero of P C(t) + Q S(t), i.e. of h'.
  std::optional<Real> critical_point(std::size_t n) const {
    using std::atan2;
    using std::floor;
    using std::sqrt;
    const Real kappa = r_.alpha + r_.lambda0;
    const Real P = b_ - kappa * a_;
    const Real Q = a_ * r_.D - kappa * b_;
    if (r_.D < 0) {  // P cos(w t) + (Q/w) sin(w t) = |.| cos(w t - phi): zeros at w t = phi + pi/2 + m pi
      const Real pi = boost::math::constants::pi<Real>();
      const Real w = sqrt(-r_.D);
      Real theta = atan2(Q / w, P) + pi / 2;
      theta -= pi * floor(theta / pi);  // into [0, pi)
      if (theta <= 0) theta += pi;
      return (theta + Real(n) * pi) / w;
    }
    if (n > 0 || Q == 0) return std::nullopt;
    Real t;
    if (r_.D == 0) {
      t = -P / Q;  // P + Q t = 0
    } else {  // tanh(W t) = -P W / Q
      const Real W = sqrt(r_.D);
      const Real x = -P * W / Q;
      if (!(x > 0 && x < 1)) return std::nullopt;
      t = boost::math::atanh(x) / W;
    }
    if (!(t > 0)) return std::nullopt;
    return t;
  }

  // Sign of lim_{t->inf} h(t) for D >= 0 (the only case with a last, infinite
  // monotone piece): the slowest mode with a nonzero coefficient wins; 0 if h
  // tends to zero.
  int limit_sign_of_h() const {
    using std::abs;
    using std::sqrt;
    const auto sign = [](const Real& c) { return c > 0 ? 1 : -1; };
    if (r_.D == 0) {  // pair mode e^{-alpha t}(a + b t)
      if ((a_ != 0 || b_ != 0) && -r_.alpha > r_.lambda0) return b_ != 0 ? sign(b_) : sign(a_);
    } else {  // pair modes c_up e^{(-alpha+W) t} + c_dn e^{(-alpha-W) t}
      const Real W = sqrt(r_.D);
      const Real c_up = (a_ + b_ / W) / 2, c_dn = (a_ - b_ / W) / 2;
      const Real floor_c = (floor_a_ + floor_b_ / W) / 2;
      const bool has_up = abs(c_up) > floor_c, has_dn = abs(c_dn) > floor_c;
      if (has_up && -r_.alpha + W > r_.lambda0) return sign(c_up);
      if (!has_up && has_dn && -r_.alpha - W > r_.lambda0) return sign(c_dn);
    }
    return g0_ != 0 ? sign(g0_) : 0;
  }

  // The zero of g in [lo, hi], where g changes sign, to full precision.
  Real polish(const Real& lo, const Real& hi) const {
    std::uintmax_t max_iter = 500;
    const auto tol = boost::math::tools::eps_tolerance<Real>(std::numeric_limits<Real>::digits - 3);
    const auto f = [this](const Real& t) { return scaled_value(t); };
    const auto r = boost::math::tools::toms748_solve(f, lo, hi, tol, max_iter);
    return (r.first + r.second) / 2;
  }
};

}  // namespace veridem::reference::detail
