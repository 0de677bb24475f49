// Shared pieces of the physics property tests: models, parameter setting,
// a jittered FCC packing built from integers, and round-off helpers.
//
// Why an FCC packing for the dynamics (tests/support/random_system.hpp
// places centres independently, so two centres can come arbitrarily close;
// then the transverse stiffness k delta / |l| of that pair is unbounded and
// no fixed dt resolves it): a face-centred cubic lattice of spheres with
// nearest-neighbour distance d = 2 mm, radii d/2 (1 + o + eta (2u - 1)),
// centres jittered by up to j d per component, random velocities.
//   * With small jitter and speed (persistent_fcc_recipes) every one of the 6N
//     nearest-neighbour contacts stays closed for the whole run and no other
//     pair touches (next neighbours sit at sqrt(2) d, far outside reach): the
//     force is then a smooth function of the positions, the setting in which
//     velocity Verlet's energy error is an O(dt^2) oscillation.  The tests
//     check that the contact count never changes, so the claim of smoothness
//     is verified, not assumed.  (A simple cubic lattice is no good here: it
//     has no shear rigidity, and the compressed springs' negative transverse
//     stiffness -k delta/|l| makes it buckle.  FCC is stable: C44 > 0 for
//     small overlaps, reference/lattice_elastic_constants.hpp.)
//   * With larger jitter and speed (colliding_fcc_recipes) contacts open and
//     close: a dense granular packing with collisions.
// Time scale: on each particle at most Z = 12 contacts act, each with a
// Hessian block k n n^T - (k delta/|l|)(I - n n^T) of norm <= k (delta < |l|),
// so by Gershgorin the largest angular frequency of the linearised system
// obeys omega_max^2 <= 2 Z k / m_min.  Steps are chosen per period
// 2 pi / omega_bound of that bound.
#pragma once

#include "support/packing.hpp"
#include "support/random_system.hpp"
#include "veridem/contact/effects/background_dissipation.hpp"
#include "veridem/contact/effects/linear_spring.hpp"
#include "veridem/contact/effects/normal_dashpot.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/contact/model.hpp"
#include "veridem/observables/snapshot.hpp"
#include "veridem/partition/all_pairs.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <rapidcheck.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace veridem::physics {

using Spring = SpringModel;
using SpringBackground = SpringBackgroundModel;
using SpringDashpot = SpringDashpotModel;
using SpringDashpotForceEnd = SpringDashpotForceEndModel;
using Paper = PaperModel;

// The paper's stiffness k = 1e8 kg/s^2; density 2000 kg/m^3 as everywhere.
template <class T> T stiffness() { return T(100000000); }
template <class T> T density() { return T(2000); }

// Parameters: veridem::make_params (contact/model_parameters.hpp).
template <class M, class T> typename M::template Params<T> params(const T& k, const T& gamma, const T& gamma_b) {
  return make_params<M>(k, gamma, gamma_b);
}

// The paper's effects as scene text, for counterexample logs (its
// parameters in T: testing::paper_params, support/packing.hpp).
inline constexpr const char* paper_effects =
    "linear_spring = { k = 1e8 }\nnormal_dashpot = { gamma = 1 }\nbackground_dissipation = { gamma_b = 0.1 }\n";

struct FccRecipe {
  std::array<int, 3> cells;  // conventional FCC cells per edge, 2 .. 3 (N = 4 nx ny nz)
  int overlap_permille;      // o: mean overlap / d
  int spread_permille;       // eta: radius spread / (d/2)
  int jitter_permille;       // j: centre jitter / d, per component
  int speed_permille;        // velocity components uniform in +-s omega0 max(o, j) d / 2
  std::uint64_t seed;
};

inline void showValue(const FccRecipe& r, std::ostream& os) {
  os << "FccRecipe{cells " << r.cells[0] << "x" << r.cells[1] << "x" << r.cells[2] << ", overlap "
     << r.overlap_permille << ", spread " << r.spread_permille << ", jitter " << r.jitter_permille << ", speed "
     << r.speed_permille << " permille, seed " << r.seed << "}";
}

// Persistent networks (see the header comment): overlap o = 1.0 .. 3.0 % of
// d, radius spread eta in {0, o/8}, jitter in {0, o/20}, speed 0.05 .. 0.2 of
// the overlap's own oscillation.  The initial overlaps are then at least
// o (1 - 2/8 - 2 sqrt(3)/20) > 0.4 o, and the motion changes them by a
// fraction of that.
inline rc::Gen<FccRecipe> persistent_fcc_recipes(int max_cells = 3) {
  return rc::gen::apply(
      [](int cx, int cy, int cz, int o, int eta_eighths, int j_twentieths, int s, std::uint64_t seed) {
        return FccRecipe{{cx, cy, cz}, o, o * eta_eighths / 8, o * j_twentieths / 20, s, seed};
      },
      rc::gen::inRange(2, max_cells + 1), rc::gen::inRange(2, max_cells + 1), rc::gen::inRange(2, max_cells + 1),
      rc::gen::inRange(10, 31), rc::gen::inRange(0, 2), rc::gen::inRange(0, 2), rc::gen::inRange(50, 201), rc::gen::arbitrary<std::uint64_t>());
}

