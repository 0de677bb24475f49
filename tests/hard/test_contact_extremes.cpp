// Contacts at the edge of existing: exactly touching (delta = 0 is not a
// contact), an overlap of 1e-15 r, a grazing pass, and a particle crossing
// the periodic boundary many times.  u = eps / 2 of the precision.
#include "hard/hard_support.hpp"
#include "support/precisions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace veridem {
namespace test_contact_extremes {

using hard::Spring;

template <class T> class ContactExtremes : public ::testing::Test {};
TYPED_TEST_SUITE(ContactExtremes, testing::AllPrecisions, testing::PrecisionName);

template <class T> typename Spring::template Params<T> spring() { return make_params<Spring>(hard::stiffness<T>(), T(0), T(0)); }

template <class T> int contacts_of(const Simulation<Spring, T>& sim) {
  int n = 0;
  for_each_contact<Spring>(sim.system(), sim.cells(), sim.params(),
                           [&](std::size_t, std::size_t, const Vec3<T>&, const PairGeometry<T>&, const T&) { ++n; });
  return n;
}

// r = 2^-10 m, centres at 2^-7 and 2^-7 + 2^-9 m along x: every number is
// exact, |l| = 2 r exactly, delta = 0: not a contact (contacts are
// delta > 0), no force.  With x_j one ulp lower it is a contact: l = x_j - x_i
// is exact (Sterbenz), sqrt(l^2) = l exactly (a correctly rounded root of a
// rounded square), so delta is that ulp and f = k delta exactly.
TYPED_TEST(ContactExtremes, ExactlyTouchingIsNotAContactOneUlpCloserIs) {
  using T = TypeParam;
  const T r = T(1) / 1024, L = T(1) / 32, x0 = T(1) / 128;
  auto pair_at = [&](const T& xj) {
    return Simulation<Spring, T>(hard::spheres<T>(L, {r, r}, {Vec3<T>(x0, L / 2, L / 2), Vec3<T>(xj, L / 2, L / 2)},
                                                  {Vec3<T>::Zero(), Vec3<T>::Zero()}),
                                 spring<T>(), T(1) / 100000000);
  };
  const Simulation<Spring, T> touching = pair_at(x0 + 2 * r);
  EXPECT_EQ(contacts_of(touching), 0);
  EXPECT_TRUE(touching.forces()[0] == Vec3<T>::Zero() && touching.forces()[1] == Vec3<T>::Zero());
  EXPECT_EQ(touching.cells().candidates(), 1u) << "the pair is in the list: the contact test decides";
  using std::nextafter;
  const T closer = nextafter(T(x0 + 2 * r), T(0));
  const Simulation<Spring, T> one_ulp = pair_at(closer);
  ASSERT_EQ(contacts_of(one_ulp), 1);
  EXPECT_EQ(one_ulp.forces()[1].x(), hard::stiffness<T>() * (x0 + 2 * r - closer)) << "f = k delta, delta one ulp";
}

// delta = 1e-15 r at x ~ 1e-2 m (r = 1 mm): the centre x_j = x_i + 2 r - delta
// rounds by <= u |x_j|; l = x_j - x_i is exact (Sterbenz), |l| = sqrt(l^2)
// is off by <= 2 u |l|, and 2 r - |l| is exact: |delta_computed - delta| <=
// u (|x_j| + 4 r), and f = k delta_computed (1 + u).  Asserted in every
// precision: f >= 0 and |f - k delta| <= k (u (|x_j| + 4 r) + 2 u delta).
// Where that bound is below k delta / 10 (long double, float128, bin50) the
// overlap is resolved; in float and double it is below the spacing of the
// positions and the pair is a contact or not by round-off (printed).
TYPED_TEST(ContactExtremes, AnOverlapOfOneFemtoRadiusIsResolvedWhereThePrecisionAllows) {
  using T = TypeParam;
  const T r = T(1) / 1000, L = 10 * r, x0 = L / 4, delta = r / 1000000000000000;
  const T xj = x0 + (2 * r - delta);
  const Simulation<Spring, T> sim(hard::spheres<T>(L, {r, r}, {Vec3<T>(x0, L / 2, L / 2), Vec3<T>(xj, L / 2, L / 2)},
                                                   {Vec3<T>::Zero(), Vec3<T>::Zero()}),
                                  spring<T>(), T(1) / 100000000);
  const T u = std::numeric_limits<T>::epsilon() / 2, k = hard::stiffness<T>();
  const T f = sim.forces()[1].x();
  const T bound = k * (u * (xj + 4 * r) + 2 * u * delta);
  using std::abs;
  EXPECT_GE(f, 0);
  EXPECT_LE(abs(f - k * delta), bound);
  const bool resolved = bound < k * delta / 10;
  if (resolved) {
    EXPECT_EQ(contacts_of(sim), 1);
  }
  std::printf("[%s] delta = 1e-15 r: %s, f / (k delta) = %.6g, bound / (k delta) = %.3g\n",
              std::string(precision_name<T>()).c_str(), resolved ? "resolved" : "below the position spacing",
              double(f / (k * delta)), double(bound / (k * delta)));
}

// A grazing pass: two spheres (r = 1 mm) passing at relative speed 100 m/s
// with impact parameter b = 2 r (1 - 1e-6), so the overlap peaks near
// 2e-6 r.  Undamped, the total energy after the pass equals the energy
// before up to the modified-energy jumps at the contact's start and end,
// |J| <= (k / 2) delta_n delta_{n+1} + (h^2 / 12) Q each
// (tests/physics/shadow_energy.hpp), both below k delta_max^2; plus the
// round-off of E itself, 4 u E per step.  Asserted: the contact was seen on
// at least one step, and |E_after - E_before| <= 2 k delta_max^2 + 4 u E steps.
TYPED_TEST(ContactExtremes, AGrazingPassConservesEnergyToTheContactsOwnScale) {
  using T = TypeParam;
  const T r = T(1) / 1000, L = 10 * r, b = 2 * r * (1 - T(1) / 1000000), w = 100;
  const System<T> s = hard::spheres<T>(L, {r, r}, {Vec3<T>(L / 4, L / 2, L / 2), Vec3<T>(L / 4 + 3 * r, L / 2 + b, L / 2)},
                                       {Vec3<T>(w / 2, 0, 0), Vec3<T>(-w / 2, 0, 0)});
  using std::sqrt;
  const T m = s.particles.mass[0];
  const T h = pi<T>() / sqrt(hard::stiffness<T>() / reduced_mass(m, m)) / 50;
  Simulation<Spring, T> sim(s, spring<T>(), h);
  auto energy = [&] {
    const Snapshot<T> x = snapshot(sim);
    return T(x.kinetic_energy + x.elastic_energy);
  };
  const T before = energy();
  T deepest = 0;
  int steps_in_contact = 0, steps = 0;
  for (; steps < 100000 && sim.system().particles.position[1].x() > sim.system().particles.position[0].x() - 3 * r; ++steps) {
    sim.step();
    for_each_contact<Spring>(sim.system(), sim.cells(), sim.params(),
                             [&](std::size_t, std::size_t, const Vec3<T>&, const PairGeometry<T>& g, const T&) {
                               ++steps_in_contact;
                               deepest = std::max(deepest, g.overlap);
                             });
  }
  const T after = energy();
  const T u = std::numeric_limits<T>::epsilon() / 2;
  using std::abs;
  EXPECT_GE(steps_in_contact, 1);
  EXPECT_EQ(contacts_of(sim), 0) << "the pass is over";
  EXPECT_LE(abs(after - before), 2 * hard::stiffness<T>() * deepest * deepest + 4 * u * before * T(steps));
  std::printf("[%s] grazing: %d steps in contact, delta_max = %.3g r, |dE| / E = %.3g\n",
              std::string(precision_name<T>()).c_str(), steps_in_contact, double(deepest / r),
              double(abs(after - before) / before));
}

// A free sphere crossing the periodic boundary many times: velocity
// (v, v / 3, v / 7) with v L-crossings every ~100 steps, 100000 steps, so
// about 1000 crossings along x.  Each drift x + h v rounds by <= u 2 L (the
// sum lies below 2 L) and each wrap x - L is exact (Sterbenz), so after n
// steps every component is within 2 u L n of wrap(x0 + n h v) evaluated in
// bin50.  Asserted: the position stays in [0, L) and within that bound.
TYPED_TEST(ContactExtremes, ACrossingOfThePeriodicBoundaryAThousandTimesLosesOnlyTheDriftsRoundOff) {
  using T = TypeParam;
  const T r = T(1) / 1000, L = 10 * r, v = 1;
  const T h = L / (100 * v);
  const Vec3<T> x0(L / 3, L / 5, L / 7), velocity(v, v / 3, v / 7);
  Simulation<Spring, T> sim(hard::spheres<T>(L, {r}, {x0}, {velocity}), spring<T>(), h);
  const long steps = std::is_same_v<T, bin50> ? 20000 : 100000;
  for (long n = 0; n < steps; ++n) sim.step();
  const Vec3<T>& x = sim.system().particles.position[0];
  const T u = std::numeric_limits<T>::epsilon() / 2;
  for (int k = 0; k < 3; ++k) {
    using std::floor;
    const bin50 L50 = bin50(L), travelled = bin50(x0[k]) + bin50(steps) * bin50(h) * bin50(velocity[k]);
    const bin50 expected = travelled - L50 * floor(travelled / L50);
    EXPECT_TRUE(x[k] >= 0 && x[k] < L) << "component " << k;
    using std::abs;
    bin50 difference = abs(bin50(x[k]) - expected);
    difference = std::min(difference, bin50(L50 - difference));  // across the boundary
    EXPECT_LE(difference, bin50(2 * u * L) * steps) << "component " << k;
  }
}

}  // namespace test_contact_extremes
}  // namespace veridem
