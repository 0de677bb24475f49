// The unstable modes of a (pre-strained) cubic Bravais lattice of loaded
// linear springs in a periodic box of n^3 conventional cubes, from the
// Fourier form of its stiffness (Hessian) matrix — the count the
// simulator's Hessian route reports as `unstable_modes`, derived
// independently from the pair potential.
//
// Pair stiffness (the pair's -d(force on j)/d(l), f = k (2R - |l|)):
//   S_c = k n n^T - (f/|l|)(I - n n^T)
// (the second term: a loaded bond turned by a transverse dl keeps pushing
// along its new normal).  On a Bravais lattice every sphere sees the same
// shell, so H is block-circulant and diagonal in Fourier space:
//   H(q) = sum_{half shell} 2 (1 - cos(q.l)) S_c,                       (M1)
// a 3x3 matrix per wave vector q of the box, q_a = 2 pi m_a / L_a.
// Positions are integer multiples of the grid step g (a/2 for FCC and BCC,
// a for SC) times the strain's stretch, and q scales inversely, so
//   q.l = 2 pi (m . j) / (n s),   j the bond in grid steps, s = a/g,   (M2)
// independent of the strain: m in [0, n s)^3 covers every q class
// (n s)^3 / N times (N spheres: 4 n^3, 2 n^3, n^3), once per class after
// dividing.  The class q = 0 (all phases multiples of 2 pi) holds the 3
// translations, which the simulator pins; it is left out here.
#pragma once

#include "reference/strained_lattice.hpp"
#include "reference/symmetric_eigenvalues.hpp"

#include <boost/math/constants/constants.hpp>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace veridem::reference {

// Half the shell in grid steps (one of each +-pair), in the order of half_shell().
inline std::vector<std::array<int, 3>> half_shell_in_grid_steps(CubicLattice lattice) {
  if (lattice == CubicLattice::simple_cubic) return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  if (lattice == CubicLattice::bcc) return {{1, 1, 1}, {1, 1, -1}, {1, -1, 1}, {1, -1, -1}};
  std::vector<std::array<int, 3>> shell;
  for (int zero = 0; zero < 3; ++zero)
    for (int sign : {1, -1}) {
      std::array<int, 3> j{};
      j[(zero + 1) % 3] = 1;
      j[(zero + 2) % 3] = sign;
      shell.push_back(j);
    }
  return shell;
}

inline int grid_steps_per_cube(CubicLattice lattice) { return lattice == CubicLattice::simple_cubic ? 1 : 2; }
inline int spheres_per_cube(CubicLattice lattice) {
  return lattice == CubicLattice::fcc ? 4 : lattice == CubicLattice::bcc ? 2 : 1;
}

struct ModeCount {
  int negative = 0;  // eigenvalues < -tolerance
  int zero = 0;      // |eigenvalue| <= tolerance, besides the 3 translations (floppy modes)
};

// The modes of the lattice with contact overlap delta0 at zero strain, after
// the strain eps0 (compression positive), in a box of `cubes` cubes per edge.
// An eigenvalue counts as zero within relative_tolerance * k.
template <class T>
ModeCount lattice_mode_count(CubicLattice lattice, const T& radius, const T& k, const T& delta0,
                             const std::array<T, 3>& eps0, int cubes, const T& relative_tolerance) {
  using std::cos;
  using std::sqrt;
  const std::vector<std::array<T, 3>> branch = strained_shell(lattice, radius, delta0, eps0).branch;
  const std::vector<std::array<int, 3>> steps = half_shell_in_grid_steps(lattice);
  std::vector<Tensor2<T>> S;
  for (const auto& l : branch) {
    const T length = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    const T f = k * (2 * radius - length);
    Tensor2<T> s{};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const T nn = l[a] * l[b] / (length * length);
        s[a][b] = k * nn - f / length * ((a == b ? T(1) : T(0)) - nn);
      }
    S.push_back(s);
  }
  const int period = cubes * grid_steps_per_cube(lattice);  // n s
  const T two_pi = 2 * boost::math::constants::pi<T>();
  ModeCount grid;
  for (int m0 = 0; m0 < period; ++m0)
    for (int m1 = 0; m1 < period; ++m1)
      for (int m2 = 0; m2 < period; ++m2) {
        Tensor2<T> H{};
        bool translation = true;
        for (std::size_t c = 0; c < steps.size(); ++c) {
          const int phase = ((m0 * steps[c][0] + m1 * steps[c][1] + m2 * steps[c][2]) % period + period) % period;  // (M2)
          if (phase != 0) translation = false;
          const T weight = 2 * (1 - cos(two_pi * phase / period));
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) H[a][b] += weight * S[c][a][b];  // (M1)
        }
        if (translation) continue;
        for (const T& lambda : symmetric_eigenvalues(H)) {
          if (lambda < -relative_tolerance * k) ++grid.negative;
          else if (!(lambda > relative_tolerance * k)) ++grid.zero;
        }
      }
  const int multiplicity = period * period * period / (spheres_per_cube(lattice) * cubes * cubes * cubes);
  if (grid.negative % multiplicity != 0 || grid.zero % multiplicity != 0)
    throw std::logic_error("lattice_mode_count: a q class was not covered evenly");
  return {grid.negative / multiplicity, grid.zero / multiplicity};
}

}  // namespace veridem::reference
