// Exact tangent moduli B, A1, A2, G of a cubic Bravais lattice of equal
// spheres (linear springs f = k (2R - |l|)) at a finite diagonal pre-strain
// eps0 — an anisotropic state whose cross moduli A1, A2 are not zero and
// differ from each other.  Conventions of strained_lattice.hpp (compression
// positive, true strain, edges scaled by exp(-eps)).
//
// No relaxation.  The pre-strained lattice is still a Bravais lattice, so
// every sphere is a centre of inversion of its bonds: the forces cancel in
// pairs before and after any further homogeneous step, the load of the
// linear response (LR5 of the simulator's moduli/linear_response.hpp) is
// zero, and the tangent stiffness is the affine (Born) one including the
// pre-stress terms.  Stability does not enter the response (the non-affine
// displacement is zero whatever the Hessian); lattice_modes.hpp counts the
// unstable modes separately.
//
// Derivation from the pair potential.  A probe e along D = diag(d) (the
// strain eps0 + e d) maps a branch vector l to l_a exp(-e d_a), so per unit e
//   dl_a = -d_a l_a,   d|l| = -|l| (n.Dn),   n.Dn = sum_a d_a n_a^2,
//   df = -k d|l| = k |l| (n.Dn),   dV = -V tr D.
// The bond's stress term g_ab = f l_a l_b / |l| changes by
//   dg_ab = d(f/|l|) l_a l_b + (f/|l|)(dl_a l_b + l_a dl_b),
//   d(f/|l|) = (k + f/|l|)(n.Dn), so
//   dg_ab = |l| n_a n_b [ (k |l| + f)(n.Dn) - f (d_a + d_b) ],            (P1)
// and with sigma = (1/V) sum g (one sphere's half shell, its volume V):
//   d sigma_ab / de = (1/V) sum_half-shell dg_ab + sigma_ab tr D.         (P2)
// (P2) at eps0 = 0 reproduces lattice_elastic_constants.hpp; it is the
// first-order term of lattice_stress_at_strain (both checked in
// tests/reference/test_prestrained_lattice.cpp).
//
// Moduli (docs/model.md "Moduli", eq. 3), from the volumetric probe
// d = (1, 1, 1) (3 d eps_v = 3 e) and the deviatoric one d = (1, 0, -1)
// (d eps_dev^s = sqrt3 e), with Q_dev^s = (sqrt3/2)(Q_xx - Q_zz):
//   B  = tr(d sigma_vol)/9                  A2 = (sqrt3/2)(d sigma_vol,xx - d sigma_vol,zz)/3
//   A1 = tr(d sigma_dev)/(3 sqrt3)          G  = (d sigma_dev,xx - d sigma_dev,zz)/2
#pragma once

#include "reference/strained_lattice.hpp"

#include <array>
#include <cmath>

namespace veridem::reference {

// (P2): d sigma / de at the strain eps0 for the probe direction d.
template <class T>
Tensor2<T> tangent_stress_response(CubicLattice lattice, const T& radius, const T& k, const T& delta0,
                                   const std::array<T, 3>& eps0, const std::array<T, 3>& d) {
  using std::sqrt;
  const StrainedShell<T> shell = strained_shell(lattice, radius, delta0, eps0);
  const Tensor2<T> sigma = lattice_stress_at_strain(lattice, radius, k, delta0, eps0);
  Tensor2<T> r{};
  for (const auto& l : shell.branch) {
    const T length = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    const T f = k * (2 * radius - length);
    std::array<T, 3> n;
    for (int a = 0; a < 3; ++a) n[a] = l[a] / length;
    const T nDn = d[0] * n[0] * n[0] + d[1] * n[1] * n[1] + d[2] * n[2] * n[2];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        r[a][b] += length * n[a] * n[b] * ((k * length + f) * nDn - f * (d[a] + d[b])) / shell.volume;  // (P1)
  }
  const T trace_d = d[0] + d[1] + d[2];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r[a][b] += sigma[a][b] * trace_d;
  return r;
}

// The secant response (sigma(eps0 + e d) - sigma(eps0)) / e of the exact
// finite-strain stress: what a probe of amplitude e measures.
template <class T>
Tensor2<T> secant_stress_response(CubicLattice lattice, const T& radius, const T& k, const T& delta0,
                                  const std::array<T, 3>& eps0, const std::array<T, 3>& d, const T& e) {
  const Tensor2<T> before = lattice_stress_at_strain(lattice, radius, k, delta0, eps0);
  const Tensor2<T> after =
      lattice_stress_at_strain(lattice, radius, k, delta0, {eps0[0] + e * d[0], eps0[1] + e * d[1], eps0[2] + e * d[2]});
  Tensor2<T> r;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r[a][b] = (after[a][b] - before[a][b]) / e;
  return r;
}

template <class T> struct LatticeModuli {
  T B, A1, A2, G;  // [Pa]
};

// Eq. (3) from the volumetric and deviatoric stress responses (per unit e).
template <class T> LatticeModuli<T> eq3_moduli(const Tensor2<T>& vol, const Tensor2<T>& dev) {
  using std::sqrt;
  const T root3 = sqrt(T(3));
  return {(vol[0][0] + vol[1][1] + vol[2][2]) / 9, (dev[0][0] + dev[1][1] + dev[2][2]) / (3 * root3),
          root3 / 2 * (vol[0][0] - vol[2][2]) / 3, (dev[0][0] - dev[2][2]) / 2};
}

inline constexpr std::array<int, 3> volumetric_direction{1, 1, 1};
inline constexpr std::array<int, 3> deviatoric_direction{1, 0, -1};

template <class T> std::array<T, 3> as_real(const std::array<int, 3>& d) { return {T(d[0]), T(d[1]), T(d[2])}; }

// The tangent moduli at the pre-strain eps0.
template <class T>
LatticeModuli<T> prestrained_lattice_moduli(CubicLattice lattice, const T& radius, const T& k, const T& delta0,
                                            const std::array<T, 3>& eps0) {
  return eq3_moduli(tangent_stress_response(lattice, radius, k, delta0, eps0, as_real<T>(volumetric_direction)),
                    tangent_stress_response(lattice, radius, k, delta0, eps0, as_real<T>(deviatoric_direction)));
}

// The secant moduli a probe of amplitude e measures at the pre-strain eps0.
template <class T>
LatticeModuli<T> prestrained_lattice_secant_moduli(CubicLattice lattice, const T& radius, const T& k, const T& delta0,
                                                   const std::array<T, 3>& eps0, const T& e) {
  return eq3_moduli(secant_stress_response(lattice, radius, k, delta0, eps0, as_real<T>(volumetric_direction), e),
                    secant_stress_response(lattice, radius, k, delta0, eps0, as_real<T>(deviatoric_direction), e));
}

}  // namespace veridem::reference
