// Oblique collisions in 3-D, driven through the Simulation directly: two
// spheres touch with the line of centres along a direction n0 that is no
// coordinate axis, approaching at normal speed v_n and sliding past each
// other at tangential speed v_t.
//
// Frictionless contacts act along the line of centres, so the relative
// motion r = x2 - x1 is a central-force problem:
//   * its angular momentum r x r' is conserved; velocity Verlet keeps it
//     exactly (the drift r += dt r' and the kick along r each leave r x r'
//     unchanged), so the tangential speed |r x r'| / |r| at separation
//     (|r| = R) equals the one at touch, up to round-off and sampling;
//   * the normal motion, delta = R - |r|, follows the 1-D solution of the
//     head-on pair with approach speed v_n, up to the centrifugal term:
//     m_red (|r|'' - |r| theta'^2) = -f, theta'^2 |r| ~ v_t^2 / R; over the
//     contact it adds at most v_t^2 t_c / R to the outgoing normal speed,
//     so B_curv = 2 v_t^2 t_c / (R v_n e) relative to e, and the same over
//     the contact time (relative to t_c, R v_n / ... is larger, so
//     2 v_t^2 t_c / (R v_n e) covers it as well).
// The expected values come from reference/ for the 1-D problem set up from
// the documented parameters (reference/collision_inputs.hpp), never from the
// simulator's state; the error bounds are those of restitution_bound.hpp
// plus B_curv.
#include "property/restitution_bound.hpp"
#include "support/hand_built.hpp"
#include "support/packing.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdio>

