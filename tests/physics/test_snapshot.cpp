// Every field of a Snapshot (observables/snapshot.hpp: what the time series
// reports) against a brute-force recomputation written here from the
// definitions of docs/model.md, on random systems in a box that deforms
// (strain rate up to +-1e4 /s per axis, so the overlap rate carries the
// affine flow), with the paper's law, in double and float128.
//
// Independent routes: contacts by trying every pair (the all-pairs search);
// eq. (1) in its component form Q_dev = sqrt(3 J2),
// J2 = [(Q11-Q22)^2 + (Q22-Q33)^2 + (Q33-Q11)^2]/6 + Q12^2 + Q23^2 + Q13^2
// (the code uses sqrt(3/2 s:s)); rattlers by repeated removal here.
//
// Round-off (u = eps_T / 2): an overlap is within 4 u R of the exact one
// (R = r_i + r_j: a square root of a sum of three squares), an overlap rate
// within 8 u |dl/dt|; the dashpot's power, formed by the code as
// (f_n - f_elastic) delta', within 2 u (|f_n| + k delta) |delta'|; a sum of n terms within (n + 10) u of the sum of
// |terms|; both routes err, so each bound counts twice.  The invariants of
// a tensor move by at most sqrt(3/2) times its Frobenius error, and their own
// evaluation adds 16 u |Q|_F.
#include "physics/physics_support.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

