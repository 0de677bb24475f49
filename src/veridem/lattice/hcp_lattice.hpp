// The ideal hexagonal close-packed lattice of equal spheres, pre-compressed:
// every nearest-neighbour pair overlaps by `overlap` delta [m], no other pair
// touches.  The state of reference/hcp_lattice_moduli.hpp.
//
//   centre distance   d = 2 r - delta = a,  c = sqrt(8/3) a (ideal), c along z
//   orthorhombic cell a x sqrt3 a x c with 4 spheres:
//     A (z = 0):    (0, 0, 0), (a/2, sqrt3 a/2, 0)
//     B (z = c/2):  (a/2, a/(2 sqrt3), c/2), (0, 2a/sqrt3, c/2)
//   12 neighbours (6 in the plane, 3 above, 3 below), 6N contacts;
//   the second shell at sqrt2 d stays out of reach while delta < (2 - sqrt2) r.
//   box  n x n x n cells, edges (n a, n sqrt3 a, n c); the cell list needs
//   every edge > 4 r, so n >= 3 (n a > 4 r).
// Positions are sums of a few rounded multiples of a, sqrt3 a and c: a few
// roundings each (the irrational lengths cannot be exact).
//
// Not a Bravais lattice: the B spheres relax against the A spheres under a
// basal-plane-anisotropic step (reference/hcp_lattice_moduli.hpp derives it).
#pragma once

#include "veridem/space/particles.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace veridem {

template <class T> System<T> hcp_lattice(int cells, const T& radius, const T& overlap, const T& density) {
  using std::sqrt;
  if (!(radius > 0) || !(density > 0)) throw std::invalid_argument("hcp_lattice: radius and density must be positive");
  if (!(overlap > 0) || !(overlap < (2 - sqrt(T(2))) * radius))
    throw std::invalid_argument("hcp_lattice: the overlap " + to_decimal(overlap) +
                                " m must lie in (0, (2 - sqrt2) r): nearest neighbours must touch and the next-nearest ones (at sqrt2 d) must not");
  const T a = 2 * radius - overlap, root3 = sqrt(T(3)), c = a * sqrt(T(8) / 3);
  if (!(T(cells) * a > 4 * radius))
    throw std::invalid_argument("hcp_lattice: " + std::to_string(cells) + " cells per edge give an x edge of " +
                                to_decimal(T(T(cells) * a)) + " m, not longer than 4 r (the cell list's limit); use at least 3");
  const std::array<std::array<T, 3>, 4> basis{{{T(0), T(0), T(0)},
                                               {a / 2, root3 * a / 2, T(0)},
                                               {a / 2, a / (2 * root3), c / 2},
                                               {T(0), 2 * a / root3, c / 2}}};
  System<T> s;
  s.box.reference_edges = Vec3<T>(T(cells) * a, T(cells) * root3 * a, T(cells) * c);
  for (int z = 0; z < cells; ++z)
    for (int y = 0; y < cells; ++y)
      for (int x = 0; x < cells; ++x)
        for (const auto& b : basis) {
          s.particles.position.emplace_back(T(x) * a + b[0], T(y) * root3 * a + b[1], T(z) * c + b[2]);
          s.particles.velocity.push_back(Vec3<T>::Zero());
          s.particles.radius.push_back(radius);
          s.particles.mass.push_back(sphere_volume(radius) * density);
        }
  return s;
}

// Compiled once per precision, in app/model_free_<precision>.cpp (docs/building.md).
#define VERIDEM_HCP_LATTICE(how, T) how template System<T> hcp_lattice<T>(int, const T&, const T&, const T&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_HCP_LATTICE, extern)

}  // namespace veridem
