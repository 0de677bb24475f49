// The moduli by linear response: the second, independent route to eq. (3)
// of moduli.hpp (the other one probes a packing dynamically).  The stiffness
// (Hessian) matrix of the contact network gives the non-affine relaxation
// of a probe exactly, to linear order in its amplitude.
//
// Setting: a static packing in force balance with elastic springs f(delta),
// delta = r_i + r_j - |l|, of stiffness k = df/d delta per contact (the law's
// spring: k constant for the linear spring, 2 E* sqrt(R* delta) for Hertz;
// contact_network.hpp).  A probe of amplitude e
// (compression positive) along d = probe_direction(mode) (moduli.hpp),
// D = diag(d), changes the box's true strain by -e d.  Per unit e:
//
//   (LR1) box       d eps_box = -d,   dV / V = tr d eps_box = -tr D
//   (LR2) branch    dl_c = w_c - D l_c,   w_c = u_j - u_i, u_p the non-affine
//                   displacement of particle p, -D l_c the affine part
//   (LR3) pair      h(l) = f(|l|) n is the force on j (-h on i); df/d|l| = -k, so
//                   K_c = dh/dl = -k n n^T + (f/|l|)(I - n n^T)
//                   (the second, pre-stress term: a loaded contact turned by a
//                   transverse dl keeps pushing along its new normal)
//   (LR4) Hessian   H = -dF/du, 3N x 3N over the network's N particles: each
//                   contact adds S_c = -K_c to blocks ii and jj and -S_c to ij and ji
//   (LR5) load      b = dF/de at u = 0, the force change of the affine step:
//                   b_j += K_c a_c,  b_i -= K_c a_c,  a_c = -D l_c
//   (LR6) balance   F + e (b - H u) = 0 with F = 0 before the probe:   H u = b
//   (LR7) stress    sigma = (1/V) sum_c g(l_c),  g(l) = f(|l|) l l^T / |l|
//                   (contact_sums.hpp), and (dg/dl) w = -(k|l| + f)(n.w) n n^T + f (w n^T + n w^T)
//   (LR8) response  d sigma / de = (1/V) sum_c (dg/dl)_c dl_c - sigma tr d eps_box
//                                = (1/V) sum_c (dg/dl)_c dl_c + sigma tr D
//                   (the last term is d(1/V) = -(1/V) dV/V).  With w = 0 it is the
//                   affine response, which equals (A2) of reference/affine_stiffness.hpp
//                   contracted with D.
//   (LR9) bound     By (LR3), (LR5), (LR7): D : (dg/dl) w = -a^T K w + f n.D w, so
//                   V D : d sigma_non-affine = -b^T u + sum_p u_p . D F_p = -b^T H^-1 b
//                   in force balance (F_p = 0).  For H positive definite (a stable
//                   packing) this is <= 0: relaxation never stiffens the probed mode,
//                   B <= B_aff and G <= G_aff (B = (1,1,1) : d sigma_vol / 9 and
//                   G = (1,0,-1) : d sigma_dev / 2 by moduli.hpp).
//
// Zero modes.  H u = 0 for every rigid translation u_p = t (a periodic box
// has no rotations).  Pinning block 0 (u_0 = 0, its rows and columns dropped
// in stiffness_matrix.hpp) removes them exactly: b sums to zero (each contact
// adds +-K a), so do the block columns of H, so the pinned solution also
// satisfies block 0's equation; it differs from any other solution by a
// translation, which changes no w_c.  In the variables (u_0, u - u_0) the
// quadratic form of H is diag(0_3, H_rr), so H_rr has H's inertia without the
// 3 zeros (Sylvester): it is singular exactly when the network has a floppy
// mode beyond translations, which stiffness_solve.hpp refuses.
//
// Rattlers (contact_sums.hpp's rule: fewer than 4 contacts, peeled repeatedly)
// are left out with every contact that touches one.  A particle with at most
// 3 contacts can cancel the normal increment n.dl of each of them by its own
// displacement (3 unknowns, independent normals), so to linear order those
// contacts carry no normal-force change and load neither their partners nor
// the stress; their pre-stress terms are proportional to their forces, which
// force balance on <= 3 contacts makes zero or coplanar and a relaxed packing
// leaves (nearly) zero.  Kept in, such a particle makes H singular (fewer than
// 3 contacts: a free direction) or indefinite (3 coplanar loaded contacts
// buckle out of their plane with stiffness -sum f/|l|).  So sigma in (LR8) is
// the network's stress, and rattlers move affinely (non_affine = 0).
#pragma once

