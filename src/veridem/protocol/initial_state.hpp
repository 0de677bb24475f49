// The initial system of a scene: radii, masses, box, and (for random
// scenes) positions and velocities of a granular gas.
//
// Random radii are uniform in [r_min, r_max], r_min = 2<r>/(1+w),
// r_max = w r_min (mean <r>, width ratio w).  Positions: random sequential
// addition without overlap (drawn in double as fractions of the edge, then
// scaled in the run's precision).  Velocity components uniform in
// [-speed, speed], then the mean momentum is removed.
#pragma once

#include "veridem/protocol/random_stream.hpp"
#include "veridem/scene/scene.hpp"
#include "veridem/space/particles.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace veridem {

template <class T> void set_masses(Particles<T>& p, const T& density) {
  p.mass.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) p.mass[i] = sphere_volume(p.radius[i]) * density;
}

// Radii, masses and the box; positions are set by randomise_positions (or
// come from the scene's list).
template <class T> System<T> initial_system(const Scene& scene, RandomStream& random) {
  System<T> s;
  Particles<T>& p = s.particles;
  if (!scene.particles.list.empty()) {
    for (const auto& e : scene.particles.list) {
      p.position.emplace_back(e.position[0].as<T>(), e.position[1].as<T>(), e.position[2].as<T>());
      p.velocity.emplace_back(e.velocity[0].as<T>(), e.velocity[1].as<T>(), e.velocity[2].as<T>());
      p.radius.push_back(e.radius.as<T>());
    }
  } else {
    const T w = scene.particles.radius->width_ratio.as<T>();
    const T r_min = scene.particles.radius->r_min<T>();
    const T r_max = w * r_min;
    for (std::size_t i = 0; i < scene.particles.count; ++i) p.radius.push_back(r_min + T(random.uniform()) * (r_max - r_min));
    p.position.assign(p.radius.size(), Vec3<T>::Zero());
    p.velocity.assign(p.radius.size(), Vec3<T>::Zero());
  }
  set_masses(p, scene.particles.density.as<T>());
  if (scene.box.edges) {
    const auto& e = *scene.box.edges;
    s.box.reference_edges = Vec3<T>(e[0].as<T>(), e[1].as<T>(), e[2].as<T>());
  } else {
    using std::cbrt;
    T solid = 0;
    for (const T& r : p.radius) solid += sphere_volume(r);
    const T edge = cbrt(solid / scene.box.volume_fraction->as<T>());
    s.box.reference_edges = Vec3<T>(edge, edge, edge);
  }
  for (auto& x : p.position) x = wrap(x, s.box.edges());
  return s;
}

// Random sequential addition, largest sphere first: each sphere at a
// uniformly random place that overlaps no sphere placed before it (checked
// in double with a relative margin of 1e-9, so rounding to the run's
// precision cannot create an overlap).
template <class T> void randomise_positions(System<T>& s, RandomStream& random) {
  constexpr int attempts_per_particle = 100000;
  const std::size_t n = s.particles.size();
  std::vector<std::array<double, 3>> fraction(n);
  std::vector<double> radius(n);
  const Vec3<T> L = s.box.edges();
  const std::array<double, 3> edge{double(L.x()), double(L.y()), double(L.z())};
  for (std::size_t i = 0; i < n; ++i) radius[i] = double(s.particles.radius[i]);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return radius[a] > radius[b]; });
  for (std::size_t placed_count = 0; placed_count < n; ++placed_count) {
    const std::size_t i = order[placed_count];
    bool placed = false;
    for (int attempt = 0; attempt < attempts_per_particle && !placed; ++attempt) {
      fraction[i] = {random.uniform(), random.uniform(), random.uniform()};
      placed = true;
      for (std::size_t p = 0; p < placed_count && placed; ++p) {
        const std::size_t j = order[p];
        double d2 = 0;
        for (int k = 0; k < 3; ++k) {
          double d = (fraction[i][k] - fraction[j][k]);
          d -= std::round(d);
          d2 += d * d * edge[k] * edge[k];
        }
        const double reach = (radius[i] + radius[j]) * (1 + 1e-9);
        placed = d2 > reach * reach;
      }
    }
    if (!placed)
      throw std::runtime_error("randomise: could not place sphere " + std::to_string(i) + " of " + std::to_string(n) +
                               " without overlap; lower [box] volume_fraction (random sequential addition jams near 0.38)");
  }
  for (std::size_t i = 0; i < n; ++i)
    s.particles.position[i] = wrap(Vec3<T>(T(fraction[i][0]) * L.x(), T(fraction[i][1]) * L.y(), T(fraction[i][2]) * L.z()), L);
}

template <class T> void randomise_velocities(System<T>& s, RandomStream& random, const T& speed) {
  Particles<T>& p = s.particles;
  Vec3<T> momentum = Vec3<T>::Zero();
  T mass = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int k = 0; k < 3; ++k) p.velocity[i][k] = speed * (2 * T(random.uniform()) - 1);
    momentum += p.mass[i] * p.velocity[i];
    mass += p.mass[i];
  }
  for (auto& v : p.velocity) v -= momentum / mass;
}

// Compiled once per precision, in app/model_free_<precision>.cpp (docs/building.md).
#define VERIDEM_RANDOMISE_POSITIONS(how, T) how template void randomise_positions<T>(System<T>&, RandomStream&);
VERIDEM_FOR_EACH_PRECISION(VERIDEM_RANDOMISE_POSITIONS, extern)

}  // namespace veridem
