// The initial state and time step of a scene against their documented
// definitions (docs/scenes.md, protocol/initial_state.hpp), computed here:
//   radii   uniform on [r_min, r_max], r_min = 2<r>/(1 + w), r_max = w r_min;
//   masses  (4/3) pi r^3 rho;
//   box     a cube with sum_p V_p / V = the requested volume fraction;
//   dt      t_c(two spheres of radius r_min) / N, or the given seconds; for
//           an explicit particle list, two of the lightest sphere.
//
// The radius distribution is checked statistically, with a fixed seed and a
// stated false-alarm rate alpha = 1e-6 per check (the seed is fixed, so the
// outcome is deterministic; alpha says how unlucky a correct sampler would
// have to be to fail):
//   Kolmogorov-Smirnov: by the Dvoretzky-Kiefer-Wolfowitz inequality
//     (Massart's constant) P(sup |F_n - F| > eps) <= 2 exp(-2 n eps^2), so
//     eps = sqrt(ln(2/alpha) / (2n));
//   the mean: by Hoeffding's inequality for values in [r_min, r_max],
//     P(|mean - <r>| > t) <= 2 exp(-2 n t^2 / (r_max - r_min)^2), so
//     t = (r_max - r_min) sqrt(ln(2/alpha) / (2n)).
// With n = 20000, eps = 0.019: a sampler on [<r>/(1+w), ...] or with
// r_max = w <r> moves the CDF by far more than that.
#include "reference/collision_closed_form.hpp"
#include "reference/collision_model.hpp"
#include "support/precisions.hpp"
#include "veridem/protocol/initial_state.hpp"
#include "veridem/protocol/starting_point.hpp"
#include "veridem/scene/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace veridem {
namespace test_initial_state {

std::string scene_text(int count, const std::string& mean, const std::string& w, const std::string& time_step) {
  return "seed = 20261216\n[particles]\ncount = " + std::to_string(count) +
         "\ndensity = 2000\nradius = { distribution = \"uniform\", mean = " + mean + ", width_ratio = " + w +
         " }\n[box]\nvolume_fraction = 0.3\n[effects]\nlinear_spring = { k = 1e8 }\nnormal_dashpot = { gamma = 1 }\n"
         "[time_step]\n" + time_step + "\n[[stages]]\ntype = \"randomise\"\nspeed = 1\nduration = 1e-7\n";
}

constexpr double kAlpha = 1e-6;

void check_radius_distribution(const std::string& w_text) {
  const int n = 20000;
  const Scene scene = parse_scene(scene_text(n, "1e-3", w_text, "tc_divisor = 50"), "radii");
  RandomStream random(scene.seed);
  const System<double> s = initial_system<double>(scene, random);
  const double mean = 1e-3, w = std::stod(w_text);
  const double r_min = 2 * mean / (1 + w), r_max = w * r_min;
  ASSERT_EQ(s.particles.size(), std::size_t(n));

  std::vector<double> r = s.particles.radius;
  std::sort(r.begin(), r.end());
  const double slack = 4 * std::numeric_limits<double>::epsilon() * r_max;  // r_min + x (r_max - r_min), rounded
  EXPECT_GE(r.front(), r_min - slack);
  EXPECT_LE(r.back(), r_max + slack);
  double ks = 0, sum = 0;
  for (int i = 0; i < n; ++i) {
    const double cdf = (r[i] - r_min) / (r_max - r_min);
    ks = std::max({ks, std::abs(double(i + 1) / n - cdf), std::abs(double(i) / n - cdf)});
    sum += r[i];
  }
  const double eps = std::sqrt(std::log(2 / kAlpha) / (2.0 * n));
  std::printf("w = %s: KS distance %.4f (bound %.4f), mean/<r> - 1 = %.2e (bound %.2e)\n", w_text.c_str(), ks, eps,
              sum / n / mean - 1, (r_max - r_min) * eps / mean);
  EXPECT_LE(ks, eps) << "radii are not uniform on [" << r_min << ", " << r_max << "]";
  EXPECT_LE(std::abs(sum / n - mean), (r_max - r_min) * eps) << "mean radius";

  // Masses: (4/3) pi r^3 rho in 50 digits, against the run's four roundings.
  const double u = std::numeric_limits<double>::epsilon() / 2;
  double solid = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const reference::Real m = reference::mass_of_sphere(s.particles.radius[i], 2000);
    ASSERT_LE(abs(s.particles.mass[i] / m - 1), 8 * u) << "mass of sphere " << i;
    solid += double(m) / 2000;
  }
  // The box: a cube of volume sum V_p / 0.3 (a sum of n terms: (n + 8) u).
  const Vec3<double> L = s.box.edges();
  EXPECT_EQ(L.x(), L.y());
  EXPECT_EQ(L.x(), L.z());
  EXPECT_NEAR(solid / (L.x() * L.y() * L.z()) / 0.3, 1.0, (n + 16) * u);
}

