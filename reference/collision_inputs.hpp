// The head-on collision that `veridem collide` sets up, computed from its
// documented parameters alone (docs/verification.md, "Contacts, collisions, time step"),
// never from the simulator's state:
//
//   masses        m_i = (4/3) pi r_i^3 rho                         (collision_model.hpp)
//   frame         zero total momentum: v1 = v0 m2/(m1+m2), v2 = -v0 m1/(m1+m2)
//   gap           the spheres touch 3/10 of an undamped half period in:
//                 gap = v0 (pi/omega0) 3/10,  omega0 = sqrt(k/m_red)
//   time step     dt = t_c / N, t_c = pi / sqrt(omega0^2 - eta^2) the
//                 zero-overlap contact time (collision_closed_form.hpp);
//                 an over-damped pair (eta >= omega0) has none and uses
//                 the undamped half period pi/omega0 instead.
//
// Everything is evaluated in Real (50 digits) from the values the caller
// passes; a caller that simulates in precision T passes the radii and
// parameters as T reads them from their decimal text, so the oracle solves
// the problem that was posed, with masses computed here.
#pragma once

#include "reference/collision_closed_form.hpp"
#include "reference/collision_model.hpp"

#include <limits>

namespace veridem::reference {

struct CollisionParameters {
  Real r1, r2;     // [m]
  Real rho;        // [kg/m^3]
  Real k;          // [kg/s^2]
  Real gamma;      // [kg/s]
  Real gamma_b;    // [kg/s]
  Real v0;         // approach speed [m/s]
  Real divisor;    // N in dt = t_c / N
  ContactEnd end;  // force needs gamma > 0 (without a dashpot the two ends coincide)
};

struct IndependentCollision {
  CollisionSetup setup;  // the oracle's input
  Real dt;               // [s]
  Real m_red, omega0, eta;
};

inline IndependentCollision independent_collision(const CollisionParameters& p) {
  using std::sqrt;
  IndependentCollision c;
  CollisionSetup& s = c.setup;
  s.r1 = p.r1, s.r2 = p.r2, s.k = p.k, s.gamma = p.gamma, s.gamma_b = p.gamma_b;
  s.m1 = mass_of_sphere(p.r1, p.rho);
  s.m2 = mass_of_sphere(p.r2, p.rho);
  s.end = (p.end == ContactEnd::force && p.gamma > 0) ? ContactEnd::force : ContactEnd::overlap;
  c.m_red = s.m1 * s.m2 / (s.m1 + s.m2);
  c.omega0 = sqrt(p.k / c.m_red);
  c.eta = p.gamma / (2 * c.m_red);
  const Real half_period = boost::math::constants::pi<Real>() / c.omega0;
  s.gap = p.v0 * half_period * 3 / 10;
  s.v1 = p.v0 * s.m2 / (s.m1 + s.m2);
  s.v2 = -p.v0 * s.m1 / (s.m1 + s.m2);
  Real t_c = underdamped_contact_time_overlap(c.m_red, p.k, p.gamma);
  if (t_c == std::numeric_limits<Real>::infinity()) t_c = half_period;
  c.dt = t_c / p.divisor;
  return c;
}

}  // namespace veridem::reference
