// The stress tensor and the forces: symmetry, the per-particle (Love-Weber)
// form, Newton's third law, momentum conservation, and sigma as the strain
// derivative of the elastic energy.
//
// Systems: tests/support/random_system.hpp (random centres in strained
// periodic boxes of 1 to 6 cells per edge, any overlaps), the paper's
// parameters k = 1e8 kg/s^2, gamma = 1 kg/s, gamma_b = 0.1 kg/s.
// Round-off notation: u = eps / 2 is the unit round-off of T; a recursive sum
// of n terms is off by at most (n - 1) u sum |terms| (the gamma_{n-1} bound
// of recursive summation, Higham, Accuracy and Stability of Numerical
// Algorithms, section 4.2; first order in u is enough at these n).
#include "physics/physics_support.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

namespace veridem::physics {
namespace test_stress {


template <class M, class T> typename M::template Params<T> paper_params() {
  return params<M>(stiffness<T>(), T(1), T(1) / 10);
}

// Contact-list summaries from the engine's own contact loop.
template <class T> struct ContactScale {
  T force_times_length = 0;  // sum_c |f_c| |l_c|
  Vec3<T> force_abs = Vec3<T>::Zero();  // sum_c |f_c,a| per component
  int max_contacts = 0;      // Z_max
};
template <class M, class T> ContactScale<T> contact_scale(const System<T>& s, const CellList<T>& cells,
                                                          const typename M::template Params<T>& p) {
  using std::abs;
  ContactScale<T> out;
  std::vector<int> z(s.particles.size(), 0);
  for_each_contact<M>(s, cells, p, [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g, const T& f_n) {
    out.force_times_length += abs(f_n) * g.distance;
    out.force_abs += (f_n * g.normal).cwiseAbs();
    out.max_contacts = std::max({out.max_contacts, ++z[i], ++z[j]});
  });
  return out;
}

template <class T> CellList<T> cells_of(const System<T>& s) {
  CellList<T> cells;
  cells.build(s, s.particles.largest_radius());
  return cells;
}

// 1. sigma and F are symmetric bit for bit: each contact adds c * (n n^T)
// with (n n^T)_ab = n_a n_b = n_b n_a (IEEE multiplication commutes), the
// scalar c multiplies both entries identically, and the sums and the final
// division by V see identical operands in the same order.
template <class T> void check_exactly_symmetric(const testing::SystemRecipe& recipe) {
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  const auto p = paper_params<Paper, T>();
  const ContactSums<T> sums = contact_sums<Paper>(s, cells_of(s), p);
  RC_LOG() << precision_name<T>() << ", " << sums.contacts << " contacts\n" << testing::as_scene_toml(s, paper_effects);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < a; ++b) {
      RC_ASSERT(sums.stress(a, b) == sums.stress(b, a));
      RC_ASSERT(sums.fabric(a, b) == sums.fabric(b, a));
    }
}
RC_GTEST_PROP(Stress, IsExactlySymmetricInDouble, ()) { check_exactly_symmetric<double>(*testing::system_recipes()); }
RC_GTEST_PROP(Stress, IsExactlySymmetricInFloat128, ()) {
  check_exactly_symmetric<float128>(*testing::system_recipes(60));
}

// 2. The contact sum equals the per-particle sum
//     sigma' = (1/V) sum_p sum_{c in p} l^{pc} (x) f^{pc},
// l^{pc} from the centre of p to the contact point (the branch split in
// proportion to the radii: l^{ic} = r_i/(r_i + r_j) l, l^{jc} = -r_j/(r_i +
// r_j) l), f^{pc} the force p exerts on its partner (+f_n n from i, -f_n n
// from j): the two halves add to f_n |l| n (x) n for any split point.
// sigma' is built independently: contacts from the all-pairs search, forces
// from the law, accumulated per particle, then summed over particles.
// Bound, per component: each term differs between the two forms by a few
// roundings of |f| |l| (the split, the product, n = l / |l| with |l| a
// rounded sqrt: <= 20 u |f_c| |l_c| together); the sums add (N_c - 1) u
// (engine) + (Z_max - 1) u + (N - 1) u (per particle, then over particles)
// times sum_c |f_c| |l_c|.  So
//     |sigma' - sigma|_ab <= (N_c + Z_max + N + 20) u sum_c |f_c||l_c| / V.
template <class M, class T> Mat3<T> per_particle_stress(const System<T>& s, const typename M::template Params<T>& p) {
  using Law = typename M::contact_law;
  const auto& x = s.particles;
  std::vector<Mat3<T>> per_particle(x.size(), Mat3<T>::Zero());
  for_each_overlapping_pair_all_pairs(s, [&](std::size_t i, std::size_t j, const Vec3<T>& l) {
    const T radius_sum = x.radius[i] + x.radius[j];
    PairGeometry<T> g = pair_geometry(l, radius_sum);
    if constexpr (Law::reads_overlap_rate)
      g.overlap_rate = overlap_rate(g, l, x.velocity[i], x.velocity[j], s.box.strain_rate);
    const Vec3<T> f_from_i = Law::normal_force(g, p.contact) * g.normal;  // force i exerts on j
    const Vec3<T> l_i = (x.radius[i] / radius_sum) * l, l_j = -(x.radius[j] / radius_sum) * l;
    per_particle[i] += l_i * f_from_i.transpose();
    per_particle[j] += l_j * (-f_from_i).transpose();
  });
  Mat3<T> total = Mat3<T>::Zero();
  for (const Mat3<T>& m : per_particle) total += m;
  return total / s.box.volume();
}

template <class T> void check_per_particle_form(const testing::SystemRecipe& recipe) {
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  const auto p = paper_params<Paper, T>();
  const CellList<T> cells = cells_of(s);
  const ContactSums<T> sums = contact_sums<Paper>(s, cells, p);
  const ContactScale<T> scale = contact_scale<Paper>(s, cells, p);
  const Mat3<T> other = per_particle_stress<Paper>(s, p);
  const double u = double(eps<T>()) / 2;
  const double bound = double(sums.contacts + scale.max_contacts + s.particles.size() + 20) * u *
                       double(scale.force_times_length / s.box.volume());
  const double difference = max_abs(Mat3<T>(other - sums.stress));
  RC_LOG() << precision_name<T>() << ", " << sums.contacts << " contacts: max |sigma' - sigma| = " << difference
           << " Pa, bound " << bound << " Pa, |sigma| = " << max_abs(sums.stress) << " Pa\n"
           << testing::as_scene_toml(s, paper_effects);
  if (sums.contacts) Measurements::record("per-particle stress difference / bound", difference / bound);
  RC_ASSERT(difference <= bound);
}
RC_GTEST_PROP(Stress, EqualsPerParticleBranchSumInDouble, ()) {
  check_per_particle_form<double>(*testing::system_recipes());
}
RC_GTEST_PROP(Stress, EqualsPerParticleBranchSumInFloat128, ()) {
  check_per_particle_form<float128>(*testing::system_recipes(60));
}

// 3. Newton's third law: compute_forces adds the same rounded vector f to j
// and subtracts it from i, so the exact sum of the computed per-particle
// forces is the sum of the per-particle accumulation errors alone.  Particle
// p's force is a recursive sum of Z_p terms: error <= (Z_p - 1) u sum_{c in
// p} |f_c,a|; every contact enters two particles, so
//     |sum_p F_p,a| <= 2 (Z_max - 1) u sum_c |f_c,a|       (exact sum, bin50)
// and a sum in T adds (N - 1) u sum_p |F_p,a|.  (With Z_max ~ 10 this is
// ~ 10 eps sum_c |f_c|, below the N_c eps max|f| of a cruder count.)  The
// model has the dashpot (velocity dependent, still pairwise) but no
// background force, which is not pairwise.
template <class T> void check_forces_sum_to_zero(const testing::SystemRecipe& recipe) {
  using M = SpringDashpot;
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  const auto p = paper_params<M, T>();
  const CellList<T> cells = cells_of(s);
  std::vector<Vec3<T>> force;
  compute_forces<M>(s, cells, p, force);
  const ContactScale<T> scale = contact_scale<M>(s, cells, p);
  const Vec3<bin50> exact = exact_sum(force);
  Vec3<T> in_t = Vec3<T>::Zero(), magnitude = Vec3<T>::Zero();
  for (const auto& f : force) in_t += f, magnitude += f.cwiseAbs();
  const double u = double(eps<T>()) / 2;
  RC_LOG() << precision_name<T>() << ", Z_max = " << scale.max_contacts << "\n" << testing::as_scene_toml(s, paper_effects);
  for (int a = 0; a < 3; ++a) {
    const double bound = 2 * std::max(scale.max_contacts - 1, 0) * u * double(scale.force_abs[a]);
    const double bound_in_t = bound + double(s.particles.size() - 1) * u * double(magnitude[a]);
    RC_LOG() << "axis " << a << ": exact sum " << double(exact[a]) << " N (bound " << bound << "), sum in T "
             << double(in_t[a]) << " N (bound " << bound_in_t << ")\n";
    if (bound > 0) Measurements::record("force sum / bound", double(abs(exact[a])) / bound);
    RC_ASSERT(double(abs(exact[a])) <= bound);
    RC_ASSERT(std::abs(double(in_t[a])) <= bound_in_t);
  }
}
RC_GTEST_PROP(Stress, ForcesSumToZeroInDouble, ()) { check_forces_sum_to_zero<double>(*testing::system_recipes()); }
RC_GTEST_PROP(Stress, ForcesSumToZeroInFloat128, ()) {
  check_forces_sum_to_zero<float128>(*testing::system_recipes(60));
}

// 4. Total momentum sum_p m_p v_p (computed in bin50 from the T state) is
// conserved by a run with spring and dashpot (no background force), here
// also under a random expansion rate of the box (the affine flow moves
// positions, not peculiar velocities).  Each half kick v' = fl(v + fl(fl(h/2
// F) / m)) errs by <= u |v'| + 2 u |h F / 2m| per component, so the momentum
// changes per kick by (h/2) sum_p F_p (the exact sum of the computed forces,
// test 3) plus at most sum_p (u m_p |v'_p,a| + u h |F_p,a|).  The bound adds
// these over the run, using |v_half| <= |v| + (h/2)|F|/m for the unseen
// half-step velocity, and the force sums exactly; eps instead of u in it
// covers the neglected O(u^2) terms with a factor 2 to spare.
template <class T> void check_momentum(const testing::SystemRecipe& recipe, const std::array<int, 3>& rate_permille) {
  using std::abs;
  using M = SpringDashpot;
  System<T> s0 = testing::build_system<T>(recipe);
  testing::classify_contacts(s0);
  const auto p = paper_params<M, T>();
  using std::sqrt;
  const T m_min = *std::min_element(s0.particles.mass.begin(), s0.particles.mass.end());
  const T h = pi<T>() / sqrt(stiffness<T>() / (m_min / 2)) / 50;  // t_c / 50 of the lightest pair, undamped
  const int steps = 200;
  // Expansion only (a 1-cell box must stay above 4 r_max): 0 .. 2 % strain per axis over the run.
  Vec3<T> rate;
  for (int k = 0; k < 3; ++k) rate[k] = T(rate_permille[k]) / 1000 / (steps * h);
  Simulation<M, T> sim(s0, p, h);
  sim.set_strain_rate(rate);
  auto momentum = [&] {
    Vec3<bin50> total = Vec3<bin50>::Zero();
    const auto& q = sim.system().particles;
    for (std::size_t i = 0; i < q.size(); ++i) total += bin50(q.mass[i]) * convert<bin50>(q.velocity[i]);
    return total;
  };
  const Vec3<bin50> start = momentum();
  Vec3<bin50> expected = Vec3<bin50>::Zero();  // (h/2) sum of the exact force sums, over every kick
  Vec3<double> bound = Vec3<double>::Zero();
  const double e = double(eps<T>());
  auto kick_bound = [&](const std::vector<Vec3<T>>& force, bool before) {
    const auto& q = sim.system().particles;
    expected += bin50(h / 2) * exact_sum(force);
    for (std::size_t i = 0; i < q.size(); ++i)
      for (int a = 0; a < 3; ++a) {
        const double kick = double(h / 2 * abs(force[i][a]) / q.mass[i]);
        const double v_after = std::abs(double(q.velocity[i][a])) + (before ? 2 * kick : 0.0);  // >= |v'|
        bound[a] += e * (double(q.mass[i]) * v_after + double(h) * double(abs(force[i][a])));
      }
  };
  for (int n = 0; n < steps; ++n) {
    kick_bound(sim.forces(), true);  // first half kick: forces and velocities before the step
    sim.step();
    kick_bound(sim.forces(), false);  // second half kick: new forces, v' = the new velocities
  }
  const Vec3<bin50> change = momentum() - start;
  RC_LOG() << precision_name<T>() << ", h = " << double(h) << " s, " << steps << " steps\n"
           << testing::as_scene_toml(s0, paper_effects);
  for (int a = 0; a < 3; ++a) {
    const double deviation = double(abs(change[a] - expected[a]));
    RC_LOG() << "axis " << a << ": momentum change " << double(change[a]) << " kg m/s, force-sum part "
             << double(expected[a]) << ", deviation " << deviation << ", bound " << bound[a] << "\n";
    if (bound[a] > 0) Measurements::record("momentum deviation / bound, " + std::string(precision_name<T>()), deviation / bound[a]);
    RC_ASSERT(deviation <= bound[a]);
    // And the force sums themselves are round-off (test 3): the total change is tiny against sum m |v|.
  }
}
RC_GTEST_PROP(Stress, MomentumIsConservedInDouble, ()) {
  check_momentum<double>(*testing::system_recipes(60), *rc::gen::container<std::array<int, 3>>(rc::gen::inRange(0, 21)));
}
RC_GTEST_PROP(Stress, MomentumIsConservedInLongDouble, ()) {
  check_momentum<long double>(*testing::system_recipes(30),
                              *rc::gen::container<std::array<int, 3>>(rc::gen::inRange(0, 21)));
}

// 5. sigma is the strain derivative of the elastic energy.  For the spring
// law E_el = sum_c k delta_c^2 / 2, and a diagonal affine strain eps_d
// (box and positions, Simulation::apply_strain) stretches l_d by e^{eps_d}:
// d|l|/d eps_d = l_d^2 / |l|, so dE/d eps_d = -sum_c k delta_c l_d^2/|l| =
// -V sigma_dd.  Checked by central differences in bin50 (u ~ 1e-50):
//     D = (E(+h) - E(-h)) / (2h) = dE/d eps + E''' h^2 / 6 + round-off.
// Truncation: with rho = |l|, rho' = l_d^2/rho <= rho, |rho''| <= 2 rho,
// |rho'''| <= 13 rho, so |E'''| <= sum_c k (3 |rho' rho''| + |delta rho'''|)
// <= sum_c k (6 rho^2 + 13 |delta| rho).  Round-off: every position is
// scaled and wrapped, so each l_d is off by <= 4 u L_max, delta by <= 7 u
// L_max, and E(+-h) by <= 7 u L_max sum_c f_c + N_c u E; D carries that /h.
// h = min(1e-12, s / 4), s = min over pairs of |r_i + r_j - rho| / rho, so no
// contact opens or closes within +-h (rho changes by a factor e^{+-h}); the
// test checks the contact count anyway.  With h = 1e-12 the tolerance is
// ~1e-24 relative: sigma is tested to ~20 digits, and the sign convention
// (compression positive, sigma_dd = -(1/V) dE/d eps_dd) with it.
RC_GTEST_PROP(Stress, IsStrainDerivativeOfElasticEnergyInBin50, ()) {
  using T = bin50;
  using M = Spring;
  using std::abs;
  const testing::SystemRecipe recipe = *testing::system_recipes(40);
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  const auto p = params<M>(stiffness<T>(), T(0), T(0));
  // The smallest relative distance of any pair from touching.
  T margin = 1;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    for (std::size_t j = i + 1; j < s.particles.size(); ++j) {
      using std::sqrt;
      const T rho = sqrt(minimum_image(s.particles.position[i], s.particles.position[j], s.box.edges()).squaredNorm());
      margin = std::min(margin, T(abs(s.particles.radius[i] + s.particles.radius[j] - rho) / rho));
    }
  const T h = std::min(T(1) / 1000000000000, T(margin / 4));
  const Simulation<M, T> base(s, p, T(1));
  const ContactSums<T> sums = contact_sums<M>(base.system(), base.cells(), p);
  // Scales for the bounds.
  T third = 0, force_sum = 0;
  for_each_contact<M>(base.system(), base.cells(), p, [&](std::size_t, std::size_t, const Vec3<T>&, const PairGeometry<T>& g, const T& f_n) {
    third += stiffness<T>() * (6 * g.distance * g.distance + 13 * abs(g.overlap) * g.distance);
    force_sum += abs(f_n);
  });
  const Vec3<T> L = s.box.edges();
  const T l_max = std::max({L.x(), L.y(), L.z()});
  const T u = eps<T>() / 2;
  const T truncation = h * h / 6 * third;
  const T round_off = (7 * u * l_max * force_sum + T(sums.contacts) * u * sums.elastic_energy) / h;
  const T tolerance = truncation + round_off;
  RC_LOG() << sums.contacts << " contacts, h = " << double(h) << ", tolerance " << double(tolerance) << " J\n"
           << testing::as_scene_toml(s, "linear_spring = { k = 1e8 }\n");
  for (int d = 0; d < 3; ++d) {
    auto energy_at = [&](const T& strain) {
      Simulation<M, T> sim = base;
      Vec3<T> e = Vec3<T>::Zero();
      e[d] = strain;
      sim.apply_strain(e);
      const ContactSums<T> c = contact_sums<M>(sim.system(), sim.cells(), p);
      RC_ASSERT(c.contacts == sums.contacts);
      return c.elastic_energy;
    };
    const T derivative = (energy_at(h) - energy_at(-h)) / (2 * h);
    const T expected = -s.box.volume() * sums.stress(d, d);
    RC_LOG() << "axis " << d << ": dE/d eps = " << double(derivative) << " J, -V sigma_dd = " << double(expected)
             << " J, difference " << double(abs(derivative - expected)) << "\n";
    if (tolerance > 0) {
      Measurements::record("strain derivative difference / tolerance", double(abs(derivative - expected) / tolerance));
      Measurements::record("strain derivative: round-off part of tolerance", double(round_off / tolerance));
      Measurements::record("strain derivative: relative difference", double(abs(derivative - expected) / (abs(expected) + 1e-300)));
    }
    RC_ASSERT(abs(derivative - expected) <= tolerance);
  }
}

}  // namespace test_stress
}  // namespace veridem::physics
