// FIRE against today's damped relaxation on the fixture packing (label
// slow: the damped probe takes about 250 000 steps, half a minute or more).
#include "moduli/fixture_packing.hpp"
#include "support/packing.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace veridem {
namespace test_fire_vs_damped {

ProbeResult<double> probe(RelaxationMethod method, double e, double tau) {
  const ProbeSettings<double> settings{e, {tau, 1e-2, method}};
  return probe_moduli<PaperModel>(testing::fixture_packing(), testing::paper_params<double>(),
                                  testing::paper_time_step<double>(), settings);
}

std::size_t total_steps(const ProbeResult<double>& p) {
  return p.base_relaxation.steps + p.modes[0].relaxation.steps + p.modes[1].relaxation.steps;
}

// The relaxed state does not depend on how it was reached, so the moduli by
// FIRE equal those by the damped dynamics within the criterion's error.
// Tolerance: each relaxed state's stress is off by about tau |sigma|
// (test_fire.cpp: displacements of about tau <delta> change each contact
// force by about tau <f_c>), and a modulus is (sigma_probe - sigma_base) / e,
// so each method's modulus is off
// by up to 2 tau |sigma| / e and the two methods differ by at most
// 4 tau |sigma| / e.  The O(e^2) secant term is the same for both (same e,
// same contacts: asserted) and cancels.
TEST(FireVsDamped, ModuliEqualThoseOfTheDampedRelaxationWithinTheCriterion) {
  const double e = 1e-6, tau = 1e-10, k_star = 5e10;
  const ProbeResult<double> damped = probe(RelaxationMethod::damped, e, tau);
  const ProbeResult<double> fire = probe(RelaxationMethod::fire, e, tau);
  ASSERT_TRUE(damped.relaxed());
  ASSERT_TRUE(fire.relaxed());
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(fire.modes[k].opened, damped.modes[k].opened);
    EXPECT_EQ(fire.modes[k].closed, damped.modes[k].closed);
  }
  const double tolerance = 4 * tau * damped.base_stress.norm() / e;
  const double d[] = {damped.moduli.B, damped.moduli.A1, damped.moduli.A2, damped.moduli.G};
  const double f[] = {fire.moduli.B, fire.moduli.A1, fire.moduli.A2, fire.moduli.G};
  const char* names[] = {"B", "A1", "A2", "G"};
  std::printf("  steps (base, volumetric, deviatoric): damped %zu %zu %zu, FIRE %zu %zu %zu\n", damped.base_relaxation.steps,
              damped.modes[0].relaxation.steps, damped.modes[1].relaxation.steps, fire.base_relaxation.steps,
              fire.modes[0].relaxation.steps, fire.modes[1].relaxation.steps);
  for (int k = 0; k < 4; ++k) {
    std::printf("  %-2s damped %.9f  FIRE %.9f  (k*)  difference %.1e  tolerance %.1e\n", names[k], d[k] / k_star,
                f[k] / k_star, std::abs(f[k] - d[k]) / k_star, tolerance / k_star);
    EXPECT_NEAR(f[k], d[k], tolerance) << names[k];
  }
  EXPECT_LT(total_steps(fire), total_steps(damped)) << "FIRE is there to be faster";
}

}  // namespace test_fire_vs_damped
}  // namespace veridem
