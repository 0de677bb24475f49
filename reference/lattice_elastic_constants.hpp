// Exact elastic constants of pre-compressed cubic lattices of equal spheres
// with linear normal springs (docs/model.md, "Moduli"). SI units, stress and strain
// compression positive (conventions of affine_stiffness.hpp).
//
// Spheres of radius R, spring k [N/m], overlap delta0 per contact:
//   centre distance r = 2R - delta0,  x = delta0/r,  contact force f = k delta0 = k x r.
// Every particle of a Bravais lattice is a centre of inversion, so the affine
// response (A2) is exact (no non-affine relaxation). Evaluating (A2) on one
// particle's contacts (half its neighbour shell) and its volume:
//   FCC, 12 neighbours (+-1,+-1,0)/sqrt2 and permutations, V_p = r^3/sqrt2:
//     p0  = 2 sqrt2 k x/r
//     C11 = sqrt2 (k/r)(1 - x)
//     C12 = (k/(sqrt2 r))(1 + 5x)
//     C44 = (k/(sqrt2 r))(1 - 3x)
//     K   = (C11 + 2 C12)/3 = (2 sqrt2 k/(3r))(1 + 2x)
//   simple cubic, 6 neighbours +-e_i, V_p = r^3:
//     p0 = k x/r, C11 = k/r, C12 = k x/r, C44 = -k x/r, K = (k/(3r))(1 + 2x)
//     (no shear rigidity from normal springs: a degenerate case).
//   BCC, 8 neighbours (+-1,+-1,+-1)/sqrt3, V_p = 4 r^3/(3 sqrt3): every n_a^2 = 1/3, so the
//   Born part W = (1/V_p) sum_half (k r^2 + f r) n_x^4 = (k/(sqrt3 r))(1 + x) is the same for
//   C11, C12 and C44 and only the pre-stress terms of (A2) split them:
//     p0  = sqrt3 k x/r
//     C11 = W - p0 = (k/(sqrt3 r))(1 - 2x),   C12 = W + p0 = (k/(sqrt3 r))(1 + 4x),
//     C44 = W - p0 = C11,                     K = (k/(sqrt3 r))(1 + 2x)
//     C11 - C12 = -2 p0 < 0: nearest-neighbour central springs give BCC no tetragonal
//     shear rigidity (zero at x = 0, negative under load) — an unstable state whose
//     moduli the affine formula still gives exactly (no relaxation: b = 0).
// C11 = C_1111, C12 = C_1122, C44 = C_1212 (Voigt notation, cubic axes).
//
// Probes along the cubic axes (d sigma = C : d eps, increments):
//   pure shear   d eps = e diag(1, 0, -1):  d sigma = (C11 - C12) e diag(1, 0, -1), dP = 0;
//   volumetric   d eps = e I:               d sigma = (C11 + 2 C12) e I,  dP = 3 K e.
// With the eq. (1) magnitudes of the paper both pure-shear increments carry a
// factor sqrt3, so d sigma_dev / d eps_dev = C11 - C12 (= 2G if isotropic), and
// B = dP/(3 d eps_v) = K with eps_v = tr(eps)/3.
#pragma once

#include <boost/math/constants/constants.hpp>

#include <array>
#include <cmath>

namespace veridem::reference {

template <class T>
struct CubicElasticConstants {
  T p0;   // pre-stress (pressure) [Pa]
  T C11;  // [Pa]
  T C12;
  T C44;
  T K;    // bulk modulus (C11 + 2 C12)/3
};

template <class T>
CubicElasticConstants<T> fcc_elastic_constants(const T& radius, const T& k, const T& overlap) {
  const T root2 = boost::math::constants::root_two<T>();
  const T r = 2 * radius - overlap;
  const T x = overlap / r;
  CubicElasticConstants<T> c;
  c.p0 = 2 * root2 * k * x / r;
  c.C11 = root2 * (k / r) * (1 - x);
  c.C12 = k / (root2 * r) * (1 + 5 * x);
  c.C44 = k / (root2 * r) * (1 - 3 * x);
  c.K = 2 * root2 * k / (3 * r) * (1 + 2 * x);
  return c;
}

template <class T>
CubicElasticConstants<T> simple_cubic_elastic_constants(const T& radius, const T& k, const T& overlap) {
  const T r = 2 * radius - overlap;
  const T x = overlap / r;
  CubicElasticConstants<T> c;
  c.p0 = k * x / r;
  c.C11 = k / r;
  c.C12 = k * x / r;
  c.C44 = -k * x / r;
  c.K = k / (3 * r) * (1 + 2 * x);
  return c;
}

template <class T>
CubicElasticConstants<T> bcc_elastic_constants(const T& radius, const T& k, const T& overlap) {
  using std::sqrt;
  const T root3 = sqrt(T(3));
  const T r = 2 * radius - overlap;
  const T x = overlap / r;
  CubicElasticConstants<T> c;
  c.p0 = root3 * k * x / r;
  c.C11 = k / (root3 * r) * (1 - 2 * x);
  c.C12 = k / (root3 * r) * (1 + 4 * x);
  c.C44 = c.C11;
  c.K = k / (root3 * r) * (1 + 2 * x);
  return c;
}

template <class T>
struct ProbeResponse {
  std::array<T, 3> d_sigma;  // diagonal stress increments (xx, yy, zz); off-diagonal ones vanish
  T d_pressure;              // tr(d sigma)/3
};

template <class T>
ProbeResponse<T> pure_shear_response(const CubicElasticConstants<T>& c, const T& e) {
  const T s = (c.C11 - c.C12) * e;
  return {{s, T(0), -s}, T(0)};
}

template <class T>
ProbeResponse<T> volumetric_response(const CubicElasticConstants<T>& c, const T& e) {
  const T s = (c.C11 + 2 * c.C12) * e;
  return {{s, s, s}, 3 * c.K * e};
}

}  // namespace veridem::reference
