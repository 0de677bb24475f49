// The probe route (moduli/probe.hpp): against the exact strained lattice,
// against the Hessian route on a random packing, and its independence of
// the probe amplitude, the sign of the step and the relaxation criterion.
#include "reference/strained_lattice.hpp"
#include "support/packing.hpp"
#include "support/precisions.hpp"
#include "veridem/io/state_reader.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/protocol/lattice.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace veridem {
namespace {

using testing::PaperModel;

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
  for (LatticeKind kind : {LatticeKind::fcc, LatticeKind::simple_cubic})
    for (const char* relative : {"1e-4", "1e-3", "1e-2"}) {
      const T delta0 = from_decimal<T>(relative) * 2 * radius;
      const System<T> lattice = cubic_lattice(kind, 3, radius, delta0, T(2000));
      const ProbeSettings<T> settings{e, {T(1) / 1000000000, T(1) / 1000}};
      const ProbeResult<T> p = probe_moduli<PaperModel>(lattice, testing::paper_params<T>(), testing::paper_time_step<T>(), settings);
      const auto ref_kind = kind == LatticeKind::fcc ? reference::CubicLattice::fcc : reference::CubicLattice::simple_cubic;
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
                << (kind == LatticeKind::fcc ? "fcc" : "sc") << " overlap " << relative << " " << probe_mode_name(mode)
                << " component " << a << b;
          }
      }
    }
}

// ---------------------------------------------------------- random packing
// The packing of the ctest fixture moduli_packing: 128 spheres at volume
// fraction 0.75 (tests/moduli/packing-128.toml), relaxed to r_F <= 1e-11.
const System<double>& packing() {
  static const System<double> s = read_state<double>(VERIDEM_PACKING_FILE);
  return s;
}

Moduli<double> probe(double amplitude, double tau, std::array<std::size_t, 2>* changed = nullptr) {
  const ProbeSettings<double> settings{amplitude, {tau, 1e-2}};
  const ProbeResult<double> p = probe_moduli<PaperModel>(packing(), testing::paper_params<double>(), testing::paper_time_step<double>(), settings);
  EXPECT_TRUE(p.relaxed()) << "amplitude " << amplitude << ", tau " << tau;
  if (changed)
    for (int k = 0; k < 2; ++k) (*changed)[k] = p.modes[k].opened + p.modes[k].closed;
  return p.moduli;
}

Moduli<double> hessian() {
  Simulation<PaperModel, double> sim(packing(), testing::paper_params<double>(), testing::paper_time_step<double>());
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

// Where no contact opens or closes, the probe response is a smooth function
// of the amplitude e: M(+-e) = M_tangent +- c e + O(e^2) + relaxation error.
// So (i) the mean of +e and -e must equal the Hessian's tangent moduli to
// O(e^2) and (ii) each one to within the measured first-order term |M+ - M-|/2,
// both up to the relaxation error.  That error is estimated from the data:
// relaxation converges linearly in tau (r_F ~ residual displacement), so
// the error at tau is about |M(10 tau) - M(tau)| / 9.  The factor 3 on the
// estimate allows for its own uncertainty (an estimate from two points).
TEST(ProbeRandomPacking, PlusAndMinusStepsAgreeWithTheHessianWhereNoContactChanges) {
  const double e = 1e-6, tau = 1e-10;
  std::array<std::size_t, 2> changed_plus{}, changed_minus{};
  const auto plus = as_array(probe(e, tau, &changed_plus));
  const auto minus = as_array(probe(-e, tau, &changed_minus));
  const auto coarse = as_array(probe(e, 10 * tau));
  const auto tangent = as_array(hessian());
  ASSERT_EQ(changed_plus[0] + changed_plus[1] + changed_minus[0] + changed_minus[1], 0u)
      << "the claim is for probes that change no contact";
  for (int k = 0; k < 4; ++k) {
    const double relaxation = 3 * std::abs(coarse[k] - plus[k]) / 9;
    const double first_order = std::abs(plus[k] - minus[k]) / 2;
    std::printf("  %-2s  +e %.9f  -e %.9f  hessian %.9f  (k*)  relaxation error ~ %.1e  first-order term %.1e\n", names[k],
                plus[k] / k_star, minus[k] / k_star, tangent[k] / k_star, relaxation / k_star, first_order / k_star);
    EXPECT_NEAR((plus[k] + minus[k]) / 2, tangent[k], relaxation) << names[k];
    EXPECT_NEAR(plus[k], tangent[k], first_order + relaxation) << names[k];
    EXPECT_NEAR(minus[k], tangent[k], first_order + relaxation) << names[k];
  }
}

// The documented range of amplitudes (docs/model.md, "Probes"): from 1e-7
// to 1e-5 the moduli agree with the tangent (Hessian) moduli to 1e-4 B,
// i.e. to four significant digits of B.  That is a specification of the
// probe route's precision, not a derived bound; the deviations are printed.
// Below 1e-7 the relaxation error (~ tau sigma / e) grows; above 1e-5
// contacts start to open (this packing's weakest contacts carry overlaps of
// order 1e-5 of a diameter).
TEST(ProbeRandomPacking, DoesNotDependOnTheAmplitudeOverTheDocumentedRange) {
  const auto tangent = as_array(hessian());
  for (double e : {1e-7, 1e-5}) {  // 1e-6: the test above
    std::array<std::size_t, 2> changed{};
    const auto m = as_array(probe(e, 1e-10, &changed));
    print(label("amplitude", e).c_str(), {m[0], m[1], m[2], m[3]});
    std::printf("    contacts changed: volumetric %zu, deviatoric %zu\n", changed[0], changed[1]);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(m[k], tangent[k], 1e-4 * tangent[0]) << names[k] << " at amplitude " << e;
  }
}

// The same specification for the relaxation criterion: tau from 1e-9 to
// 1e-11 at e = 1e-6 changes the moduli by less than 1e-4 B.
TEST(ProbeRandomPacking, DoesNotDependOnTheRelaxationCriterion) {
  const auto tangent = as_array(hessian());
  for (double tau : {1e-9, 1e-11}) {
    const auto m = as_array(probe(1e-6, tau));
    print(label("tau", tau).c_str(), {m[0], m[1], m[2], m[3]});
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(m[k], tangent[k], 1e-4 * tangent[0]) << names[k] << " at tau " << tau;
  }
}

// An isotropically prepared packing is elastically isotropic up to its
// finite size: the cross moduli A1, A2 vanish for an isotropic medium, and in
// a sample of N_c contacts the orientation averages that make up the
// stiffness fluctuate by about 1/sqrt(N_c) (4.3 % for the 532 contacts here).
// Bound: |A1|, |A2| <= 0.1 B, about two such fluctuations.  (The Hessian
// route, which the tests above show equal to the probe route here.)
TEST(ProbeRandomPacking, CrossModuliOfAnIsotropicPackingAreSmall) {
  const Moduli<double> m = hessian();
  print("Hessian route", m);
  EXPECT_LT(std::abs(m.A1), 0.1 * m.B);
  EXPECT_LT(std::abs(m.A2), 0.1 * m.B);
  EXPECT_GT(m.G, 0) << "a jammed packing resists shear";
}

}  // namespace
}  // namespace veridem
