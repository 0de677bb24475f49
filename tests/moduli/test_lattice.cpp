// The Hessian route on ideal pre-compressed cubic lattices against the exact
// constants of reference/lattice_elastic_constants.hpp: B = K, G = C11 - C12,
// A1 = A2 = 0, in double, float128 and bin50 (moduli.hpp's conventions), for
// FCC, SC and BCC; and the unstable-mode count against the Fourier count of
// reference/lattice_modes.hpp (SC and BCC are unstable with central springs).
// A Bravais lattice relaxes nothing (every particle is a centre of inversion,
// so the affine load (LR5) cancels pairwise), so the relaxed response must be
// the affine one and the non-affine displacements must vanish to round-off.
//
// Round-off budget, eps the precision's unit round-off, N particles, N_c
// contacts, Z = 2 N_c / N, d the centre distance, f = k delta, L the edge:
//   geometry   every position is m * step, one rounding: off by <= eps L / 2
//              per component, so each branch vector by <= 2 eps L per component
//              (two positions, the difference, the minimum-image shift) and
//              |l| by <= 2 sqrt3 eps L + 2 eps d (norm and square root);
//              delta = 2r - |l| adds eps r.  Bound: |delta - overlap| <= 8 eps L.
//   affine     each d_stress entry sums N_c terms bounded by (k d^2 + 6 f d)/V
//              (|n_a|, |d_a| <= 1; the stress terms 2 sigma and 3 sigma bound
//              the rest), each from <= 20 roundings and perturbed relatively
//              by the geometry error <= 6 eps L / d; the sum adds N_c roundings:
//              error <= eps S (N_c + 20 + 6 L/d),  S = N_c (k d^2 + 6 f d) / V,
//              and as much again for the closed form (doubled below).
//   solve      b is zero exactly, so computed b_p is round-off: Z terms of size
//              <= k d (||K|| = k, |a| <= d), each off by <= 10 eps k d plus the
//              geometry's 3 k |dl| <= 6 sqrt3 eps k L, summed with Z roundings:
//              |b_p| <= Z eps k (Z d + 10 d + 11 L) per component.  Then
//              ||u||_2 <= ||b||_2 / mu_min, mu_min = min |eigenvalue| of H_rr
//              (computed below in double), and each d_stress entry gains
//              <= (1/V) sum_c (k d + 3 f) |w_c| <= 2 N_c (k d + 3 f) ||u||_2 / V;
//              the tolerance uses the measured ||u||_2, itself checked against
//              the a-priori bound.
//   moduli     B = tr/9, G = (xx - zz)/2, A1 = tr/(3 sqrt3), A2 = (xx - zz)/(2 sqrt3)
//              are each off by at most one entry's bound (plus 10 eps of the
//              closed form's value, included in the affine term).
#include "veridem/contact/effects/linear_spring.hpp"
#include "veridem/contact/model.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/lattice/lattice.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include "reference/lattice_elastic_constants.hpp"
#include "reference/lattice_modes.hpp"
#include "reference/real.hpp"
#include "support/precisions.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace test_lattice {

using namespace veridem;
using Spring = SpringModel;

struct LatticeCase {
  LatticeKind kind;
  int cells;  // the smallest legal box: FCC 2 (L = 2 sqrt2 d), SC 3 (L = 3 d), BCC 2 (L = 4 d / sqrt3), all > 4 r
  const char* name;
  std::size_t contacts_per_particle;  // half the shell: 6, 3, 4
  reference::CubicLattice reference_kind;
};
constexpr LatticeCase lattice_cases[] = {{LatticeKind::fcc, 2, "FCC", 6, reference::CubicLattice::fcc},
                                         {LatticeKind::simple_cubic, 3, "SC", 3, reference::CubicLattice::simple_cubic},
                                         {LatticeKind::bcc, 2, "BCC", 4, reference::CubicLattice::bcc}};
constexpr int overlap_exponents[] = {4, 3, 2};  // delta / d = 10^-m

template <class T> T radius() { return T(1) / 1000; }
template <class T> T stiffness() { return T(100000000); }
template <class T> T density() { return T(2000); }

// delta with delta / d = 10^-m, d = 2r - delta:  delta = 2r x / (1 + x).
template <class T> T overlap_for(int m) {
  T x = 1;
  for (int i = 0; i < m; ++i) x /= 10;
  return 2 * radius<T>() * x / (1 + x);
}

template <class T> System<T> lattice(const LatticeCase& c, int m) {
  return cubic_lattice(c.kind, c.cells, radius<T>(), overlap_for<T>(m), density<T>());
}

template <class T> typename Spring::template Params<T> spring_params() {
  typename Spring::template Params<T> p;
  std::get<0>(p.contact.of_effect).k = stiffness<T>();
  return p;
}

template <class T> double unit_roundoff() { return double(std::numeric_limits<T>::epsilon()) / 2; }

