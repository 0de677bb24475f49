// Ideal cubic lattices of equal spheres, pre-compressed: every nearest-
// neighbour pair overlaps by the same `overlap` delta [m] and no other pair
// touches.  The states of reference/lattice_elastic_constants.hpp.
//
//   centre distance   d = 2 r - delta
//   FCC               conventional cube edge a = sqrt2 d, 4 spheres per cube at
//                     (0,0,0), (1,1,0), (1,0,1), (0,1,1) a/2; 12 neighbours, 6N contacts
//   simple cubic      a = d, 1 sphere per cube; 6 neighbours, 3N contacts
//   box               n = cells_per_edge cubes per edge, L = n a, positions in [0, L)
//
// Positions are integer multiples m (a/2) (FCC) or m a (SC), one rounding
// each in T, and L = 2n (a/2) resp. n a, so every position lies in [0, L).
// The next-nearest neighbours sit at sqrt2 d, which stays out of reach
// (sqrt2 d > 2r) while delta < (2 - sqrt2) r.  Velocities are zero, masses
// m = (4/3) pi r^3 rho.
#pragma once

#include "veridem/space/particles.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace veridem {

enum class LatticeKind { fcc, simple_cubic };

template <class T>
System<T> cubic_lattice(LatticeKind kind, int cells_per_edge, const T& radius, const T& overlap, const T& density) {
  using std::sqrt;
  if (!(radius > 0) || !(density > 0)) throw std::invalid_argument("cubic_lattice: radius and density must be positive");
  const T root2 = sqrt(T(2));
  if (!(overlap > 0) || !(overlap < (2 - root2) * radius))
    throw std::invalid_argument("cubic_lattice: the overlap " + to_decimal(overlap) +
                                " m must lie in (0, (2 - sqrt2) r): nearest neighbours must touch and the next-nearest ones (at sqrt2 d) must not");
  const T d = 2 * radius - overlap;
  const bool fcc = kind == LatticeKind::fcc;
  const T step = fcc ? root2 * d / 2 : d;  // spacing of the position grid: a/2 (FCC) or a (SC)
  const int steps_per_cell = fcc ? 2 : 1;
  const auto edge = [&](int cells) { return T(steps_per_cell * cells) * step; };
  // The cell list's requirement (partition/cell_list.hpp): every edge > 4 r_max.
  if (!(edge(cells_per_edge) > 4 * radius)) {
    int smallest = 1;
    while (!(edge(smallest) > 4 * radius)) ++smallest;
    throw std::invalid_argument("cubic_lattice: " + std::to_string(cells_per_edge) + " cells per edge give an edge of " +
                                to_decimal(edge(cells_per_edge)) + " m, not longer than 4 r = " +
                                to_decimal(T(4 * radius)) + " m (the cell list's limit); the smallest legal cells_per_edge is " +
                                std::to_string(smallest));
  }
  static constexpr std::array<std::array<int, 3>, 4> fcc_basis{{{0, 0, 0}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}}};
  static constexpr std::array<std::array<int, 3>, 1> sc_basis{{{0, 0, 0}}};
  const auto add_cell = [&](System<T>& s, int x, int y, int z, const auto& basis) {
    for (const auto& b : basis) {
      const int m[3] = {steps_per_cell * x + b[0], steps_per_cell * y + b[1], steps_per_cell * z + b[2]};
      s.particles.position.emplace_back(T(m[0]) * step, T(m[1]) * step, T(m[2]) * step);
      s.particles.velocity.push_back(Vec3<T>::Zero());
      s.particles.radius.push_back(radius);
      s.particles.mass.push_back(sphere_volume(radius) * density);
    }
  };
  System<T> s;
  const T L = edge(cells_per_edge);
  s.box.reference_edges = Vec3<T>(L, L, L);
  for (int z = 0; z < cells_per_edge; ++z)
    for (int y = 0; y < cells_per_edge; ++y)
      for (int x = 0; x < cells_per_edge; ++x) {
        if (fcc) add_cell(s, x, y, z, fcc_basis);
        else add_cell(s, x, y, z, sc_basis);
      }
  return s;
}

}  // namespace veridem
