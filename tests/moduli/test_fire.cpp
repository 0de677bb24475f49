// FIRE as the probes' relaxation (relax/fire.hpp, relax_to_equilibrium.hpp):
// it reaches the same static state as the damped dynamics, within the
// relaxation criterion, in every precision.
#include "moduli/fixture_packing.hpp"
#include "support/packing.hpp"
#include "support/precisions.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/lattice/lattice.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace veridem {
namespace test_fire {

// ---------------------------------------------------------------- lattice
// A perturbed fcc lattice relaxes back to the lattice, whose stress is known
// (computed from the unperturbed lattice in the same precision).
//
// Tolerance.  (i) Relaxation: at r_F <= tau the residual net force on a
// particle is about tau <f_c>; it is balanced by displacements of about
// tau <delta> (a contact's stiffness is k, its force k <delta>), which change
// each contact force by about tau <f_c>, so sigma, a sum of contact forces
// times branch lengths, is off by about tau |sigma| (docs/model.md,
// "Relaxation").  For a lattice the first-order change even vanishes (every
// sphere is a centre of inversion: the affine forces b are zero, and
// d sigma / du = b / V), so tau |sigma| is an upper bound.  (ii) Round-off:
// each stress sum has a relative error of 3 eps L / delta0 (positions of size
// L rounded, branch vectors a difference of two; test_probe_route.cpp), and
// the comparison takes two sums: 6 eps L / delta0.
// The criterion tau itself must lie above r_F's round-off floor: a net force
// is a sum of 12 contact forces each off by k * 3 eps L, against
// <f_c> = k delta0, so about 10 eps L / delta0; tau = 100 eps L / delta0 (at
// least 1e-10) leaves a factor 10.
template <class T> class FireLattice : public ::testing::Test {};
TYPED_TEST_SUITE(FireLattice, testing::AllPrecisions, testing::PrecisionName);

TYPED_TEST(FireLattice, RelaxesAPerturbedLatticeBackToIt) {
  using T = TypeParam;
  using std::max;
  const T radius = T(1) / 1000, delta0 = 2 * radius / 10, dt = testing::paper_time_step<T>();
  const System<T> lattice = cubic_lattice(LatticeKind::fcc, 2, radius, delta0, T(2000));  // 32 spheres
  const auto params = testing::paper_params<T>();
  const Mat3<T> exact = detail::static_stress(Simulation<PaperModel, T>(lattice, params, dt));
  const double eps = double(std::numeric_limits<T>::epsilon());
  const double L_over_delta = double(lattice.box.edges().x() / delta0);
  const double tau = max(1e-10, 100 * eps * L_over_delta);
  const double tolerance = (tau + 6 * eps * L_over_delta) * double(exact.norm());

  // Every component displaced by up to 0.2 delta0 (an exact multiple of 2^-53 of it).
  System<T> perturbed = lattice;
  std::mt19937_64 stream(20261216);
  for (auto& x : perturbed.particles.position)
    for (int a = 0; a < 3; ++a) x[a] += T(testing::symmetric_unit(stream)) * delta0 / 5;
  Simulation<PaperModel, T> sim(perturbed, params, dt);
  const double before = double((detail::static_stress(sim) - exact).norm());
  ASSERT_GT(before, 10 * tolerance) << "the perturbation must move the stress well beyond the tolerance";

  const EquilibriumCriterion<T> criterion{T(tau), 20000 * dt, RelaxationMethod::fire};
  const RelaxationOutcome out = relax_to_equilibrium(sim, criterion);
  const double after = double((detail::static_stress(sim) - exact).norm());
  std::printf("  %s: tau %.1e, %zu FIRE steps, |d sigma| %.2e -> %.2e (tolerance %.2e)\n", std::string(precision_name<T>()).c_str(), tau,
              out.steps, before, after, tolerance);
  EXPECT_TRUE(out.relaxed) << "r_F " << out.unbalanced_force << ", r_K " << out.kinetic_ratio;
  EXPECT_LE(after, tolerance);
}

// ---------------------------------------------------------- random packing
ProbeResult<double> probe(RelaxationMethod method, double e, double tau) {
  const ProbeSettings<double> settings{e, {tau, 1e-2, method}};
  return probe_moduli<PaperModel>(testing::fixture_packing(), testing::paper_params<double>(),
                                  testing::paper_time_step<double>(), settings);
}

// Where no contact changes, a probe's response is M(+-e) = M_tangent +- c e
// + O(e^2) + relaxation error (test_probe_route.cpp), so each of M(+e),
// M(-e) by FIRE lies within the first-order term |M+ - M-| / 2 plus the
// relaxation error of the Hessian route's tangent moduli.  The relaxation
// error: each relaxed state's stress is off by about tau |sigma| (the
// lattice test above; here the first-order term does not vanish), and a
// modulus is (sigma_probe - sigma_base) / e: 2 tau |sigma| / e.
TEST(FireRandomPacking, PlusAndMinusStepsAgreeWithTheHessian) {
  const double e = 1e-6, tau = 1e-10, k_star = 5e10;
  const ProbeResult<double> plus = probe(RelaxationMethod::fire, e, tau), minus = probe(RelaxationMethod::fire, -e, tau);
  ASSERT_TRUE(plus.relaxed());
  ASSERT_TRUE(minus.relaxed());
  for (const auto* p : {&plus, &minus})
    ASSERT_EQ(p->modes[0].opened + p->modes[0].closed + p->modes[1].opened + p->modes[1].closed, 0u)
        << "the claim is for probes that change no contact";
  Simulation<PaperModel, double> sim(testing::fixture_packing(), testing::paper_params<double>(),
                                     testing::paper_time_step<double>());
  const LinearResponse<double> lr = linear_response<PaperModel>(sim.system(), sim.cells(), sim.params());
  const Moduli<double> t = moduli_from_responses(lr.d_stress[0], lr.d_stress[1]);
  const double relaxation = 2 * tau * plus.base_stress.norm() / e;
  const double m_plus[] = {plus.moduli.B, plus.moduli.A1, plus.moduli.A2, plus.moduli.G};
  const double m_minus[] = {minus.moduli.B, minus.moduli.A1, minus.moduli.A2, minus.moduli.G};
  const double tangent[] = {t.B, t.A1, t.A2, t.G};
  const char* names[] = {"B", "A1", "A2", "G"};
  std::printf("  FIRE steps (base, volumetric, deviatoric): +e %zu %zu %zu, -e %zu %zu %zu\n", plus.base_relaxation.steps,
              plus.modes[0].relaxation.steps, plus.modes[1].relaxation.steps, minus.base_relaxation.steps,
              minus.modes[0].relaxation.steps, minus.modes[1].relaxation.steps);
  for (int k = 0; k < 4; ++k) {
    const double first_order = std::abs(m_plus[k] - m_minus[k]) / 2;
    std::printf("  %-2s  +e %.9f  -e %.9f  hessian %.9f  (k*)  first-order term %.1e  relaxation error <= %.1e\n", names[k],
                m_plus[k] / k_star, m_minus[k] / k_star, tangent[k] / k_star, first_order / k_star, relaxation / k_star);
    EXPECT_NEAR(m_plus[k], tangent[k], first_order + relaxation) << names[k];
    EXPECT_NEAR(m_minus[k], tangent[k], first_order + relaxation) << names[k];
  }
}

}  // namespace test_fire
}  // namespace veridem