#include "veridem/moduli/moduli.hpp"
#include "veridem/moduli/stiffness_solve.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace veridem {

template <class T> struct LinearResponse {
  std::array<Mat3<T>, 2> d_stress;         // d sigma / d e per ProbeMode, relaxed: (LR8) with u from (LR6)
  std::array<Mat3<T>, 2> d_stress_affine;  // (LR8) with w = 0
  std::array<std::vector<Vec3<T>>, 2> non_affine;  // u per unit e, every particle of the system [m]
  std::size_t particles = 0, rattlers = 0, contacts = 0;  // in the matrix (the pinned one too) / excluded / among non-rattlers
  std::size_t unstable_modes = 0;  // negative eigenvalues of H (its inertia, stiffness_solve.hpp); 0 if stable
  T residual = 0;                  // backward error of the solve (stiffness_solve.hpp), max over modes
  SolveRoute route = SolveRoute::ldlt;  // how H u = b was solved (stiffness_solve.hpp)
};

// The response of a contact network; depends on the precision only, not on
// the model (so the solver is compiled once per precision).
// full_precision_only: always the ldlt route (stiffness_solve.hpp).
template <class T> LinearResponse<T> network_response(const ContactNetwork<T>& net, bool full_precision_only) {
  using std::sqrt;
  if (net.particles < 2) throw std::runtime_error("linear_response: no rigid contact network (fewer than 2 non-rattlers)");
  LinearResponse<T> out;
  out.particles = net.particles;
  out.rattlers = net.rattlers;
  out.contacts = net.contacts.size();
  StiffnessSolver<T> solver(reduced_hessian(net), full_precision_only);
  out.unstable_modes = solver.negative_pivots();
  for (ProbeMode mode : probe_modes) {
    const int m = static_cast<int>(mode);
    const Vec3<T> d = probe_direction<T>(mode);
    const VectorOf<T> b = affine_force_change(net, d).tail(3 * (net.particles - 1));  // block 0 pinned
    const VectorOf<T> u = solver.solve(b);
    const T error = solver.backward_error(u, b);
    if (error > out.residual) out.residual = error;
    const auto displacement = [&](int block) -> Vec3<T> {
      return block == 0 ? Vec3<T>::Zero() : Vec3<T>(u.template segment<3>(3 * (block - 1)));
    };
    Mat3<T> affine = Mat3<T>::Zero(), relaxation = Mat3<T>::Zero();
    for (const NetworkContact<T>& c : net.contacts) {
      affine += stress_tangent(c, affine_branch_change(c, d));
      relaxation += stress_tangent(c, Vec3<T>(displacement(c.j) - displacement(c.i)));
    }
    out.d_stress_affine[m] = affine / net.volume + net.stress * d.sum();
    out.d_stress[m] = out.d_stress_affine[m] + relaxation / net.volume;
    out.non_affine[m].assign(net.block_of.size(), Vec3<T>::Zero());
    for (std::size_t q = 0; q < net.block_of.size(); ++q)
      if (net.block_of[q] >= 0) out.non_affine[m][q] = displacement(net.block_of[q]);
  }
  out.route = solver.route();
  if (!(out.residual <= sqrt(std::numeric_limits<T>::epsilon())))
    throw std::runtime_error("linear_response: the solve lost accuracy (backward error " + to_decimal(out.residual) +
                             " > sqrt(eps)); the stiffness matrix is too far from definite for LDL^T without pivoting");
  return out;
}

// Compiled once per precision, in app/model_free_<precision>.cpp, not in every file
// that asks for a response (docs/building.md).
#define VERIDEM_NETWORK_RESPONSE(how, T) how template LinearResponse<T> network_response(const ContactNetwork<T>&, bool);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_NETWORK_RESPONSE, extern)

template <class Model, class T>
LinearResponse<T> linear_response(const System<T>& s, const CellList<T>& cells, const typename Model::template Params<T>& p,
                                  bool full_precision_only = false) {
  return network_response(contact_network<Model>(s, cells, p), full_precision_only);
}

// Eq. (3) from the relaxed responses.
template <class Model, class T>
Moduli<T> hessian_moduli(const System<T>& s, const CellList<T>& cells, const typename Model::template Params<T>& p) {
  const LinearResponse<T> r = linear_response<Model>(s, cells, p);
  return moduli_from_responses(r.d_stress[0], r.d_stress[1]);
}

}  // namespace veridem
