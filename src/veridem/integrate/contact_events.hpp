// Where, inside a step, a pair's contact starts or ends: the pieces of the
// event scheme (integrate/event_rk4.hpp, docs/accuracy-cost.md).
//
// A pair touches by the law's own rule while its switching function is
// positive:
//   contact_end = overlap:  s = delta
//   contact_end = force:    s = min(delta, f)   f = the force before the end
//                           rule (k delta + gamma delta' for the paper's law)
// (only the sign of s is used, so mixing metres and newtons is harmless).
// Inside a step the trajectory of each particle is the cubic Hermite
// interpolant of its end points (x, v and v, a at both ends): fourth-order
// accurate, like the RK4 step it interpolates, so the event time it gives is
// accurate to O(dt^4) as well.
#pragma once

#include "veridem/contact/contact_end.hpp"
#include "veridem/contact/pair_geometry.hpp"
#include "veridem/space/periodic_box.hpp"

#include <type_traits>

namespace veridem {

template <class Law, class T> T switching_value(const PairGeometry<T>& g, const typename Law::template Params<T>& p) {
  if constexpr (std::is_same_v<typename Law::end_rule, EndAtZeroForce>) {
    const T f = Law::force_before_end(g, p);
    return f < g.overlap ? f : g.overlap;
  } else {
    return g.overlap;
  }
}

// The geometry of a pair from its two positions and velocities (the fields
// law_geometry of contact/forces.hpp fills, for any state, not only a System's).
template <class Law, class T>
PairGeometry<T> moving_pair_geometry(const Vec3<T>& x_i, const Vec3<T>& x_j, const Vec3<T>& v_i, const Vec3<T>& v_j,
                                     const T& r_i, const T& r_j, const Vec3<T>& edges, const Vec3<T>& strain_rate) {
  const Vec3<T> l = minimum_image(x_i, x_j, edges);
  PairGeometry<T> g = pair_geometry(l, T(r_i + r_j));
  if constexpr (Law::reads_overlap_rate) g.overlap_rate = overlap_rate(g, l, v_i, v_j, strain_rate);
  if constexpr (Law::reads_reduced_radius) g.reduced_radius = reduced_radius(r_i, r_j);
  return g;
}

// A motion through a step of length h (V = Vec3<T> for a particle's
// position or velocity, T for a scalar): value and derivative at both ends,
// p(theta) for theta = (t - t0) / h in [0, 1]; p(0) and p(1) are the end
// values exactly.
template <class V, class T> struct HermiteSegment {
  V p0, p1, d0, d1;  // values, and derivatives times h
  V at(const T& theta) const {
    const T t2 = theta * theta, t3 = t2 * theta;
    return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + theta) * d0 + (3 * t2 - 2 * t3) * p1 + (t3 - t2) * d1;
  }
  // dp/dtheta (divide by h for dp/dt).
  V slope(const T& theta) const {
    const T t2 = theta * theta;
    return (6 * t2 - 6 * theta) * (p0 - p1) + (3 * t2 - 4 * theta + 1) * d0 + (3 * t2 - 2 * theta) * d1;
  }
};

// Bisection of [a, b] with wrong(a) false and wrong(b) true down to adjacent
// numbers of T; returns the wrong end.
template <class T, class Wrong> T narrow(T a, T b, Wrong&& wrong) {
  for (;;) {
    const T mid = (a + b) / 2;
    if (!(mid > a && mid < b)) return b;
    (wrong(mid) ? b : a) = mid;
  }
}

// The earliest theta in [0, 1] at which `wrong(theta)` turns true after
// having been false (the pair's state turns inconsistent with its status),
// given wrong(1): four samples find the first such interval, narrow() the
// point.  0 if it is wrong at every sample (the status is stale: switch it
// at once).  (The caller examines only pairs wrong at the end of the step,
// so a touch that starts and ends within one step is not seen.)
template <class T, class Wrong> T first_event(Wrong&& wrong) {
  constexpr int samples = 4;
  int k = 0;
  while (k < samples && wrong(T(k) / samples)) ++k;
  if (k == samples) return 0;
  while (!wrong(T(k + 1) / samples)) ++k;
  return narrow(T(k) / samples, T(k + 1) / samples, wrong);
}

}  // namespace veridem
