// The probe route (moduli/probe.hpp): against the exact strained lattice,
// against the Hessian route on a random packing, and its independence of
// the probe amplitude, the sign of the step and the relaxation criterion.
#include "moduli/fixture_packing.hpp"
#include "reference/strained_lattice.hpp"
#include "support/packing.hpp"
#include "support/precisions.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/lattice/lattice.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace veridem {
namespace test_probe_route {

// ---------------------------------------------------------------- lattices
// A lattice is an exact equilibrium before and after any homogeneous step
// (every sphere is a centre of inversion), so the probe needs no relaxation
// and must give the exact finite-strain answer of
// reference/strained_lattice.hpp, to round-off.
//
// Round-off bound.  Positions are rounded once (|x| <= L) and scaled once by
// the step, and the branch vector is a difference of two: each |l| carries
// an absolute error of at most about 3 eps L, so every contact force
// k (2R - |l|) has a relative error 3 eps L / delta0, and so has sigma.
// The increment sigma(e) - sigma(0) of two such sums, divided by e, is off
// by 2 * 3 eps (L/delta0) |sigma0| / |e|; the reference (bin50) adds its own
// share of the same size at most.  Bound: 16 eps (L/delta0) |sigma0| / |e|.
template <class T> class ProbeLattice : public ::testing::Test {};
using WidePrecisions = ::testing::Types<double, float128, bin50>;
TYPED_TEST_SUITE(ProbeLattice, WidePrecisions, testing::PrecisionName);

TYPED_TEST(ProbeLattice, MatchesTheExactStrainedLattice) {
  using T = TypeParam;
  using R = bin50;
  const T radius = T(1) / 1000, k = T(100000000), e = T(1) / 1000000;
  for (LatticeKind kind : {LatticeKind::fcc, LatticeKind::simple_cubic, LatticeKind::bcc})
    for (const char* relative : {"1e-4", "1e-3", "1e-2"}) {
      const T delta0 = from_decimal<T>(relative) * 2 * radius;
      const System<T> lattice = cubic_lattice(kind, 3, radius, delta0, T(2000));
      const ProbeSettings<T> settings{e, {T(1) / 1000000000, T(1) / 1000}};
      const ProbeResult<T> p = probe_moduli<PaperModel>(lattice, testing::paper_params<T>(), testing::paper_time_step<T>(), settings);
      const auto ref_kind = kind == LatticeKind::fcc   ? reference::CubicLattice::fcc
                            : kind == LatticeKind::bcc ? reference::CubicLattice::bcc
                                                       : reference::CubicLattice::simple_cubic;
      const auto sigma0 = reference::strained_lattice_stress<R>(ref_kind, R(radius), R(k), R(delta0), R(0), {R(0), R(0), R(0)});
      const double L = double(lattice.box.edges().x());
      const double bound = 16 * double(std::numeric_limits<T>::epsilon()) * (L / double(delta0)) * double(sigma0[0][0]) / double(e);
      EXPECT_EQ(p.base_relaxation.steps, 0u);
      for (ProbeMode mode : probe_modes) {
        const auto& m = p.modes[static_cast<int>(mode)];
        EXPECT_EQ(m.relaxation.steps, 0u) << "a strained lattice is already in equilibrium";
        EXPECT_EQ(m.opened + m.closed, 0u);
        const Vec3<T> d = probe_direction<T>(mode);
        const auto sigma = reference::strained_lattice_stress<R>(ref_kind, R(radius), R(k), R(delta0), R(e), {R(d[0]), R(d[1]), R(d[2])});
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) {
            const double exact = double((sigma[a][b] - sigma0[a][b]) / R(e));
            EXPECT_NEAR(double(m.d_stress(a, b)), exact, bound)
                << (kind == LatticeKind::fcc ? "fcc" : kind == LatticeKind::bcc ? "bcc" : "sc") << " overlap " << relative << " " << probe_mode_name(mode)
                << " component " << a << b;
          }
      }
    }
}

