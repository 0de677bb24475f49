// Exact moduli B, A1, A2, G of the ideal hexagonal close-packed lattice of
// equal spheres (c/a = sqrt(8/3), c along z, a close-packed row along x),
// pre-compressed, linear springs f = k (2R - |l|).  Conventions of
// strained_lattice.hpp and prestrained_lattice_moduli.hpp (compression
// positive; eq. (3) as in eq3_moduli).
//
// HCP is not a Bravais lattice: its two sublattices A (layers z = 0, c, ..)
// and B (z = c/2, ..) are not inversion centres of their bonds.  A sphere of
// A has 6 in-plane neighbours (a hexagon, inversion symmetric) and 6 in B:
//   l_1..3 = (+-a/2, a/(2 sqrt3), c/2), (0, -a/sqrt3, c/2)   (a triangle above)
//   l_4..6 = the same with -c/2                              (its mirror below),
// whose in-plane parts form a triangle, not closed under inversion.  So a
// homogeneous step loads the B sublattice against A:
//   b_B = sum_{c=1..6} S_c D l_c,  S_c = k n n^T - (f/|l|)(I - n n^T)      (H1)
// (the force change on a B sphere of the affine step -D l, the simulator's
// (LR5) with K = -S).  By translation symmetry every sphere of a sublattice
// moves alike, u_A = 0 (the pinned gauge), u_B = w, and the balance H u = b
// reduces exactly to
//   M w = b_B,   M = sum_{c=1..6} S_c                                       (H2)
// (each AB bond enters B's row once; the in-plane bonds stretch by w - w = 0).
// The relaxation adds to the stress, per unit e (the simulator's (LR7), summed
// over the 3N AB bonds = N/2 copies of l_1..6, V = N V_p):
//   d sigma_na = (1/(2 V_p)) sum_{c=1..6} [-(k|l| + f)(n.w) n n^T + f (w n^T + n w^T)]  (H3)
// and the affine part is (P1)-(P2) of prestrained_lattice_moduli.hpp on the
// 12 bonds of one sphere, halved (each bond is shared; V_p = a^3/sqrt2 as FCC).
//
// Which moduli relax.  For the volumetric probe D = I, S_c l_c = k |l| l_c /|l|
// and sum_c n_c = 0 over the 6 AB bonds (the triangles' in-plane parts sum to
// zero, their z parts cancel between above and below): b_B = 0, so B and A2
// are affine.  By the reciprocity of (LR9), I : d sigma_na(dev) = -b_I^T u / V
// = 0, so A1 is affine as well.  Only G relaxes: the deviatoric probe
// (1, 0, -1) is anisotropic in the basal plane (d_x != d_y), b_B != 0.
// Relaxation lowers it, G <= G_aff ((LR9): -b^T H^-1 b <= 0 for M > 0).
// A1 = A2 = 0 all the same: the affine pressure response of ideal HCP is
// isotropic (checked in tests/reference/test_hcp_lattice_moduli.cpp), so HCP
// is an oracle for the non-affine G, not for the cross moduli.
#pragma once

#include "reference/contact_data.hpp"
#include "reference/prestrained_lattice_moduli.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace veridem::reference {

// The 12 branch vectors of a sphere of sublattice A, centre distance d:
// first the 6 in the basal plane, then l_1..6 of the header.
template <class T> std::vector<std::array<T, 3>> hcp_shell_of_a(const T& d) {
  using std::sqrt;
  const T root3 = sqrt(T(3)), c = d * sqrt(T(8) / 3);
  std::vector<std::array<T, 3>> shell = {{d, T(0), T(0)},           {-d, T(0), T(0)},
                                         {d / 2, root3 * d / 2, T(0)}, {-d / 2, -root3 * d / 2, T(0)},
                                         {-d / 2, root3 * d / 2, T(0)}, {d / 2, -root3 * d / 2, T(0)}};
  for (const T& z : {c / 2, -c / 2}) {
    shell.push_back({d / 2, d / (2 * root3), z});
    shell.push_back({-d / 2, d / (2 * root3), z});
    shell.push_back({T(0), -d / root3, z});
  }
  return shell;
}