// min |eigenvalue| of the reduced stiffness matrix, in double (an amplification factor only).
template <class T> double smallest_stiffness(const ContactNetwork<T>& net) {
  const SparseMatrixOf<T> h = reduced_hessian(net);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(h.rows(), h.cols());
  for (int col = 0; col < h.outerSize(); ++col)
    for (typename SparseMatrixOf<T>::InnerIterator it(h, col); it; ++it) dense(it.row(), col) = double(it.value());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense, Eigen::EigenvaluesOnly).eigenvalues().cwiseAbs().minCoeff();
}

template <class T> class LatticeRoute : public ::testing::Test {};
using Precisions = ::testing::Types<double, float128, bin50>;
TYPED_TEST_SUITE(LatticeRoute, Precisions, veridem::testing::PrecisionName);

TYPED_TEST(LatticeRoute, GeometryIsIdeal) {
  using T = TypeParam;
  for (const LatticeCase& c : lattice_cases)
    for (int m : overlap_exponents) {
      const System<T> s = lattice<T>(c, m);
      CellList<T> cells;
      cells.build(s, radius<T>());
      const T overlap = overlap_for<T>(m);
      const double L = double(s.box.edges().x());
      std::size_t contacts = 0;
      double worst = 0;
      for_each_contact<Spring>(s, cells, spring_params<T>(), [&](std::size_t, std::size_t, const Vec3<T>&,
                                                                 const PairGeometry<T>& g, const T&) {
        ++contacts;
        worst = std::max(worst, std::abs(double(g.overlap - overlap)));
      });
      for (std::size_t i = 0; i < s.particles.size(); ++i) {
        for (int a = 0; a < 3; ++a) EXPECT_TRUE(s.particles.position[i][a] >= 0 && s.particles.position[i][a] < s.box.edges()[a]);
        EXPECT_TRUE(s.particles.velocity[i].isZero());
        EXPECT_EQ(s.particles.mass[i], sphere_volume(radius<T>()) * density<T>());
      }
      EXPECT_EQ(contacts, c.contacts_per_particle * s.particles.size()) << c.name << " 10^-" << m;
      const double tolerance = 8 * unit_roundoff<T>() * L;  // header: geometry
      EXPECT_LE(worst, tolerance) << c.name << " 10^-" << m;
      std::printf("[measured] %s %s delta/d = 1e-%d: %zu contacts, max |delta - overlap| / eps L = %.3g\n",
                  std::string(precision_name<T>()).c_str(), c.name, m, contacts, worst / (unit_roundoff<T>() * L));
    }
}

