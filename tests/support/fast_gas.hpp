// A fast periodic gas for the pair-search tests (the neighbour list against
// all pairs, the step loop's allocations): `count` spheres of the paper's
// radii, uniform in 0.5 .. 1.5 mm with sphere 0 the largest (it sets the
// cell width), placed without overlap at volume fraction 0.3 with velocity
// components uniform up to 100 m/s, density 2000 kg/m^3.
#pragma once

#include "veridem/protocol/initial_state.hpp"

#include <cstdint>

namespace veridem::testing {

template <class T> System<T> fast_gas(int count, std::uint64_t seed) {
  RandomStream random(seed);
  System<T> s;
  const T r_min = T(5) / 10000, r_max = 3 * r_min;
  T solid = 0;
  for (int i = 0; i < count; ++i) {
    s.particles.radius.push_back(r_min + T(random.uniform()) * (r_max - r_min));
    solid += sphere_volume(s.particles.radius.back());
  }
  s.particles.radius[0] = r_max;
  using std::cbrt;
  const T edge = cbrt(solid * 10 / 3);  // volume fraction 0.3
  s.box.reference_edges = Vec3<T>(edge, edge, edge);
  s.particles.position.assign(count, Vec3<T>::Zero());
  s.particles.velocity.assign(count, Vec3<T>::Zero());
  set_masses(s.particles, T(2000));
  randomise_positions(s, random);
  randomise_velocities(s, random, T(100));
  return s;
}

}  // namespace veridem::testing
