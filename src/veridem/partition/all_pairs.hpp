// The reference neighbour search: every pair i < j, O(N^2).  The cell list
// is tested equal to this (tests/unit/test_partition.cpp).
#pragma once

#include "veridem/space/particles.hpp"

#include <cstddef>

namespace veridem {

// Calls visit(i, j, l) for every pair i < j whose spheres overlap, with
// l = minimum image of x_j - x_i (the branch vector from i to j).
template <class T, class Visit> void for_each_overlapping_pair_all_pairs(const System<T>& s, Visit&& visit) {
  const Vec3<T> L = s.box.edges();
  const auto& x = s.particles.position;
  const auto& r = s.particles.radius;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const Vec3<T> l = minimum_image(x[i], x[j], L);
      const T reach = r[i] + r[j];
      if (l.squaredNorm() < reach * reach) visit(i, j, l);
    }
  }
}

}  // namespace veridem