namespace veridem {
namespace test_oblique_collision {

using reference::Real;

struct Crossing {
  double time, rate, tangential;
};

struct ObliqueMeasurement {
  Crossing start, end;
  double max_overlap = 0;
  double steps_in_contact = 0;
};

// The pair on the line n0 at touch (|r| = R), its relative velocity
// -v_n n0 + v_t t0 (t0 perpendicular to n0), moved back along a straight
// line by `lead` seconds so that the touch falls inside a step; zero total
// momentum; the pair in the middle of a periodic cube of edge 4R.
template <class T>
System<T> oblique_pair(const reference::CollisionSetup& s, const Vec3<T>& n0, const Vec3<T>& t0, const T& v_n,
                       const T& v_t, const T& lead) {
  const T m1 = T(s.m1), m2 = T(s.m2), R = T(s.r1 + s.r2);
  const Vec3<T> relative_velocity = -v_n * n0 + v_t * t0;
  const Vec3<T> r = R * n0 - lead * relative_velocity;
  const T edge = 4 * R;
  const Vec3<T> middle(edge / 2, edge / 2, edge / 2);
  const T w1 = m2 / (m1 + m2), w2 = m1 / (m1 + m2);
  return testing::spheres_in_cube<T>(edge, {T(s.r1), T(s.r2)}, {middle - w1 * r, middle + w2 * r},
                                     {-w1 * relative_velocity, w2 * relative_velocity}, {m1, m2});
}

// Steps until the overlap returns to zero; crossings of delta = 0
// interpolated linearly between the bracketing steps (as `veridem collide`
// measures the head-on case, docs/verification.md).
template <class Model, class T>
ObliqueMeasurement measure(Simulation<Model, T>& sim, const T& R, std::size_t max_steps) {
  struct Sample {
    double time, overlap, rate, tangential;
  };
  auto sample = [&] {
    const System<T>& s = sim.system();
    const Vec3<T> r = minimum_image(s.particles.position[0], s.particles.position[1], s.box.edges());
    const Vec3<T> v = s.particles.velocity[1] - s.particles.velocity[0];
    const T distance = r.norm();
    return Sample{double(s.time), double(R - distance), double(-r.dot(v) / distance), double(r.cross(v).norm() / distance)};
  };
  auto crossing = [](const Sample& a, const Sample& b) {
    const double w = a.overlap / (a.overlap - b.overlap);
    return Crossing{a.time + w * (b.time - a.time), a.rate + w * (b.rate - a.rate),
                    a.tangential + w * (b.tangential - a.tangential)};
  };
  ObliqueMeasurement m;
  Sample previous = sample();
  bool touching = false;
  for (std::size_t step = 0; step < max_steps; ++step) {
    sim.step();
    const Sample now = sample();
    if (!touching && previous.overlap <= 0 && now.overlap > 0) {
      touching = true;
      m.start = crossing(previous, now);
    } else if (touching) {
      m.max_overlap = std::max(m.max_overlap, now.overlap);
      ++m.steps_in_contact;
      if (now.overlap <= 0) {
        m.end = crossing(previous, now);
        return m;
      }
    }
    previous = now;
  }
  throw std::runtime_error("oblique collision did not end");
}

template <class T> void check_oblique(const std::string& tangential_speed, int divisor) {
  using std::sqrt;
  // The paper's law, zero-overlap end, no background (it would not conserve
  // the angular momentum of an unequal pair's relative motion).
  const testing::CollisionCase c{"0.5e-3", "1.5e-3", "1", "0", "overlap", "1"};
  const CollideInput in = testing::collide_input(c, divisor, PrecisionOf<T>::value);
  const reference::IndependentCollision x = reference::independent_collision(testing::documented_parameters<T>(in));
  const reference::CollisionSetup& s = x.setup;
  reference::CollisionSetup head_on = s;
  head_on.gap = 0;  // only e, t_c and the maximum overlap are compared
  const reference::CollisionResult exact = reference::TwoBodyCollision(head_on).result(reference::TwoBodyCollision::Work::skip);

  const Vec3<T> n0 = Vec3<T>(1, 2, 2) / 3, t0 = Vec3<T>(2, 1, -2) / 3;  // orthonormal
  const T v_n = from_decimal<T>(c.v0), v_t = from_decimal<T>(tangential_speed), dt = T(x.dt);
  const T lead = T(x.dt) * 37 / 10;  // 3.7 steps before the touch
  Simulation<PaperModel, T> sim(oblique_pair<T>(s, n0, t0, v_n, v_t, lead), make_params<PaperModel>(T(s.k), T(s.gamma), T(0)), dt);
  const T R = T(s.r1 + s.r2);
  const ObliqueMeasurement m = measure(sim, R, std::size_t(4 * divisor));

  // Bounds: restitution_bound.hpp's terms for this pair (gamma_b = 0) plus
  // the centrifugal term; the tangential speed within sampling (a step
  // moves |r| by v_n dt, relative v_n dt / R) and round-off (each step
  // rounds r at 2 u |x|, |x| <= 4R, changing |r x r'| by 8 u R |r'|; a
  // random walk over the steps).
  const double e = double(exact.e), t_c = double(exact.t_c), u = double(eps<T>()) / 2;
  const double m_red = double(x.m_red), gamma = double(s.gamma), step = double(x.dt);
  const double vn = double(v_n), vt = double(v_t), r_sum = double(R), speed = sqrt(vn * vn + vt * vt);
  const double steps = m.steps_in_contact + 4;
  const double floor = sqrt(steps) * 2 * u * 2 * r_sum / double(exact.max_overlap);
  const double spring = std::pow(double(x.omega0) * step, 2);
  const double curvature = 2 * vt * vt * t_c / (r_sum * vn * e);
  const double e_bound = gamma * step / m_red * (1 + 1 / e) + spring + floor + curvature;
  const double t_c_bound = 2 * step / t_c + gamma * step / m_red + floor + curvature;
  const double overlap_bound = 2 * gamma * step / m_red + spring + floor + curvature;
  const double tangential_bound = 2 * vn * step / r_sum + sqrt(steps) * 8 * u * speed / vt;

  const double e_measured = -m.end.rate / m.start.rate;
  const double e_error = std::abs(e_measured / e - 1);
  const double t_c_error = std::abs((m.end.time - m.start.time) / t_c - 1);
  const double overlap_error = std::abs(m.max_overlap / double(exact.max_overlap) - 1);
  const double tangential_error = std::abs(m.end.tangential / m.start.tangential - 1);
  std::printf("oblique %s v_t=%s N=%d: e %.5f (1-D %.5f) err/bound %.3f; t_c err/bound %.3f; overlap err/bound %.3f; "
              "v_t %.6g -> %.6g err/bound %.3f\n",
              std::string(precision_name<T>()).c_str(), tangential_speed.c_str(), divisor, e_measured, e,
              e_error / e_bound, t_c_error / t_c_bound, overlap_error / overlap_bound, m.start.tangential,
              m.end.tangential, tangential_error / tangential_bound);
  // At the touch: v_n and v_t, up to the interpolation across the step in
  // which the contact force starts (it changes the rate by at most
  // (gamma/m_red) v_n dt + omega0^2 v_n dt^2 in that step).
  EXPECT_NEAR(m.start.rate, vn, vn * (gamma * step / m_red + spring)) << "the normal approach speed at touch is v_n";
  EXPECT_NEAR(m.start.tangential, vt, vt * tangential_bound) << "the tangential speed at touch is v_t";
  EXPECT_LE(e_error, e_bound);
  EXPECT_LE(t_c_error, t_c_bound);
  EXPECT_LE(overlap_error, overlap_bound);
  EXPECT_LE(tangential_error, tangential_bound);
}

TEST(ObliqueCollision, NormalPartFollowsTheHeadOnSolutionAndTangentialSpeedIsKeptInDouble) {
  for (const char* v_t : {"0.1", "0.3", "1"})
    for (int n : {1600, 12800}) check_oblique<double>(v_t, n);
}

TEST(ObliqueCollision, NormalPartFollowsTheHeadOnSolutionAndTangentialSpeedIsKeptInLongDouble) {
  check_oblique<long double>("0.3", 12800);
}

}  // namespace test_oblique_collision
}  // namespace veridem
