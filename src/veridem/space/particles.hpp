// Particle state: translational degrees of freedom only (contacts are
// frictionless, so rotation never couples in).
//
// Velocities are peculiar velocities: relative to the affine flow of the
// deforming box (docs/model.md).  Mass follows from radius and density,
// m = (4/3) pi r^3 rho.
#pragma once

#include "veridem/linalg.hpp"
#include "veridem/space/periodic_box.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace veridem {

template <class T> struct Particles {
  std::vector<Vec3<T>> position;  // [m], inside the primary cell
  std::vector<Vec3<T>> velocity;  // [m/s], peculiar
  std::vector<T> radius;          // [m]
  std::vector<T> mass;            // [kg]
  // Which particle each slot holds, once a run has sorted the particles in
  // space (partition/spatial_sort.hpp); empty until then, when slot i holds
  // particle i.  Files always list particles by id (io/run_writer.hpp).
  std::vector<std::size_t> id;

  std::size_t size() const { return radius.size(); }
  std::size_t id_of(std::size_t slot) const { return id.empty() ? slot : id[slot]; }
  // The extreme radii [m]; the cell list's reach and the shortest contact
  // time depend on them.  Not for an empty set of particles.
  const T& largest_radius() const { return *std::max_element(radius.begin(), radius.end()); }
  const T& smallest_radius() const { return *std::min_element(radius.begin(), radius.end()); }
};

template <class T> T sphere_volume(const T& radius) { return 4 * pi<T>() * radius * radius * radius / 3; }

template <class T> struct System {
  Particles<T> particles;
  PeriodicBox<T> box;
  T time = 0;
};

// s with its particles back in the order of their ids, and no ids.
template <class T> System<T> in_id_order(const System<T>& s) {
  System<T> out = s;
  const Particles<T>& from = s.particles;
  Particles<T>& to = out.particles;
  to.id.clear();
  for (std::size_t slot = 0; slot < from.id.size(); ++slot) {
    const std::size_t i = from.id[slot];
    to.position[i] = from.position[slot];
    to.velocity[i] = from.velocity[slot];
    to.radius[i] = from.radius[slot];
    to.mass[i] = from.mass[slot];
  }
  return out;
}

}  // namespace veridem
