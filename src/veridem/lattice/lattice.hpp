// Ideal cubic lattices of equal spheres, pre-compressed: every nearest-
// neighbour pair overlaps by the same `overlap` delta [m] and no other pair
// touches.  The states of reference/lattice_elastic_constants.hpp.
//
//   centre distance   d = 2 r - delta
//   FCC               conventional cube edge a = sqrt2 d, 4 spheres per cube at
//                     (0,0,0), (1,1,0), (1,0,1), (0,1,1) a/2; 12 neighbours, 6N contacts
//   BCC               a = 2 d / sqrt3, 2 spheres per cube at (0,0,0), (1,1,1) a/2;
//                     8 neighbours, 4N contacts
//   simple cubic      a = d, 1 sphere per cube; 6 neighbours, 3N contacts
//   box               n = cells_per_edge cubes per edge, L = n a, positions in [0, L)
//
// Positions are integer multiples m (a/2) (FCC, BCC) or m a (SC), one
// rounding each in T, and L = 2n (a/2) resp. n a, so every position lies in
// [0, L).  The next-nearest neighbours sit at sqrt2 d (FCC, SC) or
// 2 d / sqrt3 (BCC), which stay out of reach while delta < (2 - sqrt2) r
// resp. (2 - sqrt3) r.  Velocities are zero, masses m = (4/3) pi r^3 rho.
//
// Stability with central nearest-neighbour springs (reference/lattice_modes.hpp
// counts the modes): FCC is stable; SC and BCC are not (SC has no shear
// stiffness against C44, BCC none against C11 - C12, and the pre-stress makes
// both negative).  They are built all the same: the Hessian route reports the
// unstable-mode count, the probe route the (exact, affine) moduli.
#pragma once

#include "veridem/space/particles.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace veridem {

enum class LatticeKind { fcc, simple_cubic, bcc };

// The next-nearest-neighbour distance over the nearest one: sqrt2 (FCC, SC), 2/sqrt3 (BCC).
template <class T> T second_shell_ratio(LatticeKind kind) {
  using std::sqrt;
  return kind == LatticeKind::bcc ? 2 / sqrt(T(3)) : sqrt(T(2));
}

template <class T>
System<T> cubic_lattice(LatticeKind kind, int cells_per_edge, const T& radius, const T& overlap, const T& density) {
  using std::sqrt;
  if (!(radius > 0) || !(density > 0)) throw std::invalid_argument("cubic_lattice: radius and density must be positive");
  const T ratio = second_shell_ratio<T>(kind);
  // d ratio > 2 r  <=>  delta < 2 r (1 - 1/ratio) = (2 - sqrt2) r (FCC, SC) or (2 - sqrt3) r (BCC)
  if (!(overlap > 0) || !(overlap < 2 * radius * (1 - 1 / ratio)))
    throw std::invalid_argument("cubic_lattice: the overlap " + to_decimal(overlap) + " m must lie in (0, " +
                                (kind == LatticeKind::bcc ? "(2 - sqrt3)" : "(2 - sqrt2)") +
                                " r): nearest neighbours must touch and the next-nearest ones must not");
  const T d = 2 * radius - overlap;
  const bool fcc = kind == LatticeKind::fcc, bcc = kind == LatticeKind::bcc;
  // spacing of the position grid: a/2 (FCC: a = sqrt2 d; BCC: a = 2 d/sqrt3) or a (SC)
  const T step = fcc ? sqrt(T(2)) * d / 2 : bcc ? d / sqrt(T(3)) : d;
  const int steps_per_cell = fcc || bcc ? 2 : 1;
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
  static constexpr std::array<std::array<int, 3>, 2> bcc_basis{{{0, 0, 0}, {1, 1, 1}}};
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
        else if (bcc) add_cell(s, x, y, z, bcc_basis);
        else add_cell(s, x, y, z, sc_basis);
      }
  return s;
}

// The lattice after a homogeneous diagonal box strain (true, tension positive,
// as PeriodicBox::strain): edges L0 exp(strain), every position scaled by
// exp(strain_d) (one more rounding per component).  A Bravais lattice stays
// one, so it is still in equilibrium: the anisotropic states of
// reference/prestrained_lattice_moduli.hpp (whose strain is compression
// positive: eps0 = -strain).
template <class T> System<T> prestrained_lattice(System<T> s, const Vec3<T>& strain) {
  using std::exp;
  s.box.strain += strain;
  for (auto& x : s.particles.position)
    for (int a = 0; a < 3; ++a) x[a] *= exp(strain[a]);
  return s;
}

// Compiled once per precision, in app/model_free_<precision>.cpp (docs/building.md).
#define VERIDEM_CUBIC_LATTICE(how, T) \
  how template System<T> cubic_lattice<T>(LatticeKind, int, const T&, const T&, const T&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_CUBIC_LATTICE, extern)

}  // namespace veridem
