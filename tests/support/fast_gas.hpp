// A fast periodic gas for the pair-search tests (the neighbour list against
// all pairs, the step loop's allocations, sorting in space): `count` spheres
// of the paper's radii, uniform in 0.5 .. 1.5 mm with sphere 0 the largest
// (it sets the cell width), placed without overlap at volume fraction
// `parts` / `per` (0.3 unless given) with velocity components uniform up to
// 100 m/s, density 2000 kg/m^3.  The fraction is a ratio of integers so that
// the box edge, cbrt(solid * per / parts), is the same bits for a given
// fraction however it is written.
#pragma once

#include "veridem/contact/pair_timescales.hpp"
#include "veridem/protocol/initial_state.hpp"

#include <cstdint>

namespace veridem::testing {

template <class T> System<T> fast_gas(int count, std::uint64_t seed, int parts = 3, int per = 10) {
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
  const T edge = cbrt(solid * per / parts);
  s.box.reference_edges = Vec3<T>(edge, edge, edge);
  s.particles.position.assign(count, Vec3<T>::Zero());
  s.particles.velocity.assign(count, Vec3<T>::Zero());
  set_masses(s.particles, T(2000));
  randomise_positions(s, random);
  randomise_velocities(s, random, T(100));
  return s;
}

// The paper's dt for these radii: the undamped-law contact time of two of
// the smallest spheres (docs/model.md), over 50.
template <class T> T fast_gas_dt() {
  const T m_min = sphere_volume(T(5) / 10000) * 2000;
  return contact_duration(reduced_mass(m_min, m_min), T(100000000), T(1)) / 50;
}

}  // namespace veridem::testing
