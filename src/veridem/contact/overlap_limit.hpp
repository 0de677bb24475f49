// The deepest overlap the contact model is trusted at (docs/hard-cases.md,
// "Runtime guards"): a pair is outside the model when its overlap exceeds
// the smaller radius, delta > min(r_i, r_j).  There the centre of the
// smaller sphere lies inside the larger one: the pair no longer describes
// two bodies touching, a sphere can be pushed through another, and at
// delta = r_i + r_j (coincident centres) the normal itself is undefined.
// Healthy runs stay well below: the paper's protocol at its densest
// (nu = 0.82, scenes/default.toml) reaches delta = 0.37 min(r_i, r_j); an
// unstable run grows its overlaps exponentially, so a lower limit would
// stop it only a few steps earlier.
#pragma once

#include <algorithm>
#include <cstddef>

namespace veridem {

template <class T> bool beyond_overlap_limit(const T& overlap, const T& r_i, const T& r_j) {
  return overlap > std::min(r_i, r_j);
}

// The first pair (in visiting order) beyond the limit in one force evaluation.
struct OverlapAlarm {
  bool raised = false;
  std::size_t i = 0, j = 0;
};

}  // namespace veridem
