// Cross moduli that are not zero: an FCC lattice under a finite,
// volume-conserving pure-shear pre-strain (box strain -s (1, 0, -1): x
// compressed, z extended for s > 0, the paper's axes) is anisotropic, so its
// A1, A2 and G differ from each other and from zero.  It is still a Bravais
// lattice, so it relaxes nothing, and both routes must reproduce the exact
// tangent moduli of reference/prestrained_lattice_moduli.hpp, (P1)-(P2).
// Each test also asserts that its tolerance is far below |A1 - A2|, |A1|,
// |A2|: a swap, a dropped factor or a sign error between them fails.
//
// Hessian route, round-off budget (as in test_lattice.cpp, with the
// pre-strain's extra rounding), u the unit round-off, L the edge, d_max and
// f_max the largest bond length and force, N_c contacts, Z = 2 N_c / N:
//   geometry   a position is m * step (rounded, <= u L/2), times exp(strain)
//              (exp within 2u, the product one more u): <= 4 u L per component;
//              the edge L0 exp(strain) <= 3 u L, the minimum-image shift and
//              the difference add <= 4 u L: each branch component <= 12 u L,
//              |l| <= 12 sqrt3 u L + 2 u d, delta adds u r.  Bound 24 u L, three
//              times the unstrained lattice's 8 u L (so its 6 L/d becomes 18 L/d).
//   affine     2 u S (N_c + 20 + 18 L/d_max),  S = N_c (k d_max^2 + 6 f_max d_max) / V
//   solve      |b_p| <= Z u k (Z d + 10 d + 65 L) per component (the geometry's
//              3 k |dl| <= 3 k 12 sqrt3 u L < 63 u k L), ||u||_2 <= sqrt(3N) |b_p| / mu_min,
//              and the stress gains 2 N_c (k d + 3 f) ||u||_2 / V (measured u).
//   reference  the closed form is evaluated in bin50 from the same T inputs
//              (radius, k, overlap, strain), so it adds nothing at double's or
//              float128's scale.
// Probe route: the probe (amplitude e) must equal the exact secant response
// of the strained lattice to round-off, 32 u (L / delta_min) |sigma|_max / e
// (test_probe_route.cpp's 16 u L/delta0 |sigma0| / e, doubled for the
// pre-strain's rounding), and the tangent moduli within that plus the
// secant's O(e) term |M_secant(e) - M_tangent|, computed exactly by the
// reference.  The relaxation bound is zero: the lattice is in equilibrium
// before and after the step and the probe takes no relaxation step (asserted).
#include "veridem/contact/model.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/lattice/lattice.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include "reference/lattice_modes.hpp"
#include "reference/prestrained_lattice_moduli.hpp"
#include "support/packing.hpp"
#include "support/precisions.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