namespace veridem::physics {
namespace test_snapshot {

template <class T> T component_deviatoric(const Mat3<T>& q) {
  using std::sqrt;
  const T d1 = q(0, 0) - q(1, 1), d2 = q(1, 1) - q(2, 2), d3 = q(2, 2) - q(0, 0);
  const T j2 = (d1 * d1 + d2 * d2 + d3 * d3) / 6 + q(0, 1) * q(0, 1) + q(1, 2) * q(1, 2) + q(0, 2) * q(0, 2);
  return sqrt(3 * j2);
}

template <class T> void check_snapshot(const testing::SystemRecipe& recipe, const std::array<int, 3>& rate_per_second) {
  using std::abs;
  using std::sqrt;
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  const T k = stiffness<T>(), gamma = T(1), gamma_b = T(1) / 10;
  Simulation<Paper, T> sim(s, params<Paper>(k, gamma, gamma_b), T(1) / 1000000000);
  const Vec3<T> rate{T(rate_per_second[0]), T(rate_per_second[1]), T(rate_per_second[2])};  // [1/s]
  sim.set_strain_rate(rate);
  const Snapshot<T> snap = snapshot(sim);

  const std::size_t n = s.particles.size();
  const Vec3<T> L = s.box.edges();
  const T V = L.x() * L.y() * L.z();
  Mat3<T> stress = Mat3<T>::Zero(), fabric = Mat3<T>::Zero();
  // *_abs: sums of |terms| (for the summation error); *_err: the absolute
  // errors carried in from each term's overlap and overlap rate.
  T elastic = 0, dissipation = 0, stress_abs = 0, stress_err = 0, fabric_abs = 0, elastic_err = 0;
  T dissipation_abs = 0, dissipation_err = 0;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  const double u = double(eps<T>()) / 2;
  for_each_overlapping_pair_all_pairs(s, [&](std::size_t i, std::size_t j, const Vec3<T>& l) {
    const T d = sqrt(l.squaredNorm());
    const T R = s.particles.radius[i] + s.particles.radius[j];
    const T overlap = R - d;
    const Vec3<T> normal = l / d;
    const Vec3<T> dl_dt = s.particles.velocity[j] - s.particles.velocity[i] + rate.cwiseProduct(l);  // docs/model.md: peculiar velocities + affine flow
    const T overlap_rate = -normal.dot(dl_dt);
    const T f = k * overlap + gamma * overlap_rate;
    const Mat3<T> nn = normal * normal.transpose();
    stress += f * d * nn;
    fabric += (sphere_volume(s.particles.radius[i]) + sphere_volume(s.particles.radius[j])) * nn;
    elastic += k * overlap * overlap / 2;
    dissipation += gamma * overlap_rate * overlap_rate;
    const T speed = sqrt(dl_dt.squaredNorm());
    stress_abs += abs(f) * d;
    stress_err += (k * 4 * T(u) * R + gamma * 8 * T(u) * speed) * d;
    fabric_abs += sphere_volume(s.particles.radius[i]) + sphere_volume(s.particles.radius[j]);
    elastic_err += k * abs(overlap) * 4 * T(u) * R;
    dissipation_abs += gamma * overlap_rate * overlap_rate;
    // The code forms the dashpot's power as (f_n - f_elastic) delta', a
    // difference of two rounded forces of size k delta: 2 u (|f| + k |delta|) |delta'|.
    dissipation_err += gamma * 2 * abs(overlap_rate) * 8 * T(u) * speed + 2 * T(u) * (abs(f) + k * abs(overlap)) * abs(overlap_rate);
    pairs.emplace_back(i, j);
  });
  stress /= V;
  fabric /= V;
  T kinetic = 0, solid = 0, diameter = 0;
  for (std::size_t i = 0; i < n; ++i) {
    kinetic += s.particles.mass[i] * s.particles.velocity[i].squaredNorm() / 2;
    dissipation += gamma_b * s.particles.velocity[i].squaredNorm();
    dissipation_abs += gamma_b * s.particles.velocity[i].squaredNorm();
    solid += sphere_volume(s.particles.radius[i]);
    diameter += 2 * s.particles.radius[i];
  }
  const std::size_t nc = pairs.size();
  const double sum_factor = 2 * (double(nc) + 10) * u;
  const double stress_bound = sum_factor * double(stress_abs / V) + 2 * double(stress_err / V);
  const double fabric_bound = sum_factor * double(fabric_abs / V);

  // Counts (exact).
  RC_ASSERT(snap.contacts == nc);
  RC_ASSERT(snap.coordination == 2 * T(nc) / T(n));
  std::vector<bool> alive(n, true);
  for (bool changed = true; changed;) {
    std::vector<int> count(n, 0);
    for (auto [i, j] : pairs)
      if (alive[i] && alive[j]) ++count[i], ++count[j];
    changed = false;
    for (std::size_t i = 0; i < n; ++i)
      if (alive[i] && count[i] < 4) alive[i] = false, changed = true;
  }
  std::size_t kept = 0, kept_contacts = 0;
  for (bool a : alive) kept += a;
  for (auto [i, j] : pairs) kept_contacts += alive[i] && alive[j];
  RC_CLASSIFY(kept > 0, "non-empty 4-core (C* > 0)");
  RC_ASSERT(snap.coordination_nonrattler == (kept ? 2 * T(kept_contacts) / T(kept) : T(0)));
  RC_ASSERT(snap.rattler_fraction == (T(n) - T(kept)) / T(n));

  // Box and strain.
  RC_ASSERT(snap.time == s.time);
  RC_ASSERT(snap.strain == s.box.strain);
  RC_ASSERT(snap.edges == L);
  RC_ASSERT(double(abs(snap.volume_fraction - solid / V)) <= 2 * (double(n) + 10) * u * double(solid / V));
  const T strain_sum = s.box.strain.cwiseAbs().sum();
  RC_ASSERT(double(abs(snap.strain_v - s.box.strain.sum() / 3)) <= 8 * u * double(strain_sum));
  RC_ASSERT(double(abs(snap.strain_dev - component_deviatoric<T>(s.box.strain.asDiagonal()))) <= 32 * u * double(strain_sum));

  // Tensors and their invariants.
  RC_LOG() << precision_name<T>() << ": " << n << " spheres, " << nc << " contacts; |d sigma| "
           << double((snap.stress - stress).cwiseAbs().maxCoeff()) << " (bound " << stress_bound << ")\n";
  RC_ASSERT(double((snap.stress - stress).cwiseAbs().maxCoeff()) <= stress_bound);
  RC_ASSERT(double((snap.fabric - fabric).cwiseAbs().maxCoeff()) <= fabric_bound);
  auto check_invariants = [&](const Mat3<T>& exact, double bound, const T& iso, const T& dev, const T& signed_dev,
                              const T& iso_expected) {
    const double scale = 3 * bound + 16 * u * double(sqrt(exact.squaredNorm()));
    RC_ASSERT(double(abs(iso - iso_expected)) <= scale);
    RC_ASSERT(double(abs(dev - component_deviatoric(exact))) <= 1.3 * scale);
    RC_ASSERT(double(abs(signed_dev - sqrt(T(3)) / 2 * (exact(0, 0) - exact(2, 2)))) <= scale);
  };
  check_invariants(stress, stress_bound, snap.pressure, snap.stress_dev, snap.stress_dev_signed, stress.trace() / 3);
  check_invariants(fabric, fabric_bound, snap.fabric_v, snap.fabric_dev, snap.fabric_dev_signed, fabric.trace());

  // Energies, dissipation, inertial number (rho = 2000, the generator's).
  RC_ASSERT(double(abs(snap.kinetic_energy - kinetic)) <= 2 * (double(n) + 10) * u * double(kinetic));
  RC_ASSERT(double(abs(snap.elastic_energy - elastic)) <= sum_factor * double(elastic) + 2 * double(elastic_err));
  RC_ASSERT(double(abs(snap.dissipation_rate - dissipation)) <=
            2 * (double(nc + n) + 10) * u * double(dissipation_abs) + 2 * double(dissipation_err));
  const T pressure = stress.trace() / 3;
  if (pressure > 0) {
    const T inertial = rate.cwiseAbs().maxCoeff() * (diameter / T(n)) * sqrt(T(2000) / pressure);
    const double relative = 0.5 * 3 * stress_bound / double(pressure) + 2 * (double(n) + 16) * u;
    RC_ASSERT(double(abs(snap.inertial_number - inertial)) <= relative * double(inertial));
  } else {
    RC_ASSERT(snap.inertial_number == std::numeric_limits<T>::infinity());
  }
}

rc::Gen<std::array<int, 3>> rates() { return rc::gen::container<std::array<int, 3>>(rc::gen::inRange(-10000, 10001)); }

RC_GTEST_PROP(Snapshot, EveryFieldEqualsTheBruteForceDefinitionInDouble, ()) {
  check_snapshot<double>(*testing::system_recipes(), *rates());
}
RC_GTEST_PROP(Snapshot, EveryFieldEqualsTheBruteForceDefinitionInFloat128, ()) {
  check_snapshot<float128>(*testing::system_recipes(60), *rates());
}

}  // namespace test_snapshot
}  // namespace veridem::physics
