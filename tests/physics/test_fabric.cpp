// The fabric tensor, the coordination number and rattler removal against
// brute-force recomputations from the all-pairs contact list.
//
// Systems: tests/support/random_system.hpp (random centres, any overlaps, 2
// to 200 spheres, w = 1 .. 10, from dilute gases with a single contact to
// packings with ~20 contacts per sphere; the classes are reported by
// classify_contacts), the paper's law.
#include "physics/physics_support.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

namespace veridem::physics {
namespace test_fabric {

using M = Paper;

// Contact pairs (i < j) by brute force.
template <class T> std::vector<std::pair<std::size_t, std::size_t>> all_contacts(const System<T>& s) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for_each_overlapping_pair_all_pairs(s, [&](std::size_t i, std::size_t j, const Vec3<T>&) { pairs.emplace_back(i, j); });
  return pairs;
}

// Dense random packings (the trace and the rattler tests): 20 .. 200 spheres, width ratio
// r_max / r_min <= 3 (the paper's), 1 .. 3 cells per edge, so the mean
// number of centres within contact distance spans ~1 to ~20 and the 4-core
// ranges from empty through partial to everything.
rc::Gen<testing::SystemRecipe> dense_recipes(int max_particles) {
  return rc::gen::apply(
      [](int n, int r_min, int extra_halves, int cx, int cy, int cz, int sx, int sy, int sz, std::uint64_t seed) {
        return testing::SystemRecipe{n, r_min, r_min + r_min * extra_halves / 2, {cx, cy, cz}, {sx, sy, sz}, seed};
      },
      rc::gen::inRange(20, max_particles + 1), rc::gen::inRange(100, 1000), rc::gen::inRange(0, 5),
      rc::gen::inRange(1, 4), rc::gen::inRange(1, 4), rc::gen::inRange(1, 4), rc::gen::inRange(-400, 401),
      rc::gen::inRange(-400, 401), rc::gen::inRange(-400, 401), rc::gen::arbitrary<std::uint64_t>());
}

// 1. tr F = (1/V) sum_p V_p C_p, C_p = contacts_of[p] (each contact puts
// (V_i + V_j) n n^T into F, and tr(n n^T) = |n|^2 = 1 up to rounding).
// Bound, with S = sum_c (V_i + V_j) = sum_p V_p C_p: per contact, |n|^2 is
// 1 within 7 u (n = l / |l|, |l| a rounded sqrt of a rounded sum of squares),
// V_i + V_j, n_a^2 and the product round (3 u); the diagonal sums add (N_c -
// 1) u S, the trace 2 u, the division by V u; the right side rounds V_p C_p
// (u), sums N terms ((N - 1) u S) and divides (u).  Altogether
//     |tr F - sum_p V_p C_p / V| <= (N_c + N + 15) u S / V.
// And exactly: contacts_of equals the brute-force count per particle, its
// sum is 2 N_c, and the snapshot's C equals 2 N_c / N computed from the
// brute-force list (the same two roundings, so bit for bit).
template <class T> void check_fabric_trace(const testing::SystemRecipe& recipe) {
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  const Simulation<M, T> sim(s, testing::paper_params<T>(), T(1) / 1000000000);  // never stepped: the observables of s
  const ContactSums<T> sums = contact_sums<M>(sim.system(), sim.cells(), sim.params());
  const Snapshot<T> snap = snapshot(sim);
  const auto pairs = all_contacts(s);
  RC_LOG() << precision_name<T>() << ", " << s.particles.size() << " spheres, " << pairs.size() << " contacts\n"
           << testing::as_scene_toml(s, paper_effects);
  std::vector<int> count(s.particles.size(), 0);
  for (auto [i, j] : pairs) ++count[i], ++count[j];
  RC_ASSERT(sums.contacts == pairs.size());
  RC_ASSERT(sums.contacts_of == count);
  RC_ASSERT(snap.contacts == pairs.size());
  RC_ASSERT(snap.coordination == 2 * T(pairs.size()) / T(s.particles.size()));
  T weighted = 0, S = 0;
  for (std::size_t p = 0; p < s.particles.size(); ++p) weighted += sphere_volume(s.particles.radius[p]) * T(count[p]);
  for (auto [i, j] : pairs) S += sphere_volume(s.particles.radius[i]) + sphere_volume(s.particles.radius[j]);
  const T V = s.box.volume();
  const double u = double(eps<T>()) / 2;
  const double bound = double(pairs.size() + s.particles.size() + 15) * u * double(S / V);
  const double difference = std::abs(double(sums.fabric.trace() - weighted / V));
  RC_LOG() << "tr F = " << double(sums.fabric.trace()) << ", sum V_p C_p / V = " << double(weighted / V)
           << ", difference " << difference << " (bound " << bound << "); snapshot F_v " << double(snap.fabric_v) << "\n";
  if (bound > 0) Measurements::record("fabric trace difference / bound, " + std::string(precision_name<T>()), difference / bound);
  RC_ASSERT(difference <= bound);
  RC_ASSERT(snap.fabric_v == sums.fabric.trace());
}
RC_GTEST_PROP(Fabric, TraceIsVolumeWeightedContactCountInDouble, ()) {
  check_fabric_trace<double>(*testing::system_recipes());
}
RC_GTEST_PROP(Fabric, TraceIsVolumeWeightedContactCountInDenseDouble, ()) {
  check_fabric_trace<double>(*dense_recipes(200));
}
RC_GTEST_PROP(Fabric, TraceIsVolumeWeightedContactCountInFloat128, ()) {
  check_fabric_trace<float128>(*testing::system_recipes(60));
}

// 2. Rattler removal leaves the 4-core of the contact graph: the largest set
// of particles in which each has >= 4 contacts with the others (unique: the
// union of two such sets is one).  Brute force: remove one particle with
// < 4 remaining contacts at a time, recounting from the pair list, until
// none is left; then check the result's defining property directly, and
// that remove_rattlers and the snapshot (C*, rattler fraction) agree with it
// exactly.  Integer counts: no tolerance.
template <class T> void check_rattlers(const testing::SystemRecipe& recipe) {
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  const Simulation<M, T> sim(s, testing::paper_params<T>(), T(1) / 1000000000);
  const NonRattlers engine = remove_rattlers<M>(sim.system(), sim.cells(), sim.params());
  const Snapshot<T> snap = snapshot(sim);
  const auto pairs = all_contacts(s);
  const std::size_t n = s.particles.size();
  std::vector<bool> kept(n, true);
  auto degree = [&](std::size_t p) {
    int d = 0;
    for (auto [i, j] : pairs) d += (i == p && kept[j]) || (j == p && kept[i]);
    return d;
  };
  for (bool removed = true; removed;) {
    removed = false;
    for (std::size_t p = 0; p < n && !removed; ++p)
      if (kept[p] && degree(p) < 4) kept[p] = false, removed = true;
  }
  std::size_t particles = 0, contacts = 0;
  for (std::size_t p = 0; p < n; ++p) particles += kept[p];
  for (auto [i, j] : pairs) contacts += kept[i] && kept[j];
  RC_LOG() << precision_name<T>() << ", " << n << " spheres, " << pairs.size() << " contacts; brute force keeps "
           << particles << " spheres, " << contacts << " contacts; remove_rattlers " << engine.particles << ", "
           << engine.contacts << "\n"
           << testing::as_scene_toml(s, paper_effects);
  Measurements::record("rattler test: fraction of spheres kept", double(particles) / double(n));
  Measurements::record("rattler test: partial 4-core (1) or empty/all (0)", particles > 0 && particles < n ? 1 : 0);
  for (std::size_t p = 0; p < n; ++p)
    if (kept[p]) RC_ASSERT(degree(p) >= 4);
  RC_ASSERT(engine.particles == particles);
  RC_ASSERT(engine.contacts == contacts);
  RC_ASSERT(snap.coordination_nonrattler == (particles ? 2 * T(contacts) / T(particles) : T(0)));
  RC_ASSERT(snap.rattler_fraction == (T(n) - T(particles)) / T(n));
}
RC_GTEST_PROP(Fabric, RattlerRemovalLeavesTheFourCoreInDouble, ()) { check_rattlers<double>(*dense_recipes(200)); }
RC_GTEST_PROP(Fabric, RattlerRemovalLeavesTheFourCoreInFloat128, ()) { check_rattlers<float128>(*dense_recipes(80)); }

}  // namespace test_fabric
}  // namespace veridem::physics
