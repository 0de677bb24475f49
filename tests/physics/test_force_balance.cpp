// The two equilibrium numbers of observables/force_balance.hpp (the relax
// stages' and the probes' criterion, docs/model.md "Relaxation") against a
// brute-force recomputation from their definitions:
//   r_F = sqrt(<|F_i|^2>_i) / <f_c>_c,   F_i = sum_j k delta_ij n_ij (all pairs)
//   r_K = E_kin / E_el,                  E_el = sum_c k delta^2 / 2
// on random systems (tests/support/random_system.hpp, at least one contact
// guaranteed), spring-only law, in double and float128.
//
// Round-off bound: an overlap delta = r_i + r_j - |l| carries an absolute
// error of at most 4 u R (R = r_i + r_j; |l| is a rounded square root of a
// rounded sum of three squares, each within u of itself), so each contact
// force f = k delta is within k (4 u R) + u f, its components within that
// plus 3 u f.  The net force on i sums Z_i of them: per component within
// (Z_i + 4) u S_i + 4 u k R_max Z_i, S_i = sum_{c in i} f_c; the code and the
// brute force each make such an error, so twice that.  Then
//   |Delta sqrt(<|F|^2>)| <= sqrt(<|Delta F|^2>) <= sqrt(3) max_i |Delta F_i|_inf,
//   |Delta <f_c>| <= (N_c + 2) u <f_c> + 4 u k R_max (both routes),
// and r_F = a/b moves by at most |Delta a|/b + r_F |Delta b|/b.
#include "physics/physics_support.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "veridem/observables/force_balance.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <cmath>

namespace veridem::physics {
namespace test_force_balance {

template <class T> void check_force_balance(const testing::SystemRecipe& recipe) {
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  const T k = stiffness<T>();
  const Simulation<Spring, T> sim(s, params<Spring>(k, T(0), T(0)), T(1) / 1000000000);  // never stepped
  const ForceBalance<T> measured = force_balance(sim);

  const std::size_t n = s.particles.size();
  std::vector<Vec3<T>> net(n, Vec3<T>::Zero());
  std::vector<T> load(n, T(0));
  T force_sum = 0, elastic = 0, kinetic = 0;
  const T r_max = s.particles.largest_radius();
  std::size_t contacts = 0;
  for_each_overlapping_pair_all_pairs(s, [&](std::size_t i, std::size_t j, const Vec3<T>& l) {
    using std::sqrt;
    const T distance = sqrt(l.squaredNorm());
    const T overlap = s.particles.radius[i] + s.particles.radius[j] - distance;
    const T f = k * overlap;
    net[j] += f * l / distance;
    net[i] -= f * l / distance;
    load[i] += f, load[j] += f;
    force_sum += f;
    elastic += f * overlap / 2;
    ++contacts;
  });
  for (std::size_t i = 0; i < n; ++i) kinetic += s.particles.mass[i] * s.particles.velocity[i].squaredNorm() / 2;
  RC_ASSERT(measured.contacts == contacts);
  RC_ASSERT(contacts > 0u);  // the generator guarantees one

  T net_squares = 0;
  for (const auto& F : net) net_squares += F.squaredNorm();
  const double u = double(eps<T>()) / 2;
  const double delta_error = 4 * u * double(k * 2 * r_max);
  double component_error = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int z = testing::contacts_of(s, i);
    component_error = std::max(component_error, 2 * ((z + 4) * u * double(load[i]) + z * delta_error));
  }
  using std::abs;
  using std::sqrt;
  const T r_F_exact = sqrt(net_squares / T(n)) / (force_sum / T(contacts));  // in T: the comparison needs T's resolution
  const double b = double(force_sum) / double(contacts), r_F = double(r_F_exact);
  const double b_error = 2 * ((double(contacts) + 2) * u * b + delta_error);
  const double bound = std::sqrt(3.0) * component_error / b + r_F * b_error / b + 4 * u * r_F;
  RC_LOG() << precision_name<T>() << ": " << n << " spheres, " << contacts << " contacts; r_F " << double(measured.unbalanced_force)
           << " brute force " << r_F << " (bound " << bound << ")\n";
  RC_ASSERT(double(abs(measured.unbalanced_force - r_F_exact)) <= bound);

  // r_K: E_el as a sum of N_c terms, each within k delta (4 u R) + 3 u of itself.
  const double e_el = double(elastic);
  const double e_el_error = 2 * ((double(contacts) + 4) * u * e_el + double(force_sum) * 4 * u * 2 * double(r_max));
  const T r_K = kinetic / elastic;
  RC_ASSERT(double(abs(measured.kinetic_ratio - r_K)) <= double(r_K) * (e_el_error / e_el + double(n + 8) * u * 2));
}

RC_GTEST_PROP(ForceBalance, EqualsTheBruteForceDefinitionInDouble, ()) {
  check_force_balance<double>(*testing::system_recipes());
}
RC_GTEST_PROP(ForceBalance, EqualsTheBruteForceDefinitionInFloat128, ()) {
  check_force_balance<float128>(*testing::system_recipes(60));
}

}  // namespace test_force_balance
}  // namespace veridem::physics
