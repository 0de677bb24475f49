// The box deformation moves every particle affinely, and the overlap rate
// a dashpot reads includes the affine flow (docs/model.md, "Box deformation").
#include "support/hand_built.hpp"
#include "veridem/contact/law_registry.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/integrate/velocity_verlet.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace veridem {
namespace test_box_deformation {

using SpringOnly = SpringModel;

System<double> two_spheres(double gap) {
  return testing::spheres_in_cube(0.02, {1e-3, 1e-3}, {Vec3<double>(0.008, 0.011, 0.012), Vec3<double>(0.010 + gap, 0.011, 0.012)},
                                  {Vec3<double>::Zero(), Vec3<double>::Zero()}, {1e-5, 1e-5});
}

// With no contact and no peculiar velocity, a particle only follows the box:
// x_d(t) = x_d(0) L_d(t) / L_d(0).  Each step multiplies by a rounded factor,
// so after n steps the relative error is at most about 2 n eps.
TEST(BoxDeformation, ParticlesFollowTheBoxAffinely) {
  const System<double> start = two_spheres(1e-3);
  Simulation<SpringOnly, double> sim(start, {{{LinearSpring::Params<double>{1e8}}}, {}}, 1e-9);
  sim.set_strain_rate(Vec3<double>(-300, 50, 250));
  const int steps = 2000;
  for (int i = 0; i < steps; ++i) sim.step();
  const Vec3<double> ratio = sim.system().box.edges().cwiseQuotient(start.box.edges());
  for (int p = 0; p < 2; ++p)
    for (int k = 0; k < 3; ++k) {
      const double expected = start.particles.position[p][k] * ratio[k];
      EXPECT_NEAR(sim.system().particles.position[p][k], expected, 2 * steps * eps<double>() * expected);
    }
}

// Two touching spheres at rest relative to the flow: the overlap changes
// only through the affine flow, d delta/dt = -n.(E_dot l) = -rate_x |l|.  The
// spring is negligible (k = 1e-20), so one step's change of delta divided by
// dt must equal the rate, up to the curvature of exp(rate t):
// relative difference <= rate dt.
TEST(BoxDeformation, OverlapRateIncludesTheAffineFlow) {
  const System<double> start = two_spheres(-1e-6);  // overlap 1 um
  const double rate = 400, dt = 1e-9;
  Simulation<SpringOnly, double> sim(start, {{{LinearSpring::Params<double>{1e-20}}}, {}}, dt);
  sim.set_strain_rate(Vec3<double>(rate, 0, 0));
  auto overlap_and_rate = [&] {
    const auto& x = sim.system().particles.position;
    const Vec3<double> l = minimum_image(x[0], x[1], sim.system().box.edges());
    const PairGeometry<double> g = pair_geometry(l, 2e-3);
    const Vec3<double> at_rest = Vec3<double>::Zero();
    return std::pair{g.overlap, overlap_rate(g, l, at_rest, at_rest,
                                             sim.system().box.strain_rate)};
  };
  const auto [before, predicted] = overlap_and_rate();
  sim.step();
  const double measured = (overlap_and_rate().first - before) / dt;
  EXPECT_LT(predicted, 0) << "extension along the contact opens it";
  EXPECT_NEAR(measured, predicted, rate * dt * std::abs(predicted) + 1e-16 / dt);
}

// The forces a step starts from are those of the current box: after a new
// strain rate (the dashpot reads the affine flow) and after a strain jump
// (the overlaps change), before any step.  Two touching spheres at rest
// along x, overlap delta0 = 1 um, the paper's k and gamma: the force on the
// right sphere is f = k delta + gamma d delta/dt along +x, with
// d delta/dt = -rate_x l_x (docs/model.md, "Box deformation").  Round-off:
// delta is a difference of coordinates of about 0.01 m, so it carries a few
// eps * 0.01 m ~ 1e-17 m, i.e. 1e-9 N in k delta; the tolerance is 1e-8 N.
// A step taken with the forces of the old rate or the old box would start
// 0.8 N (the dashpot at the new rate) or 20 N (the jump's extra overlap) off.
constexpr double k = 1e8, gamma = 1, force_tolerance = 1e-8;

TEST(BoxDeformation, ANewStrainRateRefreshesTheForcesBeforeTheNextStep) {
  const System<double> start = two_spheres(-1e-6);
  Simulation<PaperModel, double> sim(start, make_params<PaperModel>(k, gamma, 0.0), 1e-9);
  const double rate = 400, l = start.particles.position[1].x() - start.particles.position[0].x();
  sim.set_strain_rate(Vec3<double>(rate, 0, 0));
  const double expected = k * (2e-3 - l) + gamma * (-rate * l);
  EXPECT_NEAR(sim.forces()[1].x(), expected, force_tolerance);
  EXPECT_NEAR(sim.forces()[0].x(), -expected, force_tolerance);
}

TEST(BoxDeformation, AStrainJumpRefreshesTheForcesBeforeTheNextStep) {
  const System<double> start = two_spheres(-1e-6);
  Simulation<PaperModel, double> sim(start, make_params<PaperModel>(k, gamma, 0.0), 1e-9);
  const double jump = -1e-4, l = start.particles.position[1].x() - start.particles.position[0].x();
  sim.apply_strain(Vec3<double>(jump, 0, 0));  // compression along x: the overlap grows by about 0.2 um
  const double expected = k * (2e-3 - l * std::exp(jump));
  EXPECT_NEAR(sim.forces()[1].x(), expected, force_tolerance);
  EXPECT_NEAR(sim.forces()[0].x(), -expected, force_tolerance);
}

}  // namespace test_box_deformation
}  // namespace veridem
