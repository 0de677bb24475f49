// Data types of the head-on two-sphere collision reference (SI units).
//
// Model, 1D along the line of centres (docs/model.md, "Contacts" and "Binary collision"):
//   particle 1 at x1 (radius r1, mass m1), particle 2 at x2 > x1 (r2, m2);
//   overlap          delta = r1 + r2 - (x2 - x1)                       [m]
//   overlap rate     delta' = v1 - v2                                   [m/s]
//   contact force    f = k delta + gamma delta'   (repulsive positive)  [N]
//                    k [kg/s^2] spring, gamma [kg/s] dashpot (not mass-scaled)
//   equations        m1 x1'' = -f - gamma_b x1'
//                    m2 x2'' = +f - gamma_b x2'
//   f acts only during contact; the background damping -gamma_b v_i [kg/s]
//   acts on each particle at all times, also in free flight.
//
// Contact starts when delta reaches 0 from below. It ends
//   ContactEnd::overlap: when delta returns to 0 (f may turn tensile before);
//   ContactEnd::force:   when f = k delta + gamma delta' reaches 0, with
//                        delta > 0 still (Schwager & Poschel 2007,
//                        Granular Matter 9:465).
#pragma once

#include "reference/real.hpp"

#include <boost/math/constants/constants.hpp>

namespace veridem::reference {

enum class ContactEnd { overlap, force };

struct CollisionSetup {
  Real r1, r2;     // radii [m]
  Real m1, m2;     // masses [kg]
  Real k;          // contact spring [kg/s^2]
  Real gamma;      // contact dashpot [kg/s]
  Real gamma_b;    // background damping on each particle [kg/s]
  Real gap;        // initial surface gap >= 0 [m]: x2 - x1 = r1 + r2 + gap at t = 0
  Real v1, v2;     // initial velocities [m/s]; approaching requires v1 > v2
  ContactEnd end;  // contact-end convention
};

struct TwoBodyState {
  Real x1, x2;  // centre positions [m]; x1(0) = 0
  Real v1, v2;  // velocities [m/s]
};

struct CollisionResult {
  Real t_start;        // time of first touch (delta = 0), from t = 0 [s]
  Real t_c;            // contact duration [s]; +inf if the contact never ends
  Real e;              // restitution -(v1-v2)(t_start+t_c) / (v1-v2)(t_start); 0 if never ends
  Real max_overlap;    // [m]
  Real t_max_overlap;  // time of max overlap, measured from t_start [s]
  Real dissipated_dashpot;     // integral of gamma delta'^2 over [0, t_start+t_c] [J]
  Real dissipated_background;  // integral of gamma_b (v1^2+v2^2) over [0, t_start+t_c] [J]
  Real overlap_at_end;         // delta at contact end [m]: 0 (overlap), > 0 (force)
  Real elastic_energy_at_end;  // k overlap_at_end^2 / 2 [J], released when the contact opens
  TwoBodyState at_start;       // state at first touch
  TwoBodyState at_end;         // state at contact end (meaningless if t_c = inf)
  Real t_recontact;  // absolute time at which the particles would interact again
                     // after this contact (background damping can bring them
                     // back together); +inf if never. The reference covers one
                     // collision: state_at() refuses t >= t_recontact.
};

// m = (4/3) pi r^3 rho   [kg], radius [m], density [kg/m^3]
inline Real mass_of_sphere(const Real& radius, const Real& density) {
  using boost::math::constants::pi;
  return Real(4) / 3 * pi<Real>() * radius * radius * radius * density;
}

}  // namespace veridem::reference