namespace veridem {
namespace test_prestrained_lattice {

using Spring = SpringModel;
using R = bin50;

struct PrestrainCase {
  const char* overlap;  // delta0 / 2R at zero strain
  const char* shear;    // s: box strain -s (1, 0, -1)
};
// Every bond keeps overlapping: the most stretched bonds grow by about
// s d / 2 (n.Dn = -1/2), below delta0 (asserted through the contact count).
constexpr PrestrainCase cases[] = {{"0.005", "0.004"}, {"0.05", "0.02"}, {"0.05", "-0.02"}};

template <class T> T radius() { return T(1) / 1000; }
template <class T> T stiffness() { return T(100000000); }
template <class T> double unit_roundoff() { return double(std::numeric_limits<T>::epsilon()) / 2; }

template <class T> struct Prestrained {
  System<T> system;
  T overlap, shear;
  std::array<R, 3> eps0;  // the reference's compression-positive strain, from the T value of the box strain
};

template <class T> Prestrained<T> prestrained_fcc(const PrestrainCase& c, int cells) {
  const T overlap = from_decimal<T>(c.overlap) * 2 * radius<T>(), s = from_decimal<T>(c.shear);
  const Vec3<T> box_strain(-s, T(0), s);
  System<T> sys = prestrained_lattice(cubic_lattice(LatticeKind::fcc, cells, radius<T>(), overlap, T(2000)), box_strain);
  return {std::move(sys), overlap, s, {R(-box_strain[0]), R(-box_strain[1]), R(-box_strain[2])}};
}

template <class T> reference::LatticeModuli<R> exact_tangent(const Prestrained<T>& p) {
  return reference::prestrained_lattice_moduli(reference::CubicLattice::fcc, R(radius<T>()), R(stiffness<T>()), R(p.overlap), p.eps0);
}

// Differences are taken in bin50, before any conversion to double.
template <class T> std::array<R, 4> as_array(const Moduli<T>& m) { return {R(m.B), R(m.A1), R(m.A2), R(m.G)}; }
std::array<R, 4> as_array(const reference::LatticeModuli<R>& m) { return {m.B, m.A1, m.A2, m.G}; }
double difference(const R& a, const R& b) { return double(R(a - b)); }
constexpr const char* names[] = {"B", "A1", "A2", "G"};

// The tolerance must be able to tell A1 from A2, from -A2 and from zero.
void expect_discriminating(const reference::LatticeModuli<R>& exact, double tolerance, const char* label) {
  const double a1 = double(exact.A1), a2 = double(exact.A2);
  EXPECT_LT(100 * tolerance, std::min({std::abs(a1), std::abs(a2), std::abs(a1 - a2), std::abs(a1 + a2)})) << label;
}

template <class T> typename Spring::template Params<T> spring_params() {
  typename Spring::template Params<T> p;
  std::get<0>(p.contact.of_effect).k = stiffness<T>();
  return p;
}

// min |eigenvalue| of the reduced stiffness matrix, in double (an amplification factor only).
template <class T> double smallest_stiffness(const ContactNetwork<T>& net) {
  const SparseMatrixOf<T> h = reduced_hessian(net);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(h.rows(), h.cols());
  for (int col = 0; col < h.outerSize(); ++col)
    for (typename SparseMatrixOf<T>::InnerIterator it(h, col); it; ++it) dense(it.row(), col) = double(it.value());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense, Eigen::EigenvaluesOnly).eigenvalues().cwiseAbs().minCoeff();
}

template <class T> class PrestrainedLattice : public ::testing::Test {};
using Precisions = ::testing::Types<double, float128, bin50>;
TYPED_TEST_SUITE(PrestrainedLattice, Precisions, testing::PrecisionName);

TYPED_TEST(PrestrainedLattice, HessianRouteGivesTheExactAnisotropicModuli) {
  using T = TypeParam;
  for (const PrestrainCase& c : cases) {
    const Prestrained<T> p = prestrained_fcc<T>(c, 2);
    CellList<T> cells;
    cells.build(p.system, radius<T>());
    const auto params = spring_params<T>();
    const ContactNetwork<T> net = contact_network<Spring>(p.system, cells, params);
    ASSERT_EQ(net.contacts.size(), 6 * p.system.particles.size()) << "every nearest-neighbour bond still overlaps";
    const LinearResponse<T> r = linear_response<Spring>(p.system, cells, params);
    const auto got = as_array(moduli_from_responses(r.d_stress[0], r.d_stress[1]));
    const auto exact_m = exact_tangent(p);
    const auto exact = as_array(exact_m);

    double d_max = 0, f_max = 0;
    for (const auto& contact : net.contacts) {
      d_max = std::max(d_max, double(contact.distance));
      f_max = std::max(f_max, double(contact.force));
    }
    const double u = unit_roundoff<T>(), k = double(stiffness<T>()), V = double(net.volume), L = double(p.system.box.edges().maxCoeff());
    const double n = double(net.particles), nc = double(net.contacts.size()), z = 2 * nc / n;
    const double S = nc * (k * d_max * d_max + 6 * f_max * d_max) / V;
    const double affine_bound = 2 * u * S * (nc + 20 + 18 * L / d_max);
    const double load_bound = z * u * k * (z * d_max + 10 * d_max + 65 * L);
    const double u_bound = std::sqrt(3 * n) * load_bound / smallest_stiffness(net);
    double u_norm = 0;
    for (const auto& mode : r.non_affine) {
      double sum = 0;
      for (const Vec3<T>& x : mode) sum += double(x.squaredNorm());
      u_norm = std::max(u_norm, std::sqrt(sum));
    }
    EXPECT_LE(u_norm, u_bound) << c.overlap << " " << c.shear;
    const double tolerance = affine_bound + 2 * nc * (k * d_max + 3 * f_max) * u_norm / V;
    double worst = 0;
    for (int m = 0; m < 4; ++m) {
      EXPECT_NEAR(difference(got[m], exact[m]), 0, tolerance) << names[m] << " overlap " << c.overlap << " shear " << c.shear;
      worst = std::max(worst, std::abs(difference(got[m], exact[m])));
    }
    expect_discriminating(exact_m, tolerance, c.shear);
    // The inertia of the simulator's Hessian against the Fourier count (reference/lattice_modes.hpp):
    // the pre-strained FCC lattices here stay stable.
    const auto modes = reference::lattice_mode_count(reference::CubicLattice::fcc, R(radius<T>()), R(stiffness<T>()), R(p.overlap),
                                                     p.eps0, 2, R("1e-20"));
    EXPECT_EQ(modes.zero, 0);
    EXPECT_EQ(modes.negative, 0);
    EXPECT_EQ(r.unstable_modes, std::size_t(modes.negative));
    const double k_star = k / (2 * double(radius<T>()));
    std::printf("[measured] %s overlap %s shear %s: exact B/k* %.9f A1/k* %.9f A2/k* %.9f G/k* %.9f; "
                "max error %.3g Pa = %.2g of the bound (%.3g Pa), ||u|| %.2g of its bound\n",
                std::string(precision_name<T>()).c_str(), c.overlap, c.shear, double(exact[0]) / k_star, double(exact[1]) / k_star,
                double(exact[2]) / k_star, double(exact[3]) / k_star, worst, worst / tolerance, tolerance, u_norm / u_bound);
  }
}

TYPED_TEST(PrestrainedLattice, ProbeRouteGivesTheExactSecantAndTangentModuli) {
  using T = TypeParam;
  const T e = T(1) / 1000000;
  for (const PrestrainCase& c : cases) {
    const Prestrained<T> p = prestrained_fcc<T>(c, 3);
    const ProbeSettings<T> settings{e, {T(1) / 1000000000, T(1) / 1000}};
    const ProbeResult<T> probe = probe_moduli<PaperModel>(p.system, testing::paper_params<T>(), testing::paper_time_step<T>(), settings);
    EXPECT_EQ(probe.base_relaxation.steps, 0u);
    for (const auto& m : probe.modes) {
      EXPECT_EQ(m.relaxation.steps, 0u) << "a strained lattice is already in equilibrium";
      EXPECT_EQ(m.opened + m.closed, 0u);
    }
    EXPECT_EQ(probe.base_contacts, 6 * p.system.particles.size());

    const auto kind = reference::CubicLattice::fcc;
    const R rr(radius<T>()), kr(stiffness<T>()), delta0(p.overlap), er(e);
    const auto sigma0 = reference::lattice_stress_at_strain(kind, rr, kr, delta0, p.eps0);
    double sigma_max = 0;
    for (const auto& row : sigma0)
      for (const R& x : row) sigma_max = std::max(sigma_max, std::abs(double(x)));
    const double delta_min = double(reference::min_overlap(kind, rr, delta0, p.eps0));
    const double L = double(p.system.box.edges().maxCoeff());
    const double bound = 32 * unit_roundoff<T>() * (L / delta_min) * sigma_max / double(e);
    // every stress component against the exact secant
    for (ProbeMode mode : probe_modes) {
      const Vec3<T> d = probe_direction<T>(mode);
      const auto secant = reference::secant_stress_response(kind, rr, kr, delta0, p.eps0, {R(d[0]), R(d[1]), R(d[2])}, er);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          EXPECT_NEAR(difference(R(probe.modes[static_cast<int>(mode)].d_stress(a, b)), secant[a][b]), 0, bound)
              << c.overlap << " " << c.shear << " " << probe_mode_name(mode) << " " << a << b;
    }
    // the moduli against the tangent: each is a combination of entries with
    // coefficients summing to <= 1 in magnitude, so round-off <= bound
    const auto tangent_m = exact_tangent(p);
    const auto tangent = as_array(tangent_m);
    const auto secant = as_array(reference::prestrained_lattice_secant_moduli(kind, rr, kr, delta0, p.eps0, er));
    const auto got = as_array(probe.moduli);
    double worst_secant_term = 0, worst_probe = 0, worst_vs_secant = 0;
    for (int m = 0; m < 4; ++m) {
      const double secant_term = std::abs(difference(secant[m], tangent[m]));  // the probe's O(e) term
      worst_secant_term = std::max(worst_secant_term, secant_term);
      worst_probe = std::max(worst_probe, std::abs(difference(got[m], tangent[m])));
      worst_vs_secant = std::max(worst_vs_secant, std::abs(difference(got[m], secant[m])));
      EXPECT_NEAR(difference(got[m], tangent[m]), 0, secant_term + bound) << names[m] << " overlap " << c.overlap << " shear " << c.shear;
    }
    expect_discriminating(tangent_m, worst_secant_term + bound, c.shear);
    const double k_star = double(stiffness<T>()) / (2 * double(radius<T>()));
    std::printf("[measured] %s overlap %s shear %s: probe A1/k* %.9f A2/k* %.9f G/k* %.9f; "
                "O(e) term %.2g k*, max |probe - tangent| %.2g k*, max |probe - exact secant| %.2g k* = %.2g of the round-off bound\n",
                std::string(precision_name<T>()).c_str(), c.overlap, c.shear, double(got[1]) / k_star, double(got[2]) / k_star,
                double(got[3]) / k_star, worst_secant_term / k_star, worst_probe / k_star, worst_vs_secant / k_star, worst_vs_secant / bound);
  }
}

}  // namespace test_prestrained_lattice
}  // namespace veridem
