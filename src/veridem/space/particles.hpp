// Particle state: translational degrees of freedom only (contacts are
// frictionless, so rotation never couples in).
//
// Velocities are peculiar velocities: relative to the affine flow of the
// deforming box (docs/model.md).  Mass follows from radius and density,
// m = (4/3) pi r^3 rho.
#pragma once

#include "veridem/linalg.hpp"
#include "veridem/space/periodic_box.hpp"

#include <cstddef>
#include <vector>

namespace veridem {

template <class T> struct Particles {
  std::vector<Vec3<T>> position;  // [m], inside the primary cell
  std::vector<Vec3<T>> velocity;  // [m/s], peculiar
  std::vector<T> radius;          // [m]
  std::vector<T> mass;            // [kg]

  std::size_t size() const { return radius.size(); }
};

template <class T> T sphere_volume(const T& radius) { return 4 * pi<T>() * radius * radius * radius / 3; }

template <class T> struct System {
  Particles<T> particles;
  PeriodicBox<T> box;
  T time = 0;
};

}  // namespace veridem
