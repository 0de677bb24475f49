// The force loop visits the pairs cell by cell but sums each particle's
// contact forces in the order of the plain loop over for_each_contact,
//   force[i] -= f_n n;  force[j] += f_n n,
// so its forces are that loop's bit for bit (partition/cell_list.hpp,
// sum_pair_vectors).  Checked in every precision on random packings whose
// particles are in random order in memory (as a generated packing's are),
// in strained boxes of 1 to 6 cells per edge, with the paper's law.
#include "physics/physics_support.hpp"
#include "veridem/contact/forces.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>

namespace veridem {
namespace test_force_sum {

// The forces of the plain loop, the order the all-pairs search visits.
template <class M, class T>
std::vector<Vec3<T>> plain_loop_forces(const System<T>& s, const CellList<T>& cells, const typename M::template Params<T>& p) {
  std::vector<Vec3<T>> force(s.particles.size(), Vec3<T>::Zero());
  for_each_contact<M>(s, cells, p, [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>& g, const T& f_n) {
    const Vec3<T> f = f_n * g.normal;
    force[i] -= f;
    force[j] += f;
  });
  for (std::size_t i = 0; i < s.particles.size(); ++i) M::add_body_forces(force[i], s.particles.velocity[i], p);
  return force;
}

// Equal bit for bit: the same value and the same sign of zero.  (A byte
// comparison would also read long double's padding.)
template <class T> bool identical(const T& a, const T& b) {
  using std::signbit;
  return a == b && signbit(a) == signbit(b);
}

template <class T> void check_identical_forces(const testing::SystemRecipe& recipe) {
  using M = PaperModel;
  const System<T> s = testing::build_system<T>(recipe);
  testing::classify_contacts(s);
  const auto p = make_params<M>(T(100000000), T(1), T(1) / 10);
  CellList<T> cells;
  cells.build(s, *std::max_element(s.particles.radius.begin(), s.particles.radius.end()));
  std::vector<Vec3<T>> force;
  compute_forces<M>(s, cells, p, force);
  const std::vector<Vec3<T>> expected = plain_loop_forces<M>(s, cells, p);
  RC_LOG() << precision_name<T>() << "\n" << testing::as_scene_toml(s, physics::paper_effects);
  RC_ASSERT(force.size() == expected.size());
  for (std::size_t i = 0; i < force.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!identical(force[i][k], expected[i][k])) {
        RC_LOG() << "particle " << i << ", axis " << k << ": " << to_decimal(force[i][k]) << " N, plain loop "
                 << to_decimal(expected[i][k]) << " N\n";
        RC_FAIL("a force differs from the plain loop's");
      }
}

RC_GTEST_PROP(ForceSum, EqualsThePlainLoopBitForBitInFloat, ()) {
  check_identical_forces<float>(*testing::system_recipes());
}
RC_GTEST_PROP(ForceSum, EqualsThePlainLoopBitForBitInDouble, ()) {
  check_identical_forces<double>(*testing::system_recipes());
}
RC_GTEST_PROP(ForceSum, EqualsThePlainLoopBitForBitInLongDouble, ()) {
  check_identical_forces<long double>(*testing::system_recipes());
}
RC_GTEST_PROP(ForceSum, EqualsThePlainLoopBitForBitInFloat128, ()) {
  check_identical_forces<float128>(*testing::system_recipes(60));
}
RC_GTEST_PROP(ForceSum, EqualsThePlainLoopBitForBitInBin50, ()) {
  check_identical_forces<bin50>(*testing::system_recipes(30));
}

}  // namespace test_force_sum
}  // namespace veridem
