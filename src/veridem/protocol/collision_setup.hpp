// The two-sphere head-on collision problem and what is measured of it
// (protocol/collision.hpp says how).
#pragma once

#include "veridem/integrate/velocity_verlet.hpp"

namespace veridem {

template <class T> struct CollisionSetup {
  T r1, r2, m1, m2;
  T gap;     // initial surface gap [m]
  T v1, v2;  // initial velocities along +x [m/s]
  T dt;
  Scheme scheme = Scheme::velocity_verlet;
};

template <class T> struct CollisionMeasurement {
  T t_start, t_c, e, e_separation, max_overlap;
  std::size_t steps;
};

// Steps enough for the spheres to meet and for a contact lasting up to `bound`
// [s], with room to spare: four times the approach time, plus 10 steps.
template <class T> std::size_t step_budget(const CollisionSetup<T>& c, const T& bound) {
  using std::abs;
  const T approach_time = c.gap / abs(c.v1 - c.v2);
  return static_cast<std::size_t>((approach_time * 4 + bound) / c.dt) + 10;
}

// Two spheres on the x axis, centred in the box.
template <class T> System<T> collision_system(const CollisionSetup<T>& c) {
  System<T> s;
  const T edge = 4 * (c.r1 + c.r2);
  s.box.reference_edges = Vec3<T>(edge, edge, edge);
  const T distance = c.r1 + c.r2 + c.gap;
  const T middle = edge / 2;
  s.particles.position = {Vec3<T>(middle - distance / 2, middle, middle), Vec3<T>(middle + distance / 2, middle, middle)};
  s.particles.velocity = {Vec3<T>(c.v1, 0, 0), Vec3<T>(c.v2, 0, 0)};
  s.particles.radius = {c.r1, c.r2};
  s.particles.mass = {c.m1, c.m2};
  return s;
}

// Compiled once per precision, in app/model_free_<precision>.cpp (docs/building.md).
#define VERIDEM_COLLISION_SYSTEM(how, T) how template System<T> collision_system<T>(const CollisionSetup<T>&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_COLLISION_SYSTEM, extern)

}  // namespace veridem
