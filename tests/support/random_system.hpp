// Random periodic systems for property tests, built from integer generators
// (rapidcheck shrinks integers well; no RC_PRE filtering needed).
#pragma once

#include "veridem/space/particles.hpp"

#include <rapidcheck.h>

#include <random>
#include <sstream>

namespace veridem::testing {

struct SystemRecipe {
  int particles;                 // 2 .. 200
  int r_min_um, r_max_um;        // radii in micrometres
  std::array<int, 3> cells;      // box edge = cells * 4.001 r_max (1 cell: the smallest legal box)
  std::array<int, 3> strain_permille;  // box strain, -400 .. 400 per mille
  std::uint64_t seed;
};

inline rc::Gen<SystemRecipe> system_recipes(int max_particles = 200) {
  return rc::gen::apply(
      [](int n, int r_min, int extra, int cx, int cy, int cz, int sx, int sy, int sz, std::uint64_t seed) {
        return SystemRecipe{n, r_min, r_min + extra, {cx, cy, cz}, {sx, sy, sz}, seed};
      },
      rc::gen::inRange(2, max_particles + 1), rc::gen::inRange(100, 1000), rc::gen::inRange(0, 2000),
      rc::gen::inRange(1, 7), rc::gen::inRange(1, 7), rc::gen::inRange(1, 7), rc::gen::inRange(-400, 401),
      rc::gen::inRange(-400, 401), rc::gen::inRange(-400, 401), rc::gen::arbitrary<std::uint64_t>());
}

// The strained box keeps every edge above 4 r_max: edges are chosen after
// the strain, then the reference edges derived.
template <class T> System<T> build_system(const SystemRecipe& r) {
  std::mt19937_64 random(r.seed);
  auto uniform = [&] { return T(static_cast<double>(random() >> 11) * 0x1.0p-53); };
  System<T> s;
  const T r_min = T(r.r_min_um) / 1000000, r_max = T(r.r_max_um) / 1000000;
  using std::exp;
  Vec3<T> edges;
  for (int k = 0; k < 3; ++k) {
    s.box.strain[k] = T(r.strain_permille[k]) / 1000;
    edges[k] = T(r.cells[k]) * r_max * 4001 / 1000;
    s.box.reference_edges[k] = edges[k] / exp(s.box.strain[k]);
  }
  for (int i = 0; i < r.particles; ++i) {
    s.particles.radius.push_back(r_min + uniform() * (r_max - r_min));
    const Vec3<T> L = s.box.edges();
    s.particles.position.push_back(wrap(Vec3<T>(uniform() * L.x(), uniform() * L.y(), uniform() * L.z()), L));
    s.particles.velocity.push_back(Vec3<T>(uniform() - T(1) / 2, uniform() - T(1) / 2, uniform() - T(1) / 2));
    s.particles.mass.push_back(sphere_volume(s.particles.radius.back()) * 2000);
  }
  if (r.r_max_um > r.r_min_um) s.particles.radius[0] = r_max;  // the cell size is set by the largest
  return s;
}

// The system as a scene file for `veridem run` (explicit particle list), so a
// shrunk counterexample can be rerun outside the test.
template <class T> std::string as_scene_toml(const System<T>& s, const std::string& effects) {
  std::ostringstream out;
  out.precision(17);
  const Vec3<T> L = s.box.edges();
  out << "[particles]\ndensity = 2000\n\n[box]\nedges = [" << double(L.x()) << ", " << double(L.y()) << ", "
      << double(L.z()) << "]\n\n[effects]\n" << effects << "\n[time_step]\ntc_divisor = 50\n\n[[stages]]\ntype = \"run\"\nduration = 1e-7\n";
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const auto& x = s.particles.position[i];
    const auto& v = s.particles.velocity[i];
    out << "\n[[particles.list]]\nposition = [" << double(x.x()) << ", " << double(x.y()) << ", " << double(x.z())
        << "]\nvelocity = [" << double(v.x()) << ", " << double(v.y()) << ", " << double(v.z()) << "]\nradius = "
        << double(s.particles.radius[i]) << "\n";
  }
  return out.str();
}

}  // namespace veridem::testing