// ---------------------------------------------------------- random packing
Moduli<double> hessian() {
  Simulation<PaperModel, double> sim(testing::fixture_packing(), testing::paper_params<double>(),
                                     testing::paper_time_step<double>());
  const LinearResponse<double> r = linear_response<PaperModel>(sim.system(), sim.cells(), sim.params());
  return moduli_from_responses(r.d_stress[0], r.d_stress[1]);
}

std::string label(const char* what, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%s %g", what, value);
  return text;
}

std::array<double, 4> as_array(const Moduli<double>& m) { return {m.B, m.A1, m.A2, m.G}; }
constexpr const char* names[] = {"B", "A1", "A2", "G"};
const double k_star = 5e10;

void print(const char* label, const Moduli<double>& m) {
  std::printf("  %-28s B/k* %.9f  A1/k* %.9f  A2/k* %.9f  G/k* %.9f\n", label, m.B / k_star, m.A1 / k_star, m.A2 / k_star, m.G / k_star);
}

// The relaxation error of one probe (as in test_fire_vs_damped.cpp): a
// state relaxed to r_F <= tau has displacements of about tau <delta> left,
// so its stress is off by about tau |sigma|; a modulus is
// (sigma_probe - sigma_base) / e, so it is off by up to 2 tau |sigma| / e.
double relaxation_bound(double e, double tau, const Mat3<double>& stress) { return 2 * tau * stress.norm() / std::abs(e); }

struct Probed {
  std::array<double, 4> m;
  std::size_t changed;  // contacts opened or closed, both modes
  Mat3<double> base_stress;
};

Probed probed(double e, double tau) {
  const ProbeResult<double> p = probe_moduli<PaperModel>(testing::fixture_packing(), testing::paper_params<double>(),
                                                         testing::paper_time_step<double>(), ProbeSettings<double>{e, {tau, 1e-2}});
  EXPECT_TRUE(p.relaxed()) << "amplitude " << e << ", tau " << tau;
  return {as_array(p.moduli), p.modes[0].opened + p.modes[0].closed + p.modes[1].opened + p.modes[1].closed, p.base_stress};
}

// Where no contact opens or closes, the probe response is a smooth function
// of the amplitude: M(e) = M_t + c1 e + c2 e^2 + c3 e^3 + ..., M_t the
// tangent (Hessian) moduli.  The mean of +-e is M_t + c2 e^2 + O(e^4), of
// +-2e M_t + 4 c2 e^2 + O(e^4), so Richardson's combination
//   M_R = (4 mean(+-e) - mean(+-2e)) / 3 = M_t + O(e^4)
// equals the tangent up to the relaxation errors, (4/3) r(e) + (1/3) r(2e)
// = 1.5 r(e) with r the bound above.  (The O(e^4) term is negligible: the
// series is in e / e_c, e_c the strain at which the first contact would
// open or close, and no contact changes at 2e.)  Each one-sided probe lies
// within its first-order term |M+ - M-|/2, the second-order term
// |mean(+-e) - M_t| and r(e) of the tangent.
TEST(ProbeRandomPacking, PlusAndMinusStepsAgreeWithTheHessianWhereNoContactChanges) {
  const double e = 1e-6, tau = 1e-10;
  const Probed plus = probed(e, tau), minus = probed(-e, tau), plus2 = probed(2 * e, tau), minus2 = probed(-2 * e, tau);
  const auto tangent = as_array(hessian());
  ASSERT_EQ(plus.changed + minus.changed + plus2.changed + minus2.changed, 0u) << "the claim is for probes that change no contact";
  const double r = relaxation_bound(e, tau, plus.base_stress);
  for (int k = 0; k < 4; ++k) {
    const double mean1 = (plus.m[k] + minus.m[k]) / 2, mean2 = (plus2.m[k] + minus2.m[k]) / 2;
    const double richardson = (4 * mean1 - mean2) / 3;
    const double first_order = std::abs(plus.m[k] - minus.m[k]) / 2, second_order = std::abs(mean1 - tangent[k]);
    std::printf("  %-2s  +e %.9f  -e %.9f  Richardson %.9f  hessian %.9f  (k*)  relaxation bound %.1e\n", names[k], plus.m[k] / k_star,
                minus.m[k] / k_star, richardson / k_star, tangent[k] / k_star, r / k_star);
    EXPECT_NEAR(richardson, tangent[k], 1.5 * r) << names[k];
    EXPECT_NEAR(plus.m[k], tangent[k], first_order + second_order + r) << names[k];
    EXPECT_NEAR(minus.m[k], tangent[k], first_order + second_order + r) << names[k];
  }
}

