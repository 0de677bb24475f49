// The state of a time integration beyond the system itself (plain data,
// so that the checkpoint files of protocol/checkpoint.hpp need not see the
// integrator).
#pragma once

#include "veridem/space/particles.hpp"

#include <cstddef>
#include <vector>

namespace veridem {

// What a run must keep to continue bit for bit (protocol/checkpoint.hpp):
// the state with its box's strain rate, the forces of the last evaluation
// (they saw the half-step velocity, so the state alone cannot give them back)
// where the box strain of the current rate started, and the steps since the
// particles were last sorted in space (partition/spatial_sort.hpp; the ids
// are in the system).  The neighbour list need not be kept: contacts are
// visited in a fixed order whenever it was built (partition/cell_list.hpp).
template <class T> struct Motion {
  System<T> system;
  std::vector<Vec3<T>> force;
  Vec3<T> strain_at_rate_start;
  std::size_t steps_at_rate = 0;
  std::size_t steps_since_sort = 0;
};

}  // namespace veridem
