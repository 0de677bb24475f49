// The Hessian route with the Hertzian spring (contact/effects/hertz_spring.hpp)
// on ideal pre-compressed FCC lattices against the closed forms of
// reference/hertz_lattice.hpp, in double, float128 and bin50: the route takes
// each contact's stiffness and force from the law (moduli/contact_network.hpp),
// so a law whose stiffness grows with the overlap is handled by the same code.
//
// Round-off budget (u the unit round-off, L the box edge, d the centre
// distance, N_c the contacts): every overlap is off by at most 8 u L
// (test_lattice.cpp, "geometry"), so the relative error of the stiffness
// (proportional to delta^(1/2)) is at most 4 u L / delta and of the force
// (delta^(3/2)) 12 u L / delta; the affine sums add N_c + 20 roundings
// (test_lattice.cpp, "affine"), and the closed form in 50 digits adds nothing.
// The non-affine solve has a zero load up to round-off (an FCC lattice
// relaxes nothing), its contribution is of the same order as the sums'.
// Tolerance: u (12 L / delta + 2 (N_c + 20)) B, for each of B, G, A1, A2.
#include "reference/hertz_lattice.hpp"
#include "reference/real.hpp"
#include "support/precisions.hpp"
#include "veridem/contact/effect_list.hpp"
#include "veridem/contact/model_parameters.hpp"
#include "veridem/lattice/lattice.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace veridem {
namespace test_hertz_lattice {

using Hertz = HertzModel;

template <class T> class HertzLattice : public ::testing::Test {};
using Precisions = ::testing::Types<double, float128, bin50>;
TYPED_TEST_SUITE(HertzLattice, Precisions, testing::PrecisionName);

TYPED_TEST(HertzLattice, HessianRouteGivesTheClosedForms) {
  using T = TypeParam;
  using reference::Real;
  const T radius = T(1) / 1000, modulus = T(10000000000), density = T(2000);  // E* = 1e10 Pa
  for (int m : {4, 3, 2}) {  // delta / d = 10^-m
    T x = 1;
    for (int i = 0; i < m; ++i) x /= 10;
    const T overlap = 2 * radius * x / (1 + x);
    const System<T> s = cubic_lattice(LatticeKind::fcc, 2, radius, overlap, density);
    CellList<T> cells;
    cells.build(s, radius);
    const auto params = model_parameters<Hertz, T>([&](std::string_view, std::string_view) { return modulus; });
    const Moduli<T> got = hessian_moduli<Hertz>(s, cells, params);
    // the closed form from the same decimal inputs, in 50 digits
    Real X = 1;
    for (int i = 0; i < m; ++i) X /= 10;
    const Real R = Real(1) / 1000, delta = 2 * R * X / (1 + X);
    const reference::FccModuli<Real> exact = reference::hertz_fcc_moduli(R, delta, Real(10000000000));
    const double u = double(eps<T>()) / 2, L = double(s.box.edges().x()), B = double(exact.B);
    const double contacts = 6.0 * double(s.particles.size());
    const double tolerance = u * (12 * L / double(delta) + 2 * (contacts + 20)) * B;
    EXPECT_LE(std::abs(double(Real(got.B) - exact.B)), tolerance) << "B, 10^-" << m;
    EXPECT_LE(std::abs(double(Real(got.G) - exact.G)), tolerance) << "G, 10^-" << m;
    EXPECT_LE(std::abs(double(got.A1)), tolerance) << "A1, 10^-" << m;
    EXPECT_LE(std::abs(double(got.A2)), tolerance) << "A2, 10^-" << m;
    std::printf("[measured] %s Hertz FCC delta/d = 1e-%d: B/E* = %.10g, G/E* = %.10g, |error| / tolerance B %.3g, G %.3g\n",
                std::string(precision_name<T>()).c_str(), m, double(exact.B) / 1e10, double(exact.G) / 1e10,
                std::abs(double(Real(got.B) - exact.B)) / tolerance, std::abs(double(Real(got.G) - exact.G)) / tolerance);
  }
}

}  // namespace test_hertz_lattice
}  // namespace veridem
