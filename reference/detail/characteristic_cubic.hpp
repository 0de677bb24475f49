// Factorisation of the characteristic cubic of a damped two-body system.
//
//   p(lambda) = lambda^3 + a2 lambda^2 + a1 lambda + a0,  a2 >= 0, a1 > 0, a0 >= 0
//             = (lambda - lambda0) q(lambda),   q(lambda) = (lambda + alpha)^2 - D.
//
// lambda0 is a real root [1/s]; the other two roots are -alpha +- sqrt(D): a
// complex pair -alpha +- i sqrt(-D) when D < 0, a double root when D = 0.
// With nonnegative coefficients every real root is <= 0 (Descartes), and
// a0 = 0 gives the root lambda0 = 0 exactly (translation invariance).
//
// Method. The critical points c_lo < c_hi of p (roots of p' = 3 l^2 + 2 a2 l + a1)
// separate the real roots, so each real root is bracketed and found with
// TOMS 748 to full precision. With three real roots, lambda0 is the one best
// separated from the others, so that q(lambda0) = (lambda0 - r)(lambda0 - r')
// is not small and the modal formulas that divide by it stay accurate; the
// remaining pair may be (nearly) double, which the (alpha, D) form handles;
// a D indistinguishable from zero is set to zero (critical damping).
// alpha and D follow from lambda0 by Vieta: the pair sums to -(a2 + lambda0)
// and multiplies to -a0/lambda0 (a1 if lambda0 = 0).
// A (nearly) triple root has no well-separated root and is rejected.
#pragma once

#include "reference/real.hpp"

#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace veridem::reference::detail {

struct FactoredCubic {
  Real lambda0;  // isolated real root [1/s]
  Real alpha;    // the other roots are -alpha +- sqrt(D)
  Real D;        // [1/s^2]; < 0: complex pair, = 0: double root
};

struct Cubic {
  Real a2, a1, a0;
  Real operator()(const Real& l) const { return ((l + a2) * l + a1) * l + a0; }
};

// Root of p in [lo, hi], where p(lo) <= 0 <= p(hi), to full precision.
inline Real bracketed_root(const Cubic& p, const Real& lo, const Real& hi) {
  std::uintmax_t max_iter = 500;
  const auto tol = boost::math::tools::eps_tolerance<Real>(std::numeric_limits<Real>::digits - 2);
  const auto r = boost::math::tools::toms748_solve(p, lo, hi, p(lo), p(hi), tol, max_iter);
  return (r.first + r.second) / 2;
}

inline FactoredCubic factor_characteristic_cubic(const Real& a2, const Real& a1, const Real& a0) {
  using std::abs;
  using std::cbrt;
  using std::sqrt;
  if (!(a2 >= 0 && a1 > 0 && a0 >= 0)) throw std::invalid_argument("characteristic cubic: need a2, a0 >= 0, a1 > 0");
  const Cubic p{a2, a1, a0};
  // Fujiwara's bound: every root has |lambda| <= B, so p(-B) <= 0.
  const Real B = 2 * std::max({a2, sqrt(a1), cbrt(a0 / 2)});

  Real lambda0 = 0;
  if (a0 > 0) {
    const Real disc = a2 * a2 - 3 * a1;  // discriminant of p'
    if (disc <= 0) {
      lambda0 = bracketed_root(p, -B, Real(0));  // p monotone: one real root
    } else {
      const Real c_lo = (-a2 - sqrt(disc)) / 3;  // local maximum of p
      const Real c_hi = (-a2 + sqrt(disc)) / 3;  // local minimum of p (c_hi < 0)
      if (p(c_hi) > 0) {
        lambda0 = bracketed_root(p, -B, c_lo);
      } else if (p(c_lo) < 0) {
        lambda0 = bracketed_root(p, c_hi, Real(0));
      } else {  // three real roots r_lo <= r_mid <= r_hi
        const Real r_lo = bracketed_root(p, -B, c_lo);
        const Real r_mid = bracketed_root(p, c_lo, c_hi);
        const Real r_hi = bracketed_root(p, c_hi, Real(0));
        lambda0 = (r_hi - r_mid >= r_mid - r_lo) ? r_hi : r_lo;
      }
    }
  }
  FactoredCubic f;
  f.lambda0 = lambda0;
  f.alpha = (a2 + lambda0) / 2;
  const Real pair_product = (a0 == 0) ? a1 : -a0 / lambda0;
  f.D = f.alpha * f.alpha - pair_product;
  // A D within the rounding of alpha^2 - pair_product is a double root
  // (critical damping); its sign would be noise.
  if (abs(f.D) <= 16 * std::numeric_limits<Real>::epsilon() * (f.alpha * f.alpha + abs(pair_product))) f.D = 0;

  // q(lambda0) relative to B^2 bounds the amplification of rounding errors in
  // the modal coefficients (they are divided by q(lambda0)): require <= 1e10,
  // which keeps 40 of the 50 digits.
  const Real q0 = (lambda0 + f.alpha) * (lambda0 + f.alpha) - f.D;
  if (abs(q0) < Real("1e-10") * B * B)
    throw std::domain_error("characteristic cubic: (nearly) triple root; perturb the damping");
  return f;
}

}  // namespace veridem::reference::detail
