// The exact stress of a cubic Bravais lattice of equal spheres (linear
// springs, f = k (2R - |l|)) after a finite diagonal strain, from its
// nearest-neighbour shell.  Every sphere of a Bravais lattice is a centre of
// inversion, so a homogeneous strain leaves it in equilibrium and the
// strained lattice is exactly affine: this is the probe route's answer at
// finite amplitude, with no linearisation (lattice_elastic_constants.hpp is
// its e -> 0 limit at zero pre-strain, prestrained_lattice_moduli.hpp its
// tangent at any pre-strain).
//
// Strain convention of reference/: compression positive, a strain
// eps = (eps_x, eps_y, eps_z) (diagonal, true strain, as the simulator's box)
// maps each edge by exp(-eps_k).  sigma = (1/V_p) sum over half the shell
// f |l| n (x) n, V_p the volume per sphere.
//
// Lattices, centre distance d at zero strain:
//   simple cubic   6 neighbours +-e_i,                         V_p = d^3
//   FCC           12 neighbours (+-1, +-1, 0)/sqrt2 and perms, V_p = d^3 / sqrt2
//   BCC            8 neighbours (+-1, +-1, +-1)/sqrt3,          V_p = 4 d^3 / (3 sqrt3)
//                  (cube a = 2 d / sqrt3, 2 spheres per cube; the second
//                  shell at a = 1.155 d touches only for delta > 0.268 R)
#pragma once

#include "reference/contact_data.hpp"

#include <boost/math/constants/constants.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace veridem::reference {

enum class CubicLattice { fcc, simple_cubic, bcc };

// Half a neighbour shell (one of each +-pair), unit vectors.
template <class T> std::vector<std::array<T, 3>> half_shell(CubicLattice lattice) {
  using std::sqrt;
  std::vector<std::array<T, 3>> shell;
  if (lattice == CubicLattice::simple_cubic) return {{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}};
  if (lattice == CubicLattice::bcc) {
    const T s = 1 / sqrt(T(3));
    for (int sy : {1, -1})
      for (int sz : {1, -1}) shell.push_back({s, sy * s, sz * s});
    return shell;
  }
  const T s = 1 / boost::math::constants::root_two<T>();
  for (int zero = 0; zero < 3; ++zero)  // (+-1, +-1, 0)/sqrt2 and permutations, one of each pair
    for (int sign : {1, -1}) {
      std::array<T, 3> n{};
      const int a = (zero + 1) % 3, b = (zero + 2) % 3;
      n[a] = s;
      n[b] = sign * s;
      shell.push_back(n);
    }
  return shell;
}

// Volume per sphere at centre distance d (zero strain).
template <class T> T volume_per_sphere(CubicLattice lattice, const T& d) {
  using std::sqrt;
  const T d3 = d * d * d;
  if (lattice == CubicLattice::simple_cubic) return d3;
  if (lattice == CubicLattice::fcc) return d3 / boost::math::constants::root_two<T>();
  return 4 * d3 / (3 * sqrt(T(3)));
}

// One sphere's half shell after the strain eps: the branch vectors l
// (l_a = d n_a exp(-eps_a)) and the volume per sphere.
template <class T> struct StrainedShell {
  std::vector<std::array<T, 3>> branch;
  T volume;
};

template <class T>
StrainedShell<T> strained_shell(CubicLattice lattice, const T& radius, const T& delta0, const std::array<T, 3>& eps) {
  using std::exp;
  const T centre = 2 * radius - delta0;
  StrainedShell<T> out{{}, volume_per_sphere(lattice, centre)};
  std::array<T, 3> stretch;
  for (int a = 0; a < 3; ++a) {
    stretch[a] = exp(-eps[a]);
    out.volume *= stretch[a];
  }
  for (const auto& n0 : half_shell<T>(lattice)) {
    std::array<T, 3> l;
    for (int a = 0; a < 3; ++a) l[a] = centre * n0[a] * stretch[a];
    out.branch.push_back(l);
  }
  return out;
}

// Stress [Pa, compression positive] of the lattice with contact overlap
// delta0 at zero strain, after the strain eps.  Every bond of the shell must
// still overlap (|l| < 2R); the caller checks with min_overlap below.
template <class T>
Tensor2<T> lattice_stress_at_strain(CubicLattice lattice, const T& radius, const T& k, const T& delta0,
                                    const std::array<T, 3>& eps) {
  using std::sqrt;
  const StrainedShell<T> shell = strained_shell(lattice, radius, delta0, eps);
  Tensor2<T> sigma{};
  for (const auto& l : shell.branch) {
    const T length = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    const T f = k * (2 * radius - length);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) sigma[a][b] += f * l[a] * l[b] / length / shell.volume;
  }
  return sigma;
}

// The smallest overlap 2R - |l| over the shell after the strain eps.
template <class T>
T min_overlap(CubicLattice lattice, const T& radius, const T& delta0, const std::array<T, 3>& eps) {
  using std::sqrt;
  T smallest = 2 * radius;
  for (const auto& l : strained_shell(lattice, radius, delta0, eps).branch) {
    const T overlap = 2 * radius - sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    if (overlap < smallest) smallest = overlap;
  }
  return smallest;
}

// The stress after the strain step e d (d = {d_x, d_y, d_z}) from zero strain.
template <class T>
Tensor2<T> strained_lattice_stress(CubicLattice lattice, const T& radius, const T& k, const T& delta0, const T& e,
                                   const std::array<T, 3>& d) {
  return lattice_stress_at_strain(lattice, radius, k, delta0, {e * d[0], e * d[1], e * d[2]});
}

}  // namespace veridem::reference
