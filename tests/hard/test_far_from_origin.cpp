// Coordinates far from the origin.  veridem's box is always [0, L) and every
// step wraps the positions into it (integrate/velocity_verlet.hpp), so an
// input offset by D (here 1e6 radii, |D| ~ 1e3 m against L ~ 1e-2 m) is
// folded back at the first step: what survives of the offset is one loss
// of the round-off of |D|, never a persistent eps |x| with x ~ D.
//
// Asserted, on a persistent FCC network (every contact stays closed, so the
// dynamics is a stable linear-ish system that does not amplify errors):
//   * after 1000 steps the contact set of the offset run equals the centred
//     run's, and every position equals the centred one translated by D
//     (modulo L, evaluated in bin50) to at most 20 u |D|, u = eps / 2:
//     fl(x + D) (u |D|), the first drift x + dt v at that magnitude (u |D|),
//     the wrap's n L (u |D|; the final subtraction is exact by Sterbenz) and
//     the first force, from differences of offset positions (2 u |D| per
//     branch vector, through k dt^2 / m < 0.1 into the positions): <= 4 u |D|
//     per component, times 5 for the oscillation of the error in the
//     network's modes (energy-norm conservation bounds it; measured below);
//   * the difference is not smaller than u L either: the loss is the offset's
//     round-off, and it is the only loss (measured: printed).
// In float u |D| = 6e-5 m is 3 % of a diameter, larger than the network's
// overlaps: a float run must not be offset (docs/hard-cases.md).
#include "hard/hard_support.hpp"
#include "physics/physics_support.hpp"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

namespace veridem {
namespace test_far_from_origin {

template <class T> std::set<std::pair<std::size_t, std::size_t>> contact_set(const Simulation<hard::Spring, T>& sim) {
  std::set<std::pair<std::size_t, std::size_t>> out;
  for_each_contact<hard::Spring>(sim.system(), sim.cells(), sim.params(),
                                 [&](std::size_t i, std::size_t j, const Vec3<T>&, const PairGeometry<T>&, const T&) {
                                   out.insert({i, j});
                                 });
  return out;
}

template <class T> void offset_equals_centred() {
  const System<T> centred = physics::build_fcc<T>(physics::FccRecipe{{2, 2, 2}, 20, 2, 1, 100, 5});
  const T radius = physics::fcc_spacing<T>() / 2;
  const Vec3<T> D = T(1000000) * radius * Vec3<T>(T(1), T(13) / 11, T(17) / 7);  // not a multiple of L
  System<T> offset = centred;
  for (auto& x : offset.particles.position) x += D;
  const auto p = make_params<hard::Spring>(hard::stiffness<T>(), T(0), T(0));
  const T dt = 2 * pi<T>() / physics::omega_bound(centred, hard::stiffness<T>()) / 20;
  Simulation<hard::Spring, T> a(centred, p, dt), b(offset, p, dt);
  for (int n = 0; n < 1000; ++n) a.step(), b.step();
  ASSERT_EQ(contact_set(a), contact_set(b));
  ASSERT_EQ(contact_set(a).size(), 6 * centred.particles.size()) << "the network must persist";
  const Vec3<T> L = centred.box.edges();
  double largest = 0;
  for (std::size_t i = 0; i < centred.particles.size(); ++i) {
    const Vec3<T>& xb = b.system().particles.position[i];
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(xb[k] >= 0 && xb[k] < L[k]) << "wrapped into [0, L)";
    for (int k = 0; k < 3; ++k) {  // xb - (xa + D), to the nearest image, in bin50
      using std::abs;
      using std::round;
      const bin50 Lk = bin50(L[k]), d = bin50(xb[k]) - bin50(a.system().particles.position[i][k]) - bin50(D[k]);
      largest = std::max(largest, double(abs(d - Lk * round(d / Lk))));
    }
  }
  const double u = double(std::numeric_limits<T>::epsilon()) / 2;
  const double D_max = double(D.maxCoeff()), L_max = double(L.maxCoeff());
  std::printf("[%s] |D| = %.3g m: max position difference %.3g m = %.3g u |D| = %.3g u L\n",
              std::string(precision_name<T>()).c_str(), D_max, largest, largest / (u * D_max), largest / (u * L_max));
  EXPECT_LE(largest, 20 * u * D_max);
  EXPECT_GT(largest, u * L_max);
}

TEST(FarFromOrigin, OffsetByAMillionRadiiEqualsTheCentredBoxInDouble) { offset_equals_centred<double>(); }
TEST(FarFromOrigin, OffsetByAMillionRadiiEqualsTheCentredBoxInLongDouble) { offset_equals_centred<long double>(); }
TEST(FarFromOrigin, OffsetByAMillionRadiiEqualsTheCentredBoxInFloat128) { offset_equals_centred<float128>(); }

}  // namespace test_far_from_origin
}  // namespace veridem
