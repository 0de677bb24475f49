// The runtime guards (protocol/run_guard.hpp, docs/hard-cases.md): a run
// outside the model stops with a message naming the step, the stage and the
// particles; a healthy one is never stopped.  Coincident centres give no NaN.
#include "hard/hard_support.hpp"
#include "support/precisions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace veridem {
namespace test_guards {

using hard::Spring;

template <class T> class Guards : public ::testing::Test {};
TYPED_TEST_SUITE(Guards, testing::AllPrecisions, testing::PrecisionName);

// Two spheres of r = 1 mm meeting at relative speed w: undamped, the overlap
// peaks at delta_max = w / omega0 (a half sine); dt = t_c / 50 = pi / (50 omega0).
template <class T> Simulation<Spring, T> collision(const T& peak_over_r) {
  const T r = T(1) / 1000;
  const T omega0 = hard::pair_omega0(T(sphere_volume(r) * hard::density<T>()));
  const T u = peak_over_r * r * omega0 / 2;  // w = 2 u
  return Simulation<Spring, T>(hard::approaching_pair<T>(r, r / 10, u), make_params<Spring>(hard::stiffness<T>(), T(0), T(0)),
                               pi<T>() / (50 * omega0));
}

// Planned peak 2 r: the guard must stop the run when delta first exceeds
// r (contact/overlap_limit.hpp).  In one step the overlap grows by at most
// w dt = (peak/r) r omega0 dt = 2 pi / 50 r = 0.126 r, so the reported
// fraction lies in (1, 1 + 0.126].
TYPED_TEST(Guards, OverlapBeyondHalfTheSmallerRadiusStopsTheRun) {
  using T = TypeParam;
  Simulation<Spring, T> sim = collision(T(2));
  const std::string message = hard::guarded_run(sim, hard::run_stage("1e-3"));
  ASSERT_NE(message, "") << "the run was not stopped";
  EXPECT_EQ(message.rfind("run stopped at step ", 0), 0u) << message;
  EXPECT_NE(message.find(" of stage 1_run (t = "), std::string::npos) << message;
  const std::string pair = "particles 0 and 1 overlap by ";
  const std::size_t at = message.find(pair);
  ASSERT_NE(at, std::string::npos) << message;
  const double fraction = std::stod(message.substr(at + pair.size()));
  EXPECT_GT(fraction, 1) << message;
  EXPECT_LE(fraction, 1 + 2 * 3.14159266 / 50) << message;
  EXPECT_NE(message.find(" times the smaller radius: the smaller centre is inside the larger sphere, beyond the "
                         "model's limit"),
            std::string::npos)
      << message;
  std::printf("[%s] %s\n", std::string(precision_name<T>()).c_str(), message.c_str());
}

// Planned peak 0.8 r (twice the deepest overlap of the paper's protocol):
// below the limit, the collision runs to the end: the pair separates after
// t_c, 50 steps; the stage has 100 steps (the spheres meet each other's
// image, 8 r away at w = 0.8 r omega0, only after 8 / (0.8 pi / 50) = 160).
TYPED_TEST(Guards, ADeepButValidCollisionIsNotStopped) {
  using T = TypeParam;
  Simulation<Spring, T> sim = collision(T(8) / 10);
  EXPECT_EQ(hard::guarded_run(sim, hard::run_stage(to_decimal(T(100 * sim.dt())))), "");
  EXPECT_LT(sim.system().particles.velocity[0].x(), 0) << "the spheres bounced";
}

// A non-finite value in the input is found before the first step.
TYPED_TEST(Guards, NonFiniteInputIsNamedAtStepZero) {
  using T = TypeParam;
  System<T> s = hard::approaching_pair<T>(T(1) / 1000, T(1) / 10000, T(1));
  s.particles.velocity[1].y() = std::numeric_limits<T>::quiet_NaN();
  s.particles.position[0].z() = std::numeric_limits<T>::infinity();
  Simulation<Spring, T> sim(s, make_params<Spring>(hard::stiffness<T>(), T(0), T(0)), T(1) / 10000000);
  const std::string message = hard::guarded_run(sim, hard::run_stage("1e-5"));
  EXPECT_EQ(message.rfind("run stopped at step 0 of stage 1_run", 0), 0u) << message;
  EXPECT_NE(message.find("non-finite (NaN or Inf) position, velocity or force of particles 0, 1"), std::string::npos)
      << message;
}

// A NaN born during the run (a zero mass: F / m = 0 / 0 in the first kick)
// is found at the next scan, at most non_finite_check_every steps later.
TYPED_TEST(Guards, NonFiniteValueBornInTheRunIsFoundAtTheNextScan) {
  using T = TypeParam;
  System<T> s = hard::approaching_pair<T>(T(1) / 1000, T(1) / 10000, T(0));
  s.particles.mass[1] = 0;
  Simulation<Spring, T> sim(s, make_params<Spring>(hard::stiffness<T>(), T(0), T(0)), T(1) / 10000000);
  const std::string message = hard::guarded_run(sim, hard::run_stage("1e-3"));
  const std::string expected = "run stopped at step " + std::to_string(non_finite_check_every) + " of stage 1_run";
  EXPECT_EQ(message.rfind(expected, 0), 0u) << message;
  EXPECT_NE(message.find("force of particle 1"), std::string::npos) << message;
}

// Coincident centres: l = 0 has no direction (pair_geometry's normal is
// 0/0).  The Simulation drops such a pair's force (zero, never NaN, in every
// precision) and the run stops at once, naming the pair.
TYPED_TEST(Guards, CoincidentCentresStopTheRunWithAClearMessage) {
  using T = TypeParam;
  const T r = T(1) / 1000, L = 10 * r;
  const Vec3<T> centre(L / 3, L / 3, L / 3);
  const System<T> s = hard::spheres<T>(L, {r, r / 2}, {centre, centre}, {Vec3<T>::Zero(), Vec3<T>::Zero()});
  Simulation<Spring, T> sim(s, make_params<Spring>(hard::stiffness<T>(), T(0), T(0)), T(1) / 10000000);
  for (const Vec3<T>& f : sim.forces()) EXPECT_TRUE(f == Vec3<T>::Zero());
  const std::string message = hard::guarded_run(sim, hard::run_stage("1e-5"));
  EXPECT_EQ(message, "run stopped at step 0 of stage 1_run (t = 0 s): particles 0 and 1 have coincident centres "
                     "(distance 0): the contact has no normal; two spheres never get there unless the time step or "
                     "the driving is far too large, or the input places them so");
}

}  // namespace test_guards
}  // namespace veridem
