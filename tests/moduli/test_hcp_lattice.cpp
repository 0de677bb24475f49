// The Hessian route on the ideal HCP lattice (lattice/hcp_lattice.hpp)
// against reference/hcp_lattice_moduli.hpp: the first lattice whose
// relaxation is not zero.  B, A1 = A2 = 0 are affine; G relaxes by the
// uniform shift w of the B sublattice against A, (H1)-(H3), which the
// non-affine solution must reproduce sphere by sphere.
//
// Round-off budget: test_lattice.cpp's, with two changes.  Positions are
// x a + basis (a, sqrt3 a, c rounded once each, products and sums: <= 4 u L
// per component, against 1/2 u L there), so the geometry bound grows from
// 8 u L to 24 u L (test_prestrained_lattice.cpp's) and with it the affine
// term's 6 L/d to 18 L/d and the load's 11 L to 65 L.  And the load b is not
// zero: u is O(d) per unit e.  The displacement error ||u - w|| is measured
// against the exact w and checked against an a-priori bound (below); the
// stress tolerance uses the measured error, as test_lattice.cpp uses the
// measured ||u||.
#include "veridem/contact/model.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/moduli/probe.hpp"
#include "veridem/lattice/hcp_lattice.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include "reference/hcp_lattice_moduli.hpp"
#include "support/packing.hpp"
#include "support/precisions.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