TYPED_TEST(LatticeRoute, ModuliEqualTheClosedForms) {
  using T = TypeParam;
  using std::sqrt;
  for (const LatticeCase& c : lattice_cases)
    for (int m : overlap_exponents) {
      const System<T> s = lattice<T>(c, m);
      CellList<T> cells;
      cells.build(s, radius<T>());
      const auto p = spring_params<T>();
      const LinearResponse<T> r = linear_response<Spring>(s, cells, p);
      const Moduli<T> got = moduli_from_responses(r.d_stress[0], r.d_stress[1]);
      const T overlap = overlap_for<T>(m);
      const auto exact = c.kind == LatticeKind::fcc ? reference::fcc_elastic_constants(radius<T>(), stiffness<T>(), overlap)
                         : c.kind == LatticeKind::bcc
                             ? reference::bcc_elastic_constants(radius<T>(), stiffness<T>(), overlap)
                             : reference::simple_cubic_elastic_constants(radius<T>(), stiffness<T>(), overlap);

      const ContactNetwork<T> net = contact_network<Spring>(s, cells, p);
      const double eps = unit_roundoff<T>(), k = double(stiffness<T>()), V = double(net.volume);
      const double d = double(2 * radius<T>() - overlap), f = k * double(overlap), L = double(s.box.edges().x());
      const double n = double(net.particles), nc = double(net.contacts.size()), z = 2 * nc / n;
      const double S = nc * (k * d * d + 6 * f * d) / V;
      const double affine_bound = 2 * eps * S * (nc + 20 + 6 * L / d);
      const double load_bound = z * eps * k * (z * d + 10 * d + 11 * L);  // per component of b_p
      const double mu_min = smallest_stiffness(net);
      const double u_bound = std::sqrt(3 * n) * load_bound / mu_min;     // ||u||_2
      double u_norm = 0;  // the larger ||u||_2 of the two modes
      for (const auto& mode : r.non_affine) {
        double sum = 0;
        for (const Vec3<T>& u : mode) sum += double(u.squaredNorm());
        u_norm = std::max(u_norm, std::sqrt(sum));
      }
      EXPECT_LE(u_norm, u_bound) << c.name << " 10^-" << m;
      // The measured u bounds its own stress contribution (header: solve).
      const double tolerance = affine_bound + 2 * nc * (k * d + 3 * f) * u_norm / V;
      EXPECT_EQ(r.rattlers, 0u);
      EXPECT_EQ(r.contacts, net.contacts.size());
      EXPECT_NEAR(double(got.B - exact.K), 0, tolerance) << c.name << " 10^-" << m;
      EXPECT_NEAR(double(got.G - (exact.C11 - exact.C12)), 0, tolerance) << c.name << " 10^-" << m;
      EXPECT_NEAR(double(got.A1), 0, tolerance) << c.name << " 10^-" << m;
      EXPECT_NEAR(double(got.A2), 0, tolerance) << c.name << " 10^-" << m;
      // FCC is stable (C44 > 0).  SC's loaded springs buckle transversally: its
      // Hessian is diagonal in Fourier space, lambda_a(q) = 2k c_a - 2(f/d)(c_b + c_c)
      // with c = 1 - cos(q d) in {0, 3/2, 3/2} for n = 3, negative exactly when
      // c_a = 0 and (c_b, c_c) != 0: 3 (n^2 - 1) = 24 unstable modes (x < 1/2).
      // BCC: for q along a face diagonal, e.g. q ~ (1, 1, 0), only the two bonds
      // (1, 1, +-1) have a phase, and the polarisation (1, -1, 0), normal to both,
      // feels only their pre-stress: -2 (f/d) (1 - cos q.l) < 0, one unstable mode
      // per nonzero class of each of the 6 face-diagonal families, 6 (n - 1).
      // All three against the Fourier count of reference/lattice_modes.hpp (no
      // zero eigenvalue there: the network is rigid, only unstable).
      const auto modes = reference::lattice_mode_count(c.reference_kind, reference::Real(radius<T>()), reference::Real(stiffness<T>()),
                                                       reference::Real(overlap), {}, c.cells, reference::Real("1e-20"));
      EXPECT_EQ(modes.zero, 0);
      EXPECT_EQ(r.unstable_modes, std::size_t(modes.negative)) << c.name;
      if (c.kind == LatticeKind::fcc) EXPECT_EQ(r.unstable_modes, 0u);
      else if (c.kind == LatticeKind::bcc) EXPECT_EQ(r.unstable_modes, std::size_t(6 * (c.cells - 1)));
      else EXPECT_EQ(r.unstable_modes, std::size_t(3 * (c.cells * c.cells - 1)));

      const double scale = double(exact.K);
      const double worst = std::max({std::abs(double(got.B - exact.K)), std::abs(double(got.G - (exact.C11 - exact.C12))),
                                     std::abs(double(got.A1)), std::abs(double(got.A2))});
      std::printf("[measured] %s %s delta/d = 1e-%d: max |moduli error| / K = %.3g (%.3g eps, %.2g of the bound), "
                  "||u|| = %.3g m (%.2g of its bound), mu_min/k = %.3g, unstable modes %zu, residual %.3g\n",
                  std::string(precision_name<T>()).c_str(), c.name, m, worst / scale, worst / scale / eps,
                  worst / tolerance, u_norm, u_norm / u_bound, mu_min / k, r.unstable_modes, double(r.residual));
    }
}

// Two FCC slabs separated by an empty layer (gap a = sqrt2 d > 2r, so no
// contact across it; every particle keeps >= 8 contacts, so none is a
// rattler): one slab can translate against the other, a floppy mode beyond
// the global translations, and the route must refuse instead of solving.
TEST(Lattice, RefusesAFloppyNetwork) {
  const double r = 1e-3;
  System<double> whole = cubic_lattice<double>(LatticeKind::fcc, 4, r, 2e-5, 2000);
  const double layer = whole.box.edges().z() / 8;  // FCC layers at z = m a/2, m = 0 .. 7
  System<double> slabs;
  slabs.box = whole.box;
  for (std::size_t i = 0; i < whole.particles.size(); ++i) {
    const long m = std::lround(whole.particles.position[i].z() / layer);
    if (m == 3 || m == 7) continue;
    slabs.particles.position.push_back(whole.particles.position[i]);
    slabs.particles.velocity.push_back(whole.particles.velocity[i]);
    slabs.particles.radius.push_back(r);
    slabs.particles.mass.push_back(whole.particles.mass[i]);
  }
  CellList<double> cells;
  cells.build(slabs, r);
  EXPECT_EQ(remove_rattlers<Spring>(slabs, cells, spring_params<double>()).particles, slabs.particles.size());
  try {
    linear_response<Spring>(slabs, cells, spring_params<double>());
    FAIL() << "two free slabs were solved";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("floppy mode"), std::string::npos) << e.what();
    std::printf("[measured] two slabs: %s\n", e.what());
  }
}

TEST(Lattice, RefusesBoxesTheCellListCannotHandle) {
  const double r = 1e-3, delta = 2e-6;
  try {
    cubic_lattice<double>(LatticeKind::simple_cubic, 2, r, delta, 2000);
    FAIL() << "a 2-cell simple cubic box (L = 2 d < 4 r) was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("smallest legal cells_per_edge is 3"), std::string::npos) << e.what();
  }
  try {
    cubic_lattice<double>(LatticeKind::fcc, 1, r, delta, 2000);
    FAIL() << "a 1-cell FCC box (L = sqrt2 d < 4 r) was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("smallest legal cells_per_edge is 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cubic_lattice<double>(LatticeKind::fcc, 2, r, 0.0, 2000), std::invalid_argument);
}

}  // namespace test_lattice
