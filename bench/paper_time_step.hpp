// The benchmarks' time step: as in the paper, t_c / 50 of the undamped
// contact of the two lightest spheres of the packing, with k = 1e8 kg/s^2
// and gamma = 1 kg/s (docs/model.md, "Time integration").
#pragma once

#include "veridem/contact/pair_timescales.hpp"
#include "veridem/space/particles.hpp"

#include <algorithm>

namespace veridem::bench {

template <class T> T paper_dt(const System<T>& s) {
  const T m = *std::min_element(s.particles.mass.begin(), s.particles.mass.end());
  return contact_duration(reduced_mass(m, m), T(100000000), T(1)) / 50;
}

}  // namespace veridem::bench