namespace veridem {
namespace test_hcp_lattice {

using Spring = SpringModel;
using R = bin50;

template <class T> T radius() { return T(1) / 1000; }
template <class T> T stiffness() { return T(100000000); }
template <class T> double unit_roundoff() { return double(std::numeric_limits<T>::epsilon()) / 2; }

template <class T> typename Spring::template Params<T> spring_params() {
  typename Spring::template Params<T> p;
  std::get<0>(p.contact.of_effect).k = stiffness<T>();
  return p;
}

template <class T> double smallest_stiffness(const ContactNetwork<T>& net) {
  const SparseMatrixOf<T> h = reduced_hessian(net);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(h.rows(), h.cols());
  for (int col = 0; col < h.outerSize(); ++col)
    for (typename SparseMatrixOf<T>::InnerIterator it(h, col); it; ++it) dense(it.row(), col) = double(it.value());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense, Eigen::EigenvaluesOnly).eigenvalues().cwiseAbs().minCoeff();
}

template <class T> class HcpLattice : public ::testing::Test {};
using Precisions = ::testing::Types<double, float128, bin50>;
TYPED_TEST_SUITE(HcpLattice, Precisions, testing::PrecisionName);

TYPED_TEST(HcpLattice, HessianRouteGivesTheRelaxedClosedForms) {
  using T = TypeParam;
  const int cells = 3;  // 108 spheres, edges (3a, 3 sqrt3 a, 3c) > 4r
  for (const char* relative : {"0.001", "0.01", "0.05"}) {
    const T overlap = from_decimal<T>(relative) * 2 * radius<T>();
    const System<T> s = hcp_lattice(cells, radius<T>(), overlap, T(2000));
    CellList<T> cell_list;
    cell_list.build(s, radius<T>());
    const auto params = spring_params<T>();
    const ContactNetwork<T> net = contact_network<Spring>(s, cell_list, params);
    ASSERT_EQ(net.contacts.size(), 6 * s.particles.size()) << "12 neighbours per sphere, nothing else";
    ASSERT_EQ(net.rattlers, 0u);
    const LinearResponse<T> r = linear_response<Spring>(s, cell_list, params);
    EXPECT_EQ(r.unstable_modes, 0u) << "close-packed: stable with central springs";
    const Moduli<T> got = moduli_from_responses(r.d_stress[0], r.d_stress[1]);
    const auto exact = reference::hcp_lattice_moduli(R(radius<T>()), R(stiffness<T>()), R(overlap));
    const auto dev = reference::hcp_stress_response(R(radius<T>()), R(stiffness<T>()), R(overlap),
                                                    reference::as_real<R>(reference::deviatoric_direction));

    // the non-affine displacement: u_A = 0 (particle 0, an A sphere, is pinned), u_B = w
    double u_size = 0;
    for (int a = 0; a < 3; ++a) u_size = std::max(u_size, std::abs(double(dev.w[a])));
    double u_error = 0, u_volumetric = 0;
    for (std::size_t p = 0; p < s.particles.size(); ++p) {
      const bool b_layer = (p % 4) >= 2;  // hcp_lattice's basis order: A, A, B, B per cell
      for (int a = 0; a < 3; ++a) {
        const R expected = b_layer ? dev.w[a] : R(0);
        u_error = std::max(u_error, std::abs(double(R(r.non_affine[1][p][a]) - expected)));
        u_volumetric = std::max(u_volumetric, std::abs(double(r.non_affine[0][p][a])));
      }
    }
    const double u = unit_roundoff<T>(), k = double(stiffness<T>()), V = double(net.volume), L = double(s.box.edges().maxCoeff());
    const double d = double(2 * radius<T>() - overlap), f = k * double(overlap);
    const double n = double(net.particles), nc = double(net.contacts.size()), z = 2 * nc / n;
    const double S = nc * (k * d * d + 6 * f * d) / V;
    const double affine_bound = 2 * u * S * (nc + 20 + 18 * L / d);
    // A priori: the load and the matrix carry the geometry's error, per component
    // of b_p <= Z u k (Z d + 10 d + 65 L) (test_prestrained_lattice.cpp), and as much
    // again relative to |w| / d from H u; ||u - u_exact||_2 <= sqrt(3N) that / mu_min.
    const double mu_min = smallest_stiffness(net);
    const double u_bound = std::sqrt(3 * n) * z * u * k * (z * d + 10 * d + 65 * L) * (1 + u_size / d) / mu_min;
    EXPECT_LE(std::sqrt(3 * n) * u_error, u_bound) << relative;
    EXPECT_LE(std::sqrt(3 * n) * u_volumetric, u_bound) << "the volumetric probe relaxes nothing";
    // The stress: the affine round-off, the measured displacement error's effect
    // 2 N_c (k d + 3 f) ||u - w||_2 / V, and the rounding of the relaxation sum
    // itself, N_c terms <= (k d + 3 f) |w| with <= 20 roundings each.
    const double relaxation_bound =
        2 * nc * (k * d + 3 * f) * (std::sqrt(3 * n) * u_error + 20 * u * nc * u_size) / V;
    const double tolerance = affine_bound + relaxation_bound;
    const std::array<double, 4> errors = {double(R(got.B) - exact.relaxed.B), double(R(got.A1) - exact.relaxed.A1),
                                          double(R(got.A2) - exact.relaxed.A2), double(R(got.G) - exact.relaxed.G)};
    const char* names[] = {"B", "A1", "A2", "G"};
    double worst = 0;
    for (int m = 0; m < 4; ++m) {
      EXPECT_NEAR(errors[m], 0, tolerance) << names[m] << " overlap " << relative;
      worst = std::max(worst, std::abs(errors[m]));
    }
    // G's relaxation is far above the tolerance: an affine-only answer fails.
    EXPECT_LT(100 * tolerance, double(exact.affine.G - exact.relaxed.G));
    const double k_star = k / (2 * double(radius<T>()));
    std::printf("[measured] %s hcp overlap %s: G/k* %.9f (affine %.9f), B/k* %.9f; max moduli error %.3g Pa = %.2g of the bound; "
                "max |u - w| %.3g m = %.2g of its bound (|w| = %.3g m per unit e)\n",
                std::string(precision_name<T>()).c_str(), relative, double(exact.relaxed.G) / k_star, double(exact.affine.G) / k_star,
                double(exact.relaxed.B) / k_star, worst, worst / tolerance, u_error, u_error * std::sqrt(3 * n) / u_bound, u_size);
  }
}

// The probe route on HCP: the deviatoric step must relax (the B sublattice
// shifts) and the relaxed G must equal the closed form.  From probes at +-e:
//   M(+-e) = M_t +- c1 e + c2 e^2 + ...,  so  mean(+-e) = M_t + c2 e^2,
// with |c2 e^2| <= |M_t| (e / e_c)^2, e_c = delta0 / d the strain at which a
// contact would open (the series' radius), 1e-8 |M_t| at e = 1e-6, delta0/d
// ~ 0.01; plus the relaxation error of each probe, 2 tau |sigma| / e
// (test_probe_route.cpp).  B and A2 come from the volumetric step, which
// relaxes nothing (0 steps, asserted): there the secant is exact affine and
// its O(e) term is c1 e <= |M_t| e / e_c.  Double with the paper's damped
// relaxation, float128 with FIRE (tau scaled to its precision).
template <class T> void check_probe_on_hcp(const T& tau, RelaxationMethod method) {
  const T e = T(1) / 1000000, overlap = T(2) * radius<T>() / 100;
  const System<T> s = hcp_lattice(3, radius<T>(), overlap, T(2000));
  const auto exact = reference::hcp_lattice_moduli(R(radius<T>()), R(stiffness<T>()), R(overlap)).relaxed;
  const auto probe = [&](const T& amplitude) {
    return probe_moduli<PaperModel>(s, testing::paper_params<T>(), testing::paper_time_step<T>(),
                                             ProbeSettings<T>{amplitude, {tau, T(1) / 100, method}});
  };
  const ProbeResult<T> plus = probe(e), minus = probe(-e);
  for (const ProbeResult<T>* p : {&plus, &minus}) {
    ASSERT_TRUE(p->relaxed());
    EXPECT_EQ(p->base_relaxation.steps, 0u);
    EXPECT_EQ(p->modes[0].relaxation.steps, 0u) << "the volumetric step relaxes nothing";
    EXPECT_GT(p->modes[1].relaxation.steps, 0u) << "the deviatoric step must relax";
    EXPECT_EQ(p->modes[0].opened + p->modes[0].closed + p->modes[1].opened + p->modes[1].closed, 0u);
  }
  const double d = double(2 * radius<T>() - overlap), e_c = double(overlap) / d, x = double(e) / e_c;
  const double relaxation = 2 * double(tau) * double(plus.base_stress.norm()) / double(e);
  const double k_star = double(stiffness<T>()) / (2 * double(radius<T>()));
  const std::array<double, 4> mean = {double((plus.moduli.B + minus.moduli.B) / 2), double((plus.moduli.A1 + minus.moduli.A1) / 2),
                                      double((plus.moduli.A2 + minus.moduli.A2) / 2), double((plus.moduli.G + minus.moduli.G) / 2)};
  const std::array<double, 4> tangent = {double(exact.B), double(exact.A1), double(exact.A2), double(exact.G)};
  const char* names[] = {"B", "A1", "A2", "G"};
  for (int m = 0; m < 4; ++m) {
    const double tolerance = double(exact.B) * x * x + relaxation;  // |M_t| <= B here (B > G > |A1|, |A2|)
    EXPECT_NEAR(mean[m], tangent[m], tolerance) << names[m];
    std::printf("[measured] %s hcp probe %s: mean(+-e) %.10f  exact %.10f  (k*), |diff| %.2g of the tolerance %.2g k*\n",
                std::string(precision_name<T>()).c_str(), names[m], mean[m] / k_star, tangent[m] / k_star,
                std::abs(mean[m] - tangent[m]) / tolerance, tolerance / k_star);
  }
  // the relaxation matters: the affine G is 100 tolerances away
  const auto affine = reference::hcp_lattice_moduli(R(radius<T>()), R(stiffness<T>()), R(overlap)).affine;
  EXPECT_GT(double(affine.G - exact.G), 100 * (double(exact.B) * x * x + relaxation));
  // B and A2 from the unrelaxed volumetric step: each probe within c1 e of the tangent
  for (const ProbeResult<T>* p : {&plus, &minus}) {
    EXPECT_NEAR(double(p->moduli.B), double(exact.B), double(exact.B) * x);
    EXPECT_NEAR(double(p->moduli.A2), double(exact.A2), double(exact.B) * x);
  }
}

TEST(HcpProbe, DampedProbeRelaxesToTheClosedFormsInDouble) { check_probe_on_hcp<double>(1e-10, RelaxationMethod::damped); }
TEST(HcpProbe, FireProbeRelaxesToTheClosedFormsInFloat128) {
  check_probe_on_hcp<float128>(float128(1e-20), RelaxationMethod::fire);
}

}  // namespace test_hcp_lattice
}  // namespace veridem