template <class T> struct HcpResponse {
  Tensor2<T> affine, relaxation;  // d sigma / de, (P1)-(P2) and (H3)
  std::array<T, 3> w;             // the B sublattice's shift per unit e [m], (H2)
};

namespace detail {
template <class T> std::array<T, 3> solve3(const Tensor2<T>& m, const std::array<T, 3>& b) {  // Cramer's rule
  const auto det = [](const Tensor2<T>& a) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const T d = det(m);
  std::array<T, 3> x;
  for (int col = 0; col < 3; ++col) {
    Tensor2<T> mc = m;
    for (int row = 0; row < 3; ++row) mc[row][col] = b[row];
    x[col] = det(mc) / d;
  }
  return x;
}
}  // namespace detail

template <class T> HcpResponse<T> hcp_stress_response(const T& radius, const T& k, const T& delta0, const std::array<T, 3>& d) {
  using std::sqrt;
  const T centre = 2 * radius - delta0, f = k * delta0;
  const T volume = centre * centre * centre / sqrt(T(2));  // V_p
  const auto shell = hcp_shell_of_a(centre);
  HcpResponse<T> r{};
  const T trace_d = d[0] + d[1] + d[2];
  Tensor2<T> M{};
  std::array<T, 3> b{};
  for (std::size_t c = 0; c < shell.size(); ++c) {
    std::array<T, 3> n;
    for (int a = 0; a < 3; ++a) n[a] = shell[c][a] / centre;
    const T nDn = d[0] * n[0] * n[0] + d[1] * n[1] * n[1] + d[2] * n[2] * n[2];
    for (int a = 0; a < 3; ++a)
      for (int e = 0; e < 3; ++e) {
        // (P1), halved (12 bonds per sphere, each shared), and the stress term of (P2)
        r.affine[a][e] += centre * n[a] * n[e] * ((k * centre + f) * nDn - f * (d[a] + d[e])) / (2 * volume);
        r.affine[a][e] += f * centre * n[a] * n[e] / (2 * volume) * trace_d;
      }
    if (c < 6) continue;  // in-plane bonds: no load on B, no relaxation
    Tensor2<T> S;
    for (int a = 0; a < 3; ++a)
      for (int e = 0; e < 3; ++e) S[a][e] = k * n[a] * n[e] - f / centre * ((a == e ? T(1) : T(0)) - n[a] * n[e]);
    for (int a = 0; a < 3; ++a) {
      for (int e = 0; e < 3; ++e) {
        M[a][e] += S[a][e];                     // (H2)
        b[a] += S[a][e] * d[e] * shell[c][e];   // (H1)
      }
    }
  }
  r.w = detail::solve3(M, b);
  for (std::size_t c = 6; c < shell.size(); ++c) {
    std::array<T, 3> n;
    for (int a = 0; a < 3; ++a) n[a] = shell[c][a] / centre;
    const T nw = n[0] * r.w[0] + n[1] * r.w[1] + n[2] * r.w[2];
    for (int a = 0; a < 3; ++a)
      for (int e = 0; e < 3; ++e)
        r.relaxation[a][e] += (-(k * centre + f) * nw * n[a] * n[e] + f * (r.w[a] * n[e] + n[a] * r.w[e])) / (2 * volume);  // (H3)
  }
  return r;
}

template <class T> struct HcpModuli {
  LatticeModuli<T> relaxed, affine;
};

template <class T> HcpModuli<T> hcp_lattice_moduli(const T& radius, const T& k, const T& delta0) {
  const HcpResponse<T> vol = hcp_stress_response(radius, k, delta0, as_real<T>(volumetric_direction));
  const HcpResponse<T> dev = hcp_stress_response(radius, k, delta0, as_real<T>(deviatoric_direction));
  Tensor2<T> vol_total, dev_total;
  for (int a = 0; a < 3; ++a)
    for (int e = 0; e < 3; ++e) {
      vol_total[a][e] = vol.affine[a][e] + vol.relaxation[a][e];
      dev_total[a][e] = dev.affine[a][e] + dev.relaxation[a][e];
    }
  return {eq3_moduli(vol_total, dev_total), eq3_moduli(vol.affine, dev.affine)};
}

}  // namespace veridem::reference
