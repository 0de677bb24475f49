// The geometry of one contact, computed once per pair and step, read by
// every contact effect, written by none.
//
// Convention: particle i and j, branch vector l = x_j - x_i (minimum image),
// unit normal n = l / |l| from i to j, overlap delta = r_i + r_j - |l| > 0.
// The overlap rate is d(delta)/dt = -n . dl/dt, where dl/dt includes the
// affine flow of the deforming box: dl/dt = v_j - v_i + diag(rate) l
// (velocities are peculiar).  Positive rate: the spheres approach.
#pragma once

#include "veridem/linalg.hpp"

namespace veridem {

template <class T> struct PairGeometry {
  Vec3<T> normal;    // n, unit, from i to j
  T distance;        // |l| [m]
  T overlap;         // delta [m]
  T overlap_rate;    // d delta / dt [m/s]; computed only for laws that read velocity
  T reduced_radius;  // R* = r_i r_j / (r_i + r_j) [m]; computed only for laws that read it
};

template <class T> T reduced_radius(const T& r_i, const T& r_j) { return r_i * r_j / (r_i + r_j); }

template <class T>
PairGeometry<T> pair_geometry(const Vec3<T>& l, const T& radius_sum) {
  using std::sqrt;
  PairGeometry<T> g;
  g.distance = sqrt(l.squaredNorm());
  g.normal = l / g.distance;
  g.overlap = radius_sum - g.distance;
  g.overlap_rate = 0;
  g.reduced_radius = 0;
  return g;
}

template <class T>
T overlap_rate(const PairGeometry<T>& g, const Vec3<T>& l, const Vec3<T>& v_i, const Vec3<T>& v_j,
               const Vec3<T>& strain_rate) {
  const Vec3<T> dl_dt = v_j - v_i + strain_rate.cwiseProduct(l);
  return -g.normal.dot(dl_dt);
}

}  // namespace veridem
