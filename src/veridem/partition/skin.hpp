// When a Verlet list built with a skin may have missed a contact.
//
// The list built at time t0 holds every pair whose minimum-image distance
// was below r_i + r_j + s (s the skin).  Measure each particle's motion
// since then in box-scaled (fractional) coordinates u = x / L, and express
// it at the current box scale: D_i = diag(L) (u_i - u_i0), wrapped to the
// nearest image.  For any image of a pair, the current branch vector is
//
//   l = diag(lambda) l0' + (D_j - D_i),    lambda_d = L_d / L0_d,
//
// with l0' the same image at t0, so |l0'| >= r_i + r_j + s for every pair
// not in the list (the minimum image is the nearest).  Hence
//
//   |l| >= lambda_min (reach + s) - (d1 + d2),   reach = r_i + r_j <= 2 r_max,
//
// with d1 >= d2 the two largest |D_i|.  A missed pair cannot touch while
// lambda_min (reach + s) - reach > d1 + d2 for every reach in (0, 2 r_max],
// i.e. while
//
//   d1 + d2 + rounding < lambda_min s - max(0, 1 - lambda_min) 2 r_max.
//
// Without deformation (lambda = 1) this is the usual "max displacement
// below s/2"; the strain term makes it conservative in a deforming box.
#pragma once

#include "veridem/linalg.hpp"

#include <limits>

namespace veridem {

// How far the two fastest particles may still move (d1 + d2 must stay below
// this), given the smallest edge ratio lambda_min = min_d L_d / L0_d since
// the build.  Negative or zero: rebuild.  `rounding` bounds the round-off of
// the distances and displacements compared (skin_rounding below).
template <class T>
T skin_budget(const T& skin, const T& lambda_min, const T& r_max, const T& rounding) {
  const T shrink = lambda_min < 1 ? T(1 - lambda_min) : T(0);
  return lambda_min * skin - shrink * 2 * r_max - rounding;
}

// Round-off of the quantities the criterion compares: positions of size up
// to L_max are subtracted, wrapped and scaled (a few roundings each, each at
// most eps L_max), and squared distances up to (2 r_max + s)^2 compared.
// 16 eps (L_max + 2 r_max + s) is several times the sum of these.
template <class T> T skin_rounding(const T& edge_max, const T& skin, const T& r_max) {
  return 16 * std::numeric_limits<T>::epsilon() * (edge_max + 2 * r_max + skin);
}

// The skin the simulation uses: a fifth of the smallest radius.  A wider
// skin lists more pairs (the shell adds about 3 s / (r_i + r_j) candidates
// per contact distance: ~ 15 % for the paper's radii), a narrower one
// rebuilds more often.  Driven quasi-statically a packing moves slowly and
// the strain term dominates: with s = r_min / 5 and w = 3 a rebuild is due
// after a box strain of about s / (2 r_max) = 1/30 at the latest.
template <class T> T default_skin(const T& r_min) { return r_min / 5; }

}  // namespace veridem
