// The exact stress of a cubic lattice of equal spheres (linear springs,
// f = k (2R - |l|)) after a finite diagonal strain, from its neighbour
// shell.  Every sphere of a Bravais lattice is a centre of inversion, so a
// homogeneous strain leaves it in equilibrium and the strained lattice is
// exactly affine: this is the probe route's answer at finite amplitude,
// with no linearisation (lattice_elastic_constants.hpp is its e -> 0 limit).
//
// Strain convention of reference/: compression positive, a strain step
// eps = e d (d diagonal) maps each edge by exp(-e d_k) (true strain, as the
// simulator's box).  sigma = (1/V_p) sum over half the shell f |l| n (x) n.
#pragma once

#include "reference/contact_data.hpp"

#include <boost/math/constants/constants.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace veridem::reference {

enum class CubicLattice { fcc, simple_cubic };

// Half a neighbour shell (one of each +-pair), unit centre distance.
template <class T> std::vector<std::array<T, 3>> half_shell(CubicLattice lattice) {
  std::vector<std::array<T, 3>> shell;
  if (lattice == CubicLattice::simple_cubic) return {{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}};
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

// Stress [Pa, compression positive] of the lattice with contact overlap
// delta0 after the strain e d (d = {d_x, d_y, d_z}).
template <class T>
Tensor2<T> strained_lattice_stress(CubicLattice lattice, const T& radius, const T& k, const T& delta0, const T& e,
                                   const std::array<T, 3>& d) {
  using std::exp;
  using std::sqrt;
  const T centre = 2 * radius - delta0;
  const T root2 = boost::math::constants::root_two<T>();
  const T cell_volume = lattice == CubicLattice::fcc ? centre * centre * centre / root2 : centre * centre * centre;
  std::array<T, 3> stretch;
  T volume = cell_volume;
  for (int a = 0; a < 3; ++a) {
    stretch[a] = exp(-e * d[a]);
    volume *= stretch[a];
  }
  Tensor2<T> sigma{};
  for (const auto& n0 : half_shell<T>(lattice)) {
    std::array<T, 3> l;
    for (int a = 0; a < 3; ++a) l[a] = centre * n0[a] * stretch[a];
    const T length = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    const T f = k * (2 * radius - length);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) sigma[a][b] += f * l[a] * l[b] / length / volume;
  }
  return sigma;
}

}  // namespace veridem::reference
