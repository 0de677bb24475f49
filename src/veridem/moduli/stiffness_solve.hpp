// The solve H_rr u = b of the linear-response route ((LR6) in
// linear_response.hpp), by one of three routes (docs/model.md, "The Hessian
// route"):
//
//   cholmod  T = double: CHOLMOD's supernodal Cholesky (cholmod_factor.hpp).
//   refined  T wider (or narrower) than double: the same double factor and
//            mixed-precision iterative refinement in T,
//              u <- u + F^-1 (b - H u),   residual and update in T,
//            until the backward error reaches the round-off of computing the
//            residual in T (below).
//   ldlt     the independent fallback, in T: Eigen's sparse LDL^T with an
//            approximate-minimum-degree ordering, P H_rr P^T = L D L^T, which
//            compiles for every scalar type (no BLAS, no square root).
//
// When the fast routes give way to ldlt:
//   - the double Cholesky stops at a non-positive pivot: H_rr is indefinite
//     (a state with unstable modes, which ldlt counts) or singular;
//   - its pivot ratio min/max is <= n eps_double: singular in double (the
//     same test as ldlt's below, which then decides in T);
//   - refinement stalls: the backward error fails to drop by a factor 2 in
//     one iteration.  Each iteration multiplies the error by about
//     cond(H) eps_double, so a stall means cond(H) eps_double is not small:
//     double is too ill-conditioned for this matrix.  (Once refinement
//     converges, cond(H) eps_double < 1, so rounding H to double, a change of
//     norm <= eps_double ||H||, cannot change its inertia (Weyl): a positive
//     definite double factor means no unstable mode in T either.)
//
//   Singular matrix (ldlt).  For H_rr positive semi-definite every pivot D_k
//   is at least lambda_min(H_rr), and a null vector makes one pivot zero in
//   exact arithmetic; in floating point that pivot is round-off of the order
//   n eps max|D|.  A pivot |D_k| <= n eps max|D| (n = rows) therefore means a
//   floppy mode beyond the 3 translations removed by pinning, and is refused
//   (it would also imply cond(H_rr) >= 1/(n eps) for a definite matrix).
//   Unstable modes.  Without pivoting D has the inertia of H_rr (Sylvester):
//   the number of negative pivots is the number of unstable modes (0 for a
//   stable packing; a compressed simple cubic lattice has some).
//   Residual.  The normwise backward error
//     eta = ||b - H u||_inf / (||H||_inf ||u||_inf + ||b||_inf)
//   is O(eps) for a stable factorisation; an indefinite matrix factorised
//   without pivoting can lose that, so eta > sqrt(eps) is refused
//   (linear_response.hpp).
//   Refinement target.  A residual computed in T is itself off by up to
//   gamma_{m+1} (|b| + |H| |u|) componentwise (Higham, Accuracy and Stability
//   of Numerical Algorithms, 2nd ed., eq. 3.4-3.5), m the most entries in a
//   row of H, so eta cannot be pushed reliably below (m + 1) eps_T: that is
//   where refinement stops.
#pragma once

#include "veridem/moduli/cholmod_factor.hpp"
#include "veridem/moduli/stiffness_matrix.hpp"