TEST(RadiusSampling, IsUniformWithTheDocumentedMeanAtWidthRatioOnePointFive) { check_radius_distribution("1.5"); }
TEST(RadiusSampling, IsUniformWithTheDocumentedMeanAtThePapersWidthRatioThree) { check_radius_distribution("3"); }
TEST(RadiusSampling, IsUniformWithTheDocumentedMeanAtWidthRatioTen) { check_radius_distribution("10"); }

// dt of a scene in every precision: t_c of two spheres of radius
// r_min = 2<r>/(1+w) (the distribution's, not the sample's), computed in
// 50 digits from the parameters as T reads them; 16 eps_T as in
// TimeStep.IsTheClosedFormContactTimeOverN (about eight roundings).
template <class T> class SceneTimeStep : public ::testing::Test {};
TYPED_TEST_SUITE(SceneTimeStep, testing::AllPrecisions, testing::PrecisionName);

TYPED_TEST(SceneTimeStep, IsTheContactTimeOfTheSmallestPairOverTheDivisor) {
  using T = TypeParam;
  using reference::Real;
  for (const std::string w : {"3", "10"}) {
    const Scene scene = parse_scene(scene_text(50, "1e-3", w, "tc_divisor = 40"), "dt");
    const T dt = starting_point<T>(scene).dt;
    auto read = [](const char* text) { return Real(from_decimal<T>(text)); };
    const Real r_min = 2 * read("1e-3") / (1 + read(w.c_str()));
    const Real m = reference::mass_of_sphere(r_min, read("2000"));
    const Real t_c = reference::underdamped_contact_time_overlap(Real(m / 2), read("1e8"), read("1"));
    using std::abs;
    EXPECT_LE(abs(Real(dt) * 40 / t_c - 1), 16 * Real(eps<T>())) << "w = " << w << ": dt " << to_decimal(dt);
  }
  const Scene given = parse_scene(scene_text(50, "1e-3", "3", "seconds = 3.7e-9"), "dt");
  EXPECT_EQ(starting_point<T>(given).dt, from_decimal<T>("3.7e-9")) << "[time_step] seconds is taken as given";
}

// An explicit particle list: dt from two of the lightest listed spheres.
TEST(SceneTimeStep, OfAnExplicitListUsesTheLightestSphere) {
  const std::string text =
      "[particles]\ndensity = 2000\n[box]\nedges = [0.01, 0.01, 0.01]\n[effects]\nlinear_spring = { k = 1e8 }\n"
      "[time_step]\ntc_divisor = 50\n[[stages]]\ntype = \"run\"\nduration = 1e-7\n"
      "[[particles.list]]\nposition = [0.002, 0.002, 0.002]\nvelocity = [0, 0, 0]\nradius = 1e-3\n"
      "[[particles.list]]\nposition = [0.006, 0.006, 0.006]\nvelocity = [0, 0, 0]\nradius = 0.4e-3\n"
      "[[particles.list]]\nposition = [0.004, 0.008, 0.004]\nvelocity = [0, 0, 0]\nradius = 0.7e-3\n";
  const double dt = starting_point<double>(parse_scene(text, "list")).dt;
  const reference::Real m = reference::mass_of_sphere(0.4e-3, 2000);
  const reference::Real t_c = reference::underdamped_contact_time_overlap(reference::Real(m / 2), reference::Real(1e8), reference::Real(0));
  EXPECT_LE(abs(reference::Real(dt) * 50 / t_c - 1), 16 * reference::Real(eps<double>()));
}

}  // namespace test_initial_state
}  // namespace veridem
