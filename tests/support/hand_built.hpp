// Systems built by hand for unit and hard-case tests: a few spheres placed
// where the test needs them in a periodic cubic box.
#pragma once

#include "veridem/space/particles.hpp"

#include <vector>

namespace veridem::testing {

// Spheres of the given radii, centres, velocities and masses in a periodic
// cubic box of edge L.
template <class T>
System<T> spheres_in_cube(const T& L, std::vector<T> radius, std::vector<Vec3<T>> position,
                          std::vector<Vec3<T>> velocity, std::vector<T> mass) {
  System<T> s;
  s.box.reference_edges = Vec3<T>(L, L, L);
  s.particles.radius = std::move(radius);
  s.particles.position = std::move(position);
  s.particles.velocity = std::move(velocity);
  s.particles.mass = std::move(mass);
  return s;
}

// Two spheres of radius r at rest on the line y = z = L/2, centres at x0 and
// x1, of unit mass (for the pair search, which masses do not affect).
template <class T> System<T> resting_pair_on_x(const T& L, const T& r, const T& x0, const T& x1) {
  return spheres_in_cube<T>(L, {r, r}, {Vec3<T>(x0, L / 2, L / 2), Vec3<T>(x1, L / 2, L / 2)},
                            {Vec3<T>::Zero(), Vec3<T>::Zero()}, {T(1), T(1)});
}

}  // namespace veridem::testing