#include <Eigen/SparseCholesky>

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace veridem {

enum class SolveRoute { cholmod, refined, ldlt };

inline const char* solve_route_name(SolveRoute r) {
  return r == SolveRoute::cholmod ? "cholmod" : r == SolveRoute::refined ? "refined" : "ldlt";
}

// Eigen's SimplicialLDLT in T, refusing a singular matrix and counting negative pivots.
template <class T> class LdltFactor {
 public:
  explicit LdltFactor(const SparseMatrixOf<T>& h) {
    ldlt_.compute(h);
    const VectorOf<T> pivots = ldlt_.info() == Eigen::Success ? VectorOf<T>(ldlt_.vectorD()) : VectorOf<T>();
    const T largest = pivots.size() ? T(pivots.cwiseAbs().maxCoeff()) : T(0);
    const T smallest = pivots.size() ? T(pivots.cwiseAbs().minCoeff()) : T(0);
    const T limit = T(h.rows()) * std::numeric_limits<T>::epsilon() * largest;
    if (ldlt_.info() != Eigen::Success || !(smallest > limit))
      throw std::runtime_error("linear_response: the stiffness matrix is singular (smallest pivot " + to_decimal(smallest) +
                               " <= n eps max|pivot| = " + to_decimal(limit) +
                               "): the contact network has a floppy mode beyond the 3 translations");
    for (Eigen::Index k = 0; k < pivots.size(); ++k) negative_pivots_ += pivots[k] < 0;
  }
  VectorOf<T> solve(const VectorOf<T>& b) const { return ldlt_.solve(b); }
  std::size_t negative_pivots() const { return negative_pivots_; }

 private:
  Eigen::SimplicialLDLT<SparseMatrixOf<T>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  std::size_t negative_pivots_ = 0;
};

template <class T> class StiffnessSolver {
 public:
  // full_precision_only: skip the double factor (the independent route, for comparisons).
  explicit StiffnessSolver(SparseMatrixOf<T> h, bool full_precision_only = false)
      : h_(std::move(h)), h_norm_(infinity_norm(h_)), target_(T(most_entries_in_a_column(h_) + 1) * std::numeric_limits<T>::epsilon()) {
    if (!full_precision_only) {
      chol_.emplace(h_.template cast<double>());
      const double singular = double(h_.rows()) * std::numeric_limits<double>::epsilon();
      if (chol_->positive_definite() && chol_->pivot_ratio() > singular) {
        route_ = std::is_same_v<T, double> ? SolveRoute::cholmod : SolveRoute::refined;
        return;
      }
      chol_.reset();
    }
    fall_back();
  }

  VectorOf<T> solve(const VectorOf<T>& b) {
    if (route_ == SolveRoute::cholmod) {
      if constexpr (std::is_same_v<T, double>) return chol_->solve(b);
    }
    if (route_ == SolveRoute::refined) {
      if (std::optional<VectorOf<T>> u = refine(b)) return *u;
      chol_.reset();
      fall_back();
    }
    return ldlt_->solve(b);
  }

  T backward_error(const VectorOf<T>& u, const VectorOf<T>& b) const {
    const VectorOf<T> r = b - h_ * u;
    const T scale = h_norm_ * max_abs(u) + max_abs(b);
    return scale > 0 ? T(max_abs(r) / scale) : T(0);
  }

  std::size_t negative_pivots() const { return ldlt_ ? ldlt_->negative_pivots() : 0; }  // 0: positive definite
  SolveRoute route() const { return route_; }
  std::size_t refinement_steps() const { return refinement_steps_; }  // the most of any solve

 private:
  // Empty when refinement stalls (see the header comment).
  std::optional<VectorOf<T>> refine(const VectorOf<T>& b) {
    VectorOf<T> u = VectorOf<T>::Zero(b.size());
    T previous = std::numeric_limits<T>::infinity();
    for (std::size_t step = 1;; ++step) {
      const VectorOf<T> r = b - h_ * u;
      const Eigen::VectorXd update = chol_->solve(r.template cast<double>());
      u += update.template cast<T>();
      const T eta = backward_error(u, b);
      if (eta <= target_) {
        if (step > refinement_steps_) refinement_steps_ = step;
        return u;
      }
      if (!(eta <= previous / 2)) return std::nullopt;
      previous = eta;
    }
  }

  // Callers release the double factor first where one was made (resetting an
  // optional never engaged trips a GCC 12 false warning, docs/building.md).
  void fall_back() {
    ldlt_.emplace(h_);
    route_ = SolveRoute::ldlt;
  }

  static T max_abs(const VectorOf<T>& v) { return v.size() ? T(v.cwiseAbs().maxCoeff()) : T(0); }

  static T infinity_norm(const SparseMatrixOf<T>& h) {  // h is symmetric: column sums = row sums
    T norm = 0;
    for (int col = 0; col < h.outerSize(); ++col) {
      T sum = 0;
      for (typename SparseMatrixOf<T>::InnerIterator it(h, col); it; ++it) sum += abs_of(it.value());
      if (sum > norm) norm = sum;
    }
    return norm;
  }
  static Eigen::Index most_entries_in_a_column(const SparseMatrixOf<T>& h) {  // = in a row (symmetric)
    Eigen::Index most = 0;
    for (int col = 0; col < h.outerSize(); ++col) most = std::max<Eigen::Index>(most, h.outerIndexPtr()[col + 1] - h.outerIndexPtr()[col]);
    return most;
  }
  static T abs_of(const T& x) { return x < 0 ? T(-x) : x; }

  SparseMatrixOf<T> h_;
  T h_norm_, target_;
  SolveRoute route_ = SolveRoute::ldlt;
  std::optional<CholmodFactor> chol_;
  std::optional<LdltFactor<T>> ldlt_;
  std::size_t refinement_steps_ = 0;
};

}  // namespace veridem
