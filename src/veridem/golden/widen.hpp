// A double run's round-off, from the same run in a wider precision started
// from the widened state (space/widen.hpp).
#pragma once

#include "veridem/precision.hpp"
#include "veridem/space/widen.hpp"

#include <algorithm>
#include <vector>

namespace veridem::golden {

// The largest |a_i - b_i|: a double run's round-off, when b is the same run
// in a wider precision.
inline double largest_difference(const std::vector<bin50>& a, const std::vector<bin50>& b) {
  double worst = 0;
  using std::abs;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, double(abs(a[i] - b[i])));
  return worst;
}

}  // namespace veridem::golden
