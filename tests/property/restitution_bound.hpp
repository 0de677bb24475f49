// One head-on collision by `veridem collide` (collide_in<T>), next to the
// exact two-body solution of reference/ for the problem as documented, and
// the a-priori error bounds of the measured e, t_c and max overlap
// (docs/verification.md, "Contacts, collisions, time step").
//
// The oracle's input comes from reference/collision_inputs.hpp: the radii
// and parameters as precision T reads their decimal text, masses, frame,
// gap and dt computed there — never the simulator's state.
//
// Bounds, N = t_c/dt steps per contact time:
//   |e/e_exact - 1|   <= B_jump + B_lag + B_spring + F_T + F_in
//   |t_c/t_c_exact - 1| <= 2 dt / t_c_exact + B_dash + B_lag + F_T + F_in
//   |d/d_exact - 1|   <= gamma dt / m_red + B_dash + B_lag + B_spring + F_T + F_in   (d = max overlap)
// - B_jump = gamma dt / m_red (1 + 1/e): the dashpot force jumps on when
//   the contact starts and off when it ends, inside a step; at each jump at
//   most one step's dashpot impulse gamma u dt lands on the wrong side
//   (u = approach speed at the start, e u at the end), relative to the
//   outgoing relative momentum m_red e u.  For d only the start counts,
//   relative to the incoming momentum m_red u.
// - B_lag = gamma_b dt / m_light: the background force sees the half-step
//   velocity, a lag of dt/2 in a velocity that relaxes at rate gamma_b/m.
// - B_dash = gamma dt / m_red: the dashpot, like the background, sees the
//   half-step velocity, a lag of dt/2 in an overlap rate that the dashpot
//   relaxes at rate gamma/m_red; for t_c and d this is first order (for e
//   it is inside B_jump).  Without it the force end of over-damped pairs
//   (eta = 2 .. 3.5 omega0) misses t_c by 1.1 - 1.6 times 2 dt / t_c at
//   every N, and the maximum overlap of the most over-damped pair comes
//   to 0.97 of its bound (CollisionCases.*).
// - B_spring = (lambda dt)^2, lambda = the fastest rate of the contact
//   (omega0 underdamped, eta + sqrt(eta^2 - omega0^2) over-damped): the
//   second-order local error of the Verlet step; for d it also covers
//   sampling the maximum at a step, (lambda dt)^2 / 8.
// - 2 dt / t_c for t_c: the two crossing times are interpolated linearly
//   across a step in which the force has a kink, each to within dt.
// - F_T, the round-off floor: an overlap delta is the difference of
//   positions of size x = 2 (r1 + r2), so each force carries a relative
//   error eps_T x / delta_max; over the N steps of a contact these add like a
//   random walk: F_T = sqrt(N) eps_T x / delta_max.
// - F_in, the simulator's inputs rounded to T: its masses are within 8 u_T
//   of the exact ones (Collide.SetsUpTheDocumentedProblem), and e, t_c,
//   d have a log-sensitivity to m of at most 1 + |ln e| omega0^2 / |omega0^2 - eta^2|
//   (underdamped: d ln e / d ln m = |ln e| omega0^2 / (2 omega^2), derived
//   from ln e = -pi eta / omega); F_in = 8 u_T (1 + that).
#pragma once

#include "reference/collision_inputs.hpp"
#include "reference/two_body_collision.hpp"
#include "veridem/app/collide.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

namespace veridem::testing {

struct CollisionCase {
  std::string r1, r2, gamma, gamma_b, end, v0 = "10";
};

inline std::string describe(const CollisionCase& c) {
  return "r1=" + c.r1 + " r2=" + c.r2 + " gamma=" + c.gamma + " gamma_b=" + c.gamma_b + " end=" + c.end + " v0=" + c.v0;
}

// So that rapidcheck prints a failing case: found by argument-dependent
// lookup, so it lives in the case's own namespace.
inline void showValue(const CollisionCase& c, std::ostream& os) { os << describe(c); }

inline CollideInput collide_input(const CollisionCase& c, int divisor, Precision precision) {
  CollideInput in;
  in.r1 = c.r1, in.r2 = c.r2, in.gamma = c.gamma, in.gamma_b = c.gamma_b, in.end = c.end, in.v0 = c.v0;
  in.dt_divisor = std::to_string(divisor);
  in.precision = precision;
  return in;
}

// The documented parameters as precision T reads them (the defaults of
// CollideInput: k = 1e8, rho = 2000).
template <class T> reference::CollisionParameters documented_parameters(const CollideInput& in) {
  auto read = [](const std::string& text) { return reference::Real(from_decimal<T>(text)); };
  return {read(in.r1), read(in.r2), read(in.rho), read(in.k), read(in.gamma), read(in.gamma_b), read(in.v0),
          read(in.dt_divisor), in.end == "force" ? reference::ContactEnd::force : reference::ContactEnd::overlap};
}

struct CollisionErrors {
  double e, t_c, max_overlap;              // relative errors of the measurement
  double e_bound, t_c_bound, overlap_bound;
  double floor;                            // F_T
  reference::CollisionResult exact;
};

template <class T> CollisionErrors collision_errors(const CollisionCase& c, int divisor) {
  using reference::Real;
  const CollideInput in = collide_input(c, divisor, PrecisionOf<T>::value);
  const CollideResult r = collide_in<T>(in);
  const reference::IndependentCollision x = reference::independent_collision(documented_parameters<T>(in));
  const reference::CollisionResult exact = reference::TwoBodyCollision(x.setup).result(reference::TwoBodyCollision::Work::skip);
  const double dt = double(x.dt), m_red = double(x.m_red), e = double(exact.e), t_c = double(exact.t_c);
  const double omega0 = double(x.omega0), eta = double(x.eta);
  const double lambda = eta > omega0 ? eta + std::sqrt(eta * eta - omega0 * omega0) : omega0;
  const double m_light = double(std::min(x.setup.m1, x.setup.m2));
  const double u = double(eps<T>()) / 2;
  const double position = double(2 * (x.setup.r1 + x.setup.r2));
  const double steps = t_c / dt;
  const double floor = std::sqrt(steps) * double(eps<T>()) * position / double(exact.max_overlap);
  const double sensitivity = 1 + std::abs(std::log(e)) * omega0 * omega0 / std::abs(omega0 * omega0 - eta * eta);
  const double inputs = 8 * u * (1 + sensitivity);
  const double gamma = double(x.setup.gamma), gamma_b = double(x.setup.gamma_b);
  const double jump = gamma * dt / m_red * (1 + 1 / e);
  const double lag = gamma_b * dt / m_light;
  const double spring = std::pow(lambda * dt, 2);
  CollisionErrors out;
  out.e = std::abs(r.e / e - 1);
  out.t_c = std::abs(r.t_c / t_c - 1);
  out.max_overlap = std::abs(r.max_overlap / double(exact.max_overlap) - 1);
  out.e_bound = jump + lag + spring + floor + inputs;
  out.t_c_bound = 2 * dt / t_c + gamma * dt / m_red + lag + floor + inputs;
  out.overlap_bound = 2 * gamma * dt / m_red + lag + spring + floor + inputs;
  out.floor = floor;
  out.exact = exact;
  return out;
}

}  // namespace veridem::testing
