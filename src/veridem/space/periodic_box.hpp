// The periodic cuboid box and its affine deformation.
//
// The box is [0, L_x) x [0, L_y) x [0, L_z) with periodic images in every
// direction.  It deforms by a prescribed diagonal (true, logarithmic) strain
// rate: L_d(t) = L0_d exp(eps_d(t)), d eps_d/dt = rate_d.  Particle positions
// follow the box affinely (x_d -> x_d L_d(new)/L_d(old)), as the paper's
// group does (docs/model.md, "Box deformation").  Compression is a negative
// strain rate.
#pragma once

#include "veridem/linalg.hpp"

#include <cstddef>
#include <limits>

namespace veridem {

template <class T> struct PeriodicBox {
  Vec3<T> reference_edges;           // L0, edges at zero strain [m]
  Vec3<T> strain = Vec3<T>::Zero();  // true strain eps_d
  Vec3<T> strain_rate = Vec3<T>::Zero();  // current d eps_d / dt [1/s]

  Vec3<T> edges() const {
    using std::exp;
    return Vec3<T>(reference_edges.x() * exp(strain.x()), reference_edges.y() * exp(strain.y()),
                   reference_edges.z() * exp(strain.z()));
  }
  T volume() const {
    const Vec3<T> L = edges();
    return L.x() * L.y() * L.z();
  }
};

// The strain `steps` steps of dt after `origin` at a constant rate, from the
// step count rather than summed step by step: the rounding stays that of one
// product instead of growing with the number of steps (in float, summing
// left a compression stage at volume fraction 0.60001 instead of 0.6).
template <class T>
Vec3<T> strain_after_steps(const Vec3<T>& origin, const Vec3<T>& rate, std::size_t steps, const T& dt) {
  return origin + (T(steps) * dt) * rate;
}

// Minimum-image displacement from a to b, for positions inside the primary
// cell (so each component of b - a lies in (-L, L)).  Valid for contacts
// while |b - a| < L_d / 2 in every direction, which the cell list checks
// (every edge must exceed twice the largest contact distance).
template <class T> Vec3<T> minimum_image(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& edges) {
  Vec3<T> d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (d[k] > edges[k] / 2) d[k] -= edges[k];
    else if (d[k] < -edges[k] / 2) d[k] += edges[k];
  }
  return d;
}

// Maps a position into the primary cell [0, L).  A coordinate well inside
// (0, L), nearly every one in every step, is returned as it is: there x / L
// rounds below 1, so floor(x / L) = 0 and the general formula gives x back
// bit for bit anyway.  Skipping its division and rounding makes a double
// step of the paper's scene about 4 % cheaper (docs/performance.md).
// Where division is correctly rounded, x / L < 1 for every x < L: the
// exact quotient is at most (L - u) / L, u the spacing just below L, which
// is at most the largest value under 1.  The margin of 4 eps covers a
// precision whose division might be off by an ulp.
template <class T> Vec3<T> wrap(Vec3<T> x, const Vec3<T>& edges) {
  using std::floor;
  for (int k = 0; k < 3; ++k) {
    if (x[k] > 0 && x[k] < edges[k] * (1 - 4 * std::numeric_limits<T>::epsilon())) continue;
    x[k] -= edges[k] * floor(x[k] / edges[k]);
    if (x[k] >= edges[k]) x[k] -= edges[k];  // floor rounding can leave x == L
  }
  return x;
}

}  // namespace veridem