// Colliding packings: overlap 0 .. 1 %, spread 0 .. 1 %, jitter 1 .. 5 %,
// speed 0.5 .. 2: contacts open and close all the time, but the total
// energy keeps every overlap below sqrt(2 E / k), a few % of d, so no two
// centres come close (the transverse stiffness stays below k).
inline rc::Gen<FccRecipe> colliding_fcc_recipes(int max_cells = 3) {
  return rc::gen::apply(
      [](int cx, int cy, int cz, int o, int eta, int j, int s, std::uint64_t seed) {
        return FccRecipe{{cx, cy, cz}, o, eta, j, s, seed};
      },
      rc::gen::inRange(2, max_cells + 1), rc::gen::inRange(2, max_cells + 1), rc::gen::inRange(2, max_cells + 1),
      rc::gen::inRange(0, 11),
      rc::gen::inRange(0, 11), rc::gen::inRange(10, 51), rc::gen::inRange(500, 2001),
      rc::gen::arbitrary<std::uint64_t>());
}

// Nearest-neighbour distance d = 2 mm (the paper's mean radius 1 mm).
template <class T> T fcc_spacing() { return T(2) / 1000; }

// omega0 of a pair of mean spheres (m_red = m/2) and the Gershgorin bound
// sqrt(2 Z k / m_min) with Z = 12 (see the header comment).
template <class T> T pair_omega(const T& k, const T& mass) {
  using std::sqrt;
  return sqrt(2 * k / mass);
}
template <class T> T omega_bound(const System<T>& s, const T& k) {
  using std::sqrt;
  const T m_min = *std::min_element(s.particles.mass.begin(), s.particles.mass.end());
  return sqrt(2 * 12 * k / m_min);
}

template <class T> System<T> build_fcc(const FccRecipe& r) {
  std::mt19937_64 random(r.seed);
  auto uniform = [&] { return T(static_cast<double>(random() >> 11) * 0x1.0p-53); };  // exact multiple of 2^-53
  const T d = fcc_spacing<T>();
  using std::sqrt;
  const T a = d * sqrt(T(2));  // conventional cell edge
  const T o = T(r.overlap_permille) / 1000, eta = T(r.spread_permille) / 1000, j = T(r.jitter_permille) / 1000;
  System<T> s;
  for (int k = 0; k < 3; ++k) s.box.reference_edges[k] = a * r.cells[k];
  const Vec3<T> L = s.box.edges();
  const T mean_mass = sphere_volume(d / 2) * density<T>();
  const T scale = o > j ? o : j;  // the larger of overlap and jitter sets the amplitude of the motion
  const T speed = T(r.speed_permille) / 1000 * pair_omega(stiffness<T>(), mean_mass) * scale * d / 2;
  static const int basis[4][3] = {{0, 0, 0}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};
  for (int z = 0; z < r.cells[2]; ++z)
    for (int y = 0; y < r.cells[1]; ++y)
      for (int x = 0; x < r.cells[0]; ++x)
        for (const auto& b : basis) {
          Vec3<T> p(a * (2 * x + b[0]) / 2, a * (2 * y + b[1]) / 2, a * (2 * z + b[2]) / 2);
          for (int k = 0; k < 3; ++k) p[k] += j * d * (2 * uniform() - 1);
          s.particles.position.push_back(wrap(p, L));
          s.particles.radius.push_back(d / 2 * (1 + o + eta * (2 * uniform() - 1)));
          s.particles.mass.push_back(sphere_volume(s.particles.radius.back()) * density<T>());
          Vec3<T> v;
          for (int k = 0; k < 3; ++k) v[k] = speed * (2 * uniform() - 1);
          s.particles.velocity.push_back(v);
        }
  return s;
}

// Exact (to 1e-50) sums of T values, for measuring round-off of T sums.
template <class T> Vec3<bin50> exact_sum(const std::vector<Vec3<T>>& v) {
  Vec3<bin50> total = Vec3<bin50>::Zero();
  for (const auto& x : v) total += convert<bin50>(x);
  return total;
}

template <class T> double max_abs(const Mat3<T>& m) { return double(m.cwiseAbs().maxCoeff()); }

// Measured numbers (observed orders, margins) for the report: the range of
// each named quantity over all cases run, printed when the program exits.
class Measurements {
 public:
  static void record(const std::string& name, double value) {
    auto& r = instance().ranges_[name];
    if (r.count++ == 0) r.low = r.high = value;
    r.low = std::min(r.low, value), r.high = std::max(r.high, value);
    r.sum += value;
  }
  ~Measurements() {
    for (const auto& [name, r] : ranges_)
      std::printf("[measured] %s: %.4g .. %.4g (mean %.4g) over %ld cases\n", name.c_str(), r.low, r.high,
                  r.sum / double(r.count), r.count);
  }

 private:
  struct Range {
    double low = 0, high = 0, sum = 0;
    long count = 0;
  };
  static Measurements& instance() {
    static Measurements m;
    return m;
  }
  std::map<std::string, Range> ranges_;
};

}  // namespace veridem::physics