// Over the documented range of amplitudes (docs/model.md, "Probes"), 1e-7
// to 1e-5, the secant error is the Taylor series above: predicted from the
// probes at +-e0 = 1e-6 as M_t + (e / e0) (M+ - M-)/2, plus a second-order
// term of at most (e / e0)^2 (|mean(+-e0) - M_t| + r(e0)).  The prediction's
// own relaxation error is (e / e0) r(e0), the probe's r(e): at 1e-7 the
// relaxation error (~ tau sigma / e) dominates, at 1e-5 the first-order
// secant term (above 1e-5 contacts start to open).
TEST(ProbeRandomPacking, DoesNotDependOnTheAmplitudeOverTheDocumentedRange) {
  const double e0 = 1e-6, tau = 1e-10;
  const auto tangent = as_array(hessian());
  const Probed plus = probed(e0, tau), minus = probed(-e0, tau);
  const double r0 = relaxation_bound(e0, tau, plus.base_stress);
  for (double e : {1e-7, 1e-5}) {
    const Probed at = probed(e, tau);
    print(label("amplitude", e).c_str(), {at.m[0], at.m[1], at.m[2], at.m[3]});
    std::printf("    contacts changed: %zu\n", at.changed);
    ASSERT_EQ(at.changed, 0u);
    const double x = e / e0;
    for (int k = 0; k < 4; ++k) {
      const double predicted = tangent[k] + x * (plus.m[k] - minus.m[k]) / 2;
      const double second_order = x * x * (std::abs((plus.m[k] + minus.m[k]) / 2 - tangent[k]) + r0);
      EXPECT_NEAR(at.m[k], predicted, second_order + x * r0 + relaxation_bound(e, tau, at.base_stress)) << names[k] << " at amplitude " << e;
    }
  }
}

// The relaxation criterion: tau from 1e-9 to 1e-11 at e = 1e-6 moves the
// moduli by no more than the two probes' relaxation bounds.
TEST(ProbeRandomPacking, DoesNotDependOnTheRelaxationCriterion) {
  const double e = 1e-6;
  const Probed reference = probed(e, 1e-10);
  for (double tau : {1e-9, 1e-11}) {
    const Probed at = probed(e, tau);
    print(label("tau", tau).c_str(), {at.m[0], at.m[1], at.m[2], at.m[3]});
    const double bound = relaxation_bound(e, tau, at.base_stress) + relaxation_bound(e, 1e-10, reference.base_stress);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(at.m[k], reference.m[k], bound) << names[k] << " at tau " << tau;
  }
}

// An isotropically prepared packing is elastically isotropic up to its
// finite size: the cross moduli A1, A2 vanish for an isotropic medium, and in
// a sample of N_c contacts the orientation averages that make up the
// stiffness fluctuate by about 1/sqrt(N_c) (4.3 % for the 535 contacts here).
// Bound: |A1|, |A2| <= 0.1 B, about two such fluctuations.  (The Hessian
// route, which the tests above show equal to the probe route here.)
TEST(ProbeRandomPacking, CrossModuliOfAnIsotropicPackingAreSmall) {
  const Moduli<double> m = hessian();
  print("Hessian route", m);
  EXPECT_LT(std::abs(m.A1), 0.1 * m.B);
  EXPECT_LT(std::abs(m.A2), 0.1 * m.B);
  EXPECT_GT(m.G, 0) << "a jammed packing resists shear";
}

}  // namespace test_probe_route
}  // namespace veridem
