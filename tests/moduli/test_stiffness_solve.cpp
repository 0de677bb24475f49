// The solve routes of the Hessian route (moduli/stiffness_solve.hpp): CHOLMOD
// in double and mixed-precision refinement in the wider precisions agree
// with the independent full-precision LDL^T to round-off times the
// condition, and an ill-conditioned matrix takes the fallback.
#include "moduli/fixture_packing.hpp"
#include "support/packing.hpp"
#include "support/precisions.hpp"
#include "veridem/moduli/linear_response.hpp"
#include "veridem/protocol/compiled_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>

namespace veridem {
namespace test_stiffness_solve {

template <class T> struct Problem {
  SparseMatrixOf<T> h;  // the reduced Hessian (LR4, LR6)
  VectorOf<T> b;        // the volumetric probe's load (LR5)
};

template <class T> Problem<T> packing_problem() {
  const System<T> s = widen<T>(testing::fixture_packing());
  Simulation<PaperModel, T> sim(s, testing::paper_params<T>(), testing::paper_time_step<T>());
  const ContactNetwork<T> net = contact_network<PaperModel>(sim.system(), sim.cells(), sim.params());
  VectorOf<T> b = affine_force_change(net, probe_direction<T>(ProbeMode::volumetric)).tail(3 * (net.particles - 1));
  return {reduced_hessian(net), b};
}

// The smallest eigenvalue of the (double) Hessian by inverse iteration with the
// LDL^T factor: 50 iterations of a Rayleigh quotient, which converges to
// lambda_min from above; the bounds below use lambda_min / 2 for its error.
double smallest_eigenvalue(const SparseMatrixOf<double>& h) {
  StiffnessSolver<double> solver(h, true);
  Eigen::VectorXd v = Eigen::VectorXd::Ones(h.rows()).normalized();
  double lambda = 0;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd w = solver.solve(v);
    lambda = v.dot(v) / v.dot(w);
    v = w.normalized();
  }
  return lambda;
}

// Forward error from residuals.  For H symmetric positive definite and any u,
// u - u* = H^-1 (b - H u) exactly, so |u1 - u2| <= (|r1| + |r2|) / lambda_min
// (2-norms): the round-off of each solve times the condition, with the
// residuals r measured, not assumed.  The residuals are computed in bin50 (the
// inputs widen exactly), whose own round-off is at most
// (m + 1) eps_50 (|H| |u| + |b|) per component (stiffness_solve.hpp), m the
// most entries in a row; that is added, and lambda_min is halved (above).
template <class T> double agreement_bound(const Problem<T>& p, const VectorOf<T>& u1, const VectorOf<T>& u2, double lambda_min) {
  using R = bin50;
  const SparseMatrixOf<R> h = p.h.template cast<R>();
  const VectorOf<R> b = p.b.template cast<R>();
  const auto residual = [&](const VectorOf<T>& u) { return double((b - h * u.template cast<R>()).norm()); };
  double m = 0;
  for (int c = 0; c < h.outerSize(); ++c) m = std::max(m, double(h.outerIndexPtr()[c + 1] - h.outerIndexPtr()[c]));
  const double floor = (m + 1) * double(std::numeric_limits<R>::epsilon()) *
                       (double((h.cwiseAbs() * u1.template cast<R>().cwiseAbs()).norm()) + double(b.norm()));
  return (residual(u1) + residual(u2) + 2 * floor) / (lambda_min / 2);
}

TEST(StiffnessSolve, CholmodAgreesWithTheLdltFallbackInDouble) {
  const Problem<double> p = packing_problem<double>();
  StiffnessSolver<double> fast(p.h), fallback(p.h, true);
  ASSERT_EQ(fast.route(), SolveRoute::cholmod);
  ASSERT_EQ(fallback.route(), SolveRoute::ldlt);
  const Eigen::VectorXd u1 = fast.solve(p.b), u2 = fallback.solve(p.b);
  const double lambda_min = smallest_eigenvalue(p.h);
  const double bound = agreement_bound(p, u1, u2, lambda_min);
  std::printf("  n = %ld, lambda_min %.3e, |u_cholmod - u_ldlt| = %.2e, bound %.2e, |u| = %.2e\n", static_cast<long>(p.h.rows()),
              lambda_min, (u1 - u2).norm(), bound, u1.norm());
  EXPECT_LE((u1 - u2).norm(), bound);
  EXPECT_EQ(fast.negative_pivots(), 0u);
  EXPECT_EQ(fallback.negative_pivots(), 0u);
}

// In the wide precisions the refined solution agrees with the full-precision
// factorisation to that precision's round-off times the condition (the same
// bound, now with residuals of order (m + 1) eps_T |H| |u|).
template <class T> class StiffnessSolveWide : public ::testing::Test {};
using Wide = ::testing::Types<long double, float128, bin50>;
TYPED_TEST_SUITE(StiffnessSolveWide, Wide, testing::PrecisionName);

TYPED_TEST(StiffnessSolveWide, RefinementAgreesWithTheFullPrecisionLdlt) {
  using T = TypeParam;
  const Problem<T> p = packing_problem<T>();
  StiffnessSolver<T> refined(p.h), full(p.h, true);
  ASSERT_EQ(refined.route(), SolveRoute::refined);
  const VectorOf<T> u1 = refined.solve(p.b), u2 = full.solve(p.b);
  ASSERT_EQ(refined.route(), SolveRoute::refined) << "refinement stalled on a well-conditioned matrix";
  EXPECT_GE(refined.refinement_steps(), 1u);
  const double lambda_min = smallest_eigenvalue(p.h.template cast<double>());
  const double bound = agreement_bound(p, u1, u2, lambda_min);
  const double difference = double((u1 - u2).norm());
  std::printf("  %s: %zu refinement steps, |u_refined - u_ldlt| = %.2e, bound %.2e, |u| = %.2e\n", std::string(precision_name<T>()).c_str(),
              refined.refinement_steps(), difference, bound, double(u1.norm()));
  EXPECT_LE(difference, bound);
}

// Fallback: H = L L^T with L lower bidiagonal, L_kk = 1, L_k,k-1 = a,
// a = 10^4 + 1/3, n = 3, exact in bin50: positive definite with pivots 1,
// 1, 1, but cond_inf(H) = 1.0e24 (computed exactly in rational arithmetic).
// In double, H_22 = a^2 + 1 ~ 1e8 is rounded by ~1e-8, so the second pivot
// is 1 +- 3e-8, and L_32^2 = a^2 / d_2 carries that error times a^2 = 1e8
// into the third pivot: 1 +- 3, no longer reliably positive.  The double
// factor is unusable and the solver must take the full-precision LDL^T.
// (A factor that survives this is usually good enough to refine; the stall
// branch has its own test below.)  Its error: backward stable with
// |Delta H| <= (3n + 1) eps |L||D||L^T| = 10 eps H (all entries positive), so |u - u*|_inf <=
// 10 eps_50 cond_inf(H) |u*|_inf ~ 5.3e-26 (eps_50 = 2^-167 ~ 5.3e-51), and
// the 2-norm of 3 such components is below 1e-25.
TEST(StiffnessSolve, IllConditionedInDoubleFallsBackToFullPrecision) {
  using T = bin50;
  const T a = T(10000) + T(1) / 3;
  SparseMatrixOf<T> h(3, 3);
  const std::vector<Eigen::Triplet<T>> entries{{0, 0, T(1)}, {1, 0, a},         {0, 1, a}, {1, 1, a * a + 1},
                                               {2, 1, a},    {1, 2, a},         {2, 2, a * a + 1}};
  h.setFromTriplets(entries.begin(), entries.end());
  const VectorOf<T> exact = VectorOf<T>::Ones(3);
  const VectorOf<T> b = h * exact;
  StiffnessSolver<T> solver(h);
  EXPECT_EQ(solver.route(), SolveRoute::ldlt) << "double is too ill-conditioned for this matrix";
  const VectorOf<T> u = solver.solve(b);
  EXPECT_LE(double((u - exact).norm()), 1e-25);
}

// Refinement stalls: H = R diag(1, mu) R^T, R the rotation with cos = 3/5,
// sin = 4/5, mu = 1.5e-16, so cond_2(H) = 1/mu = 6.7e15.  Its double Cholesky
// passes both tests of the constructor: the pivots are p1 = c^2 + mu s^2 =
// 0.36 and p2 = det/p1 = mu/p1 = 4.2e-16, a ratio p2/p1 = 1.2e-15 above
// n eps_double = 4.4e-16.  But rounding H to double moves its small
// eigenvalue by up to ~eps_double |H| ~ 1e-16, the size of mu itself, so each
// refinement step multiplies the error by about |mu_double - mu| / mu_double
// = O(1): the backward error does not halve, and the solver must give up the
// double factor for the full-precision LDL^T (the route is `refined` before
// the solve and `ldlt` after; nothing else changes it).  Found by scanning
// mu: 1e-16 to 2e-16 stall, 6e-17 fails the pivot test, 3e-16 and above
// refine to bin50.  Error of the LDL^T, as above: |L||D||L^T| = |H| (all
// entries positive), so |Delta H|_inf <= 7 eps_50 |H|_inf = 4.2e-50, and with
// |H^-1|_inf = 1.12 / mu = 7.5e15 the error is <= 3.1e-34 per component, plus
// as much again for the round-off of b = H u*; bound 1e-33 in the 2-norm.
TEST(StiffnessSolve, StalledRefinementFallsBackToFullPrecision) {
  using T = bin50;
  const T c = T(3) / 5, s = T(4) / 5, mu = from_decimal<T>("1.5e-16");
  const T off = c * s * (1 - mu);
  SparseMatrixOf<T> h(2, 2);
  const std::vector<Eigen::Triplet<T>> entries{{0, 0, c * c + mu * s * s}, {1, 0, off}, {0, 1, off}, {1, 1, s * s + mu * c * c}};
  h.setFromTriplets(entries.begin(), entries.end());
  const VectorOf<T> exact = VectorOf<T>::Ones(2);
  StiffnessSolver<T> solver(h);
  ASSERT_EQ(solver.route(), SolveRoute::refined) << "the double factor should pass the definiteness and pivot tests";
  const VectorOf<T> u = solver.solve(h * exact);
  EXPECT_EQ(solver.route(), SolveRoute::ldlt) << "refinement should have stalled";
  EXPECT_LE(double((u - exact).norm()), 1e-33);
}

// A matrix singular in double but not in bin50 (H_22 - 1 = 1e-30 is lost in
// double): the double Cholesky meets a zero pivot, so the solver takes the
// full-precision route at once; with cond(H) ~ 4 / 1e-30 its error is at
// most 7 eps_50 cond(H) ~ 1.4e-19 (as above); bound 1e-18.
TEST(StiffnessSolve, SingularInDoubleIsSolvedInFullPrecision) {
  using T = bin50;
  const T delta = from_decimal<T>("1e-30");
  SparseMatrixOf<T> h(2, 2);
  const std::vector<Eigen::Triplet<T>> entries{{0, 0, T(1)}, {1, 0, T(1)}, {0, 1, T(1)}, {1, 1, 1 + delta}};
  h.setFromTriplets(entries.begin(), entries.end());
  const VectorOf<T> exact = VectorOf<T>::Ones(2);
  StiffnessSolver<T> solver(h);
  EXPECT_EQ(solver.route(), SolveRoute::ldlt);
  EXPECT_LE(double((solver.solve(h * exact) - exact).norm()), 1e-18);
}

}  // namespace test_stiffness_solve
}  // namespace veridem
