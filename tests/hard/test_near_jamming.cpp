// Near jamming: tiny stresses, and where double's round-off floor lies.
//
// An FCC lattice whose contacts overlap by delta0 = 10^-m of the diameter
// is a packing at the edge of jamming: its pressure is proportional to
// delta0, and at delta0 = 0 it has none.  Probed with an amplitude
// e = delta0 / (100 d) (every contact keeps overlapping, none opens or
// closes), its B and G must equal the exact secant response of
// reference/strained_lattice.hpp, to the probe's round-off bound of
// tests/moduli/test_probe_route.cpp (ProbeLattice):
//   |d_sigma - exact| <= 16 u' (L / delta0) |sigma0| / e,   u' = eps of T,
// because every overlap 2R - |l| is computed from positions of size L and
// so carries an absolute error of a few eps L, which is relative eps L/delta0
// for the force.  With |sigma0| / (e B) of about 100 here, the relative
// error of a modulus is bounded by about 1600 eps L / delta0: double (eps
// 2.2e-16, L = 8.5 mm) reaches 1 % at delta0 / d of about 1e-10, float128
// (eps 1.9e-34) and bin50 (eps 1.7e-49) never come near it in this range.
//
// The relaxation criterion (unbalanced force ratio <= tau) meets the same
// floor: in equilibrium a lattice's net forces are round-off, eps L k in
// size, against contact forces k delta0, so the ratio is about eps L /
// delta0 and a precision whose floor is above tau cannot certify
// equilibrium.  Where it cannot, the probe must say so (relaxed() false)
// and its moduli are not asserted; the test requires that double can at
// delta0 / d = 1e-6 and that the wide precisions can everywhere here, and
// that no precision says it did where its floor is ten times above tau
// (double from delta0 / d = 1e-8 on).
#include "reference/strained_lattice.hpp"
#include "support/packing.hpp"
#include "support/precisions.hpp"
#include "veridem/lattice/lattice.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

namespace veridem {
namespace test_near_jamming {

template <class T> class NearJamming : public ::testing::Test {};
using FloorPrecisions = ::testing::Types<double, float128, bin50>;
TYPED_TEST_SUITE(NearJamming, FloorPrecisions, testing::PrecisionName);

TYPED_TEST(NearJamming, ProbesMatchTheExactLatticeAboveTheRoundOffFloor) {
  using T = TypeParam;
  using R = bin50;
  const T radius = T(1) / 1000, k = T(100000000), tau = T(1) / 1000000000;
  for (int m : {6, 8, 10, 12}) {
    const T relative = from_decimal<T>("1e-" + std::to_string(m)), delta0 = relative * 2 * radius;
    const T e = relative / 100;
    const System<T> lattice = cubic_lattice(LatticeKind::fcc, 3, radius, delta0, T(2000));
    const ProbeSettings<T> settings{e, {tau, T(1) / 100000}};
    const ProbeResult<T> p = probe_moduli<PaperModel>(lattice, testing::paper_params<T>(), testing::paper_time_step<T>(), settings);
    const auto sigma0 = reference::strained_lattice_stress<R>(reference::CubicLattice::fcc, R(radius), R(k), R(delta0), R(0),
                                                               {R(0), R(0), R(0)});
    auto exact_response = [&](ProbeMode mode) {
      const Vec3<T> d = probe_direction<T>(mode);
      const auto s = reference::strained_lattice_stress<R>(reference::CubicLattice::fcc, R(radius), R(k), R(delta0), R(e),
                                                           {R(d[0]), R(d[1]), R(d[2])});
      Mat3<R> response;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) response(a, b) = (s[a][b] - sigma0[a][b]) / R(e);
      return response;
    };
    const Moduli<R> exact = moduli_from_responses(exact_response(ProbeMode::volumetric), exact_response(ProbeMode::deviatoric));
    const double L = double(lattice.box.edges().x());
    const double entry_bound = 16 * double(std::numeric_limits<T>::epsilon()) * (L / double(delta0)) *
                               double(sigma0[0][0]) / double(e);
    // B = tr / 9 and G = (xx - zz) / 2 of the responses: each within one entry's bound
    const double error_B = std::abs(double(R(p.moduli.B) - exact.B)), error_G = std::abs(double(R(p.moduli.G) - exact.G));
    std::printf("%-8s delta0/d 1e-%-2d  P/k* %.3e  relaxed %-3s (steps %zu)  |dB|/B %.2e  |dG|/G %.2e  bound %.2e\n",
                precision_name<T>().data(), m, double(sigma0[0][0]) / 5e10, p.relaxed() ? "yes" : "no",
                p.base_relaxation.steps + p.modes[0].relaxation.steps + p.modes[1].relaxation.steps,
                error_B / double(exact.B), error_G / double(exact.G), entry_bound / double(exact.B));
    for (const auto& mode : p.modes) EXPECT_EQ(mode.opened + mode.closed, 0u) << "the amplitude keeps every contact";
    const bool wide = std::numeric_limits<T>::digits > 100;
    if (wide || m == 6) {
      EXPECT_TRUE(p.relaxed()) << "delta0/d 1e-" << m;
    }
    // r_F of the lattice in exact equilibrium, once its positions are rounded: about eps L / delta0 (the
    // net force's round-off eps L k, of order one contact's, against contact forces k delta0).  Ten times
    // above tau, no relaxation can meet the criterion, and the probe must say so.
    const double floor = double(std::numeric_limits<T>::epsilon()) * L / double(delta0);
    if (floor > 10 * double(tau)) {
      EXPECT_FALSE(p.relaxed()) << "delta0/d 1e-" << m << ": reported relaxed below its round-off floor " << floor;
    }
    if (!p.relaxed()) continue;  // the floor is above tau: said, not asserted
    EXPECT_LE(error_B, entry_bound) << "delta0/d 1e-" << m;
    EXPECT_LE(error_G, entry_bound) << "delta0/d 1e-" << m;
  }
}

}  // namespace test_near_jamming
}  // namespace veridem
