// Random periodic systems for property tests, built from integer generators
// (rapidcheck shrinks integers well; no RC_PRE filtering needed).
//
// What they cover (classify_contacts reports it for each property):
// width ratios w = r_max/r_min of 1, 1.01, 1.5, 2, 3 (the paper's), 5, 10;
// boxes sized for an expected coordination Z of 0.1 .. 12 (or, with
// target_z_tenths = 0, by whole cells: mostly dilute), boxes of 1 to 6 cells strained by up to +-40 % per axis,
// centres uniform in the box so that contacts across the periodic boundary
// are common.  Every system has at least one contact: sphere 1 is placed
// overlapping sphere 0 (at 0.5 .. 0.95 of the contact distance, in a random
// direction, wrapped), so no property passes trivially on a contact-free
// system.
#pragma once

#include "veridem/space/particles.hpp"

#include <rapidcheck.h>

#include <cmath>
#include <random>
#include <sstream>

namespace veridem::testing {

struct SystemRecipe {
  int particles;                 // 2 .. 200
  int r_min_um, r_max_um;        // radii in micrometres
  std::array<int, 3> cells;      // box edge = cells * 4.001 r_max (1 cell: the smallest legal box)
  std::array<int, 3> strain_permille;  // box strain, -400 .. 400 per mille
  std::uint64_t seed;
  // > 0: the box is sized instead for an expected coordination Z = this/10
  // of uniformly placed centres, Z = (N - 1) (4 pi / 3) E[(r_i + r_j)^3] / V,
  // its edges in the proportions of `cells`, none below 4.001 r_max.
  int target_z_tenths = 0;
};

// Width ratios w = r_max / r_min, per mille: monodisperse, nearly so, the
// paper's 3 and the wide 10 among others.
inline rc::Gen<int> width_ratios_permille() { return rc::gen::element(1000, 1010, 1500, 2000, 3000, 5000, 10000); }

inline rc::Gen<SystemRecipe> system_recipes(int max_particles = 200) {
  return rc::gen::apply(
      [](int n, int r_min, int w, int cx, int cy, int cz, int sx, int sy, int sz, std::uint64_t seed, int z) {
        return SystemRecipe{n, r_min, r_min * w / 1000, {cx, cy, cz}, {sx, sy, sz}, seed, z};
      },
      rc::gen::inRange(2, max_particles + 1), rc::gen::inRange(100, 1000), width_ratios_permille(),
      rc::gen::inRange(1, 7), rc::gen::inRange(1, 7), rc::gen::inRange(1, 7), rc::gen::inRange(-400, 401),
      rc::gen::inRange(-400, 401), rc::gen::inRange(-400, 401), rc::gen::arbitrary<std::uint64_t>(),
      rc::gen::inRange(0, 121));
}

// Expected (r_i + r_j)^3 for two radii uniform on [a, b]:
// 2 E[r^3] + 6 E[r^2] E[r], E[r^k] = (b^{k+1} - a^{k+1}) / ((k + 1)(b - a)).
inline double mean_cubed_contact_distance(double a, double b) {
  auto moment = [&](int k) {
    return b > a ? (std::pow(b, k + 1) - std::pow(a, k + 1)) / ((k + 1) * (b - a)) : std::pow(a, k);
  };
  return 2 * moment(3) + 6 * moment(2) * moment(1);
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
  double scale = 0;  // edge per unit of `cells` for the target coordination
  if (r.target_z_tenths > 0) {
    const double volume = (r.particles - 1) * (4 * 3.141592653589793 / 3) *
                          mean_cubed_contact_distance(r.r_min_um * 1e-6, r.r_max_um * 1e-6) / (r.target_z_tenths / 10.0);
    scale = std::cbrt(volume / (r.cells[0] * r.cells[1] * r.cells[2]));
  }
  for (int k = 0; k < 3; ++k) {
    s.box.strain[k] = T(r.strain_permille[k]) / 1000;
    edges[k] = T(r.cells[k]) * r_max * 4001 / 1000;
    if (r.target_z_tenths > 0) edges[k] = std::max(T(scale * r.cells[k]), r_max * 4001 / 1000);
    s.box.reference_edges[k] = edges[k] / exp(s.box.strain[k]);
  }
  for (int i = 0; i < r.particles; ++i) {
    s.particles.radius.push_back(r_min + uniform() * (r_max - r_min));
    const Vec3<T> L = s.box.edges();
    s.particles.position.push_back(wrap(Vec3<T>(uniform() * L.x(), uniform() * L.y(), uniform() * L.z()), L));
    s.particles.velocity.push_back(Vec3<T>(uniform() - T(1) / 2, uniform() - T(1) / 2, uniform() - T(1) / 2));
    s.particles.mass.push_back(sphere_volume(s.particles.radius.back()) * 2000);
  }
  if (r.r_max_um > r.r_min_um) {  // the cell size is set by the largest; its mass follows (density 2000)
    s.particles.radius[0] = r_max;
    s.particles.mass[0] = sphere_volume(r_max) * 2000;
  }
  if (r.particles >= 2) {  // the guaranteed contact
    Vec3<T> direction;
    do {
      direction = Vec3<T>(2 * uniform() - 1, 2 * uniform() - 1, 2 * uniform() - 1);
    } while (!(direction.squaredNorm() > T(1) / 100 && direction.squaredNorm() <= 1));
    using std::sqrt;
    const T reach = (s.particles.radius[0] + s.particles.radius[1]) * (T(1) / 2 + uniform() * 45 / 100);
    s.particles.position[1] = wrap(Vec3<T>(s.particles.position[0] + reach * direction / sqrt(direction.squaredNorm())), s.box.edges());
  }
  return s;
}

// Contacts of sphere i, by brute force over all pairs (minimum image).
template <class T> int contacts_of(const System<T>& s, std::size_t i) {
  const Vec3<T> L = s.box.edges();
  int count = 0;
  for (std::size_t j = 0; j < s.particles.size(); ++j) {
    if (j == i) continue;
    const T reach = s.particles.radius[i] + s.particles.radius[j];
    if (minimum_image(s.particles.position[i], s.particles.position[j], L).squaredNorm() < reach * reach) ++count;
  }
  return count;
}

// Reports in rapidcheck's summary what kind of system a case was: its
// coordination Z = 2 N_c / N, its width ratio, and whether a contact
// crosses the periodic boundary.  Fails the case if it has no contact (the
// generator guarantees one).
template <class T> void classify_contacts(const System<T>& s) {
  const Vec3<T> L = s.box.edges();
  std::size_t contacts = 0;
  bool across = false;
  T r_min = s.particles.radius[0], r_max = r_min;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    r_min = std::min(r_min, s.particles.radius[i]), r_max = std::max(r_max, s.particles.radius[i]);
    for (std::size_t j = i + 1; j < s.particles.size(); ++j) {
      const T reach = s.particles.radius[i] + s.particles.radius[j];
      const Vec3<T> l = minimum_image(s.particles.position[i], s.particles.position[j], L);
      if (!(l.squaredNorm() < reach * reach)) continue;
      ++contacts;
      across = across || (l - (s.particles.position[j] - s.particles.position[i])).squaredNorm() > 0;
    }
  }
  const double z = 2.0 * double(contacts) / double(s.particles.size()), w = double(r_max / r_min);
  RC_CLASSIFY(z < 1, "Z < 1");
  RC_CLASSIFY(z >= 1 && z < 4, "1 <= Z < 4");
  RC_CLASSIFY(z >= 4, "Z >= 4 (many contacts per sphere)");
  RC_CLASSIFY(w >= 3, "w >= 3");
  RC_CLASSIFY(w >= 5, "w >= 5 (the sampled spread of the w = 10 recipes)");
  RC_CLASSIFY(across, "a contact across the periodic boundary");
  RC_ASSERT(contacts > 0u);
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
