// The solve H_rr u = b of the linear-response route ((LR6) in
// linear_response.hpp): Eigen's sparse LDL^T with an approximate-minimum-
// degree ordering, P H_rr P^T = L D L^T, which compiles for every scalar
// type (no BLAS, no square root).
//
//   Singular matrix.  For H_rr positive semi-definite every pivot D_k is at
//   least lambda_min(H_rr), and a null vector makes one pivot zero in exact
//   arithmetic; in floating point that pivot is round-off of the order
//   n eps max|D|.  A pivot |D_k| <= n eps max|D| (n = rows) therefore means a
//   floppy mode beyond the 3 translations removed by pinning, and is refused
//   (it would also imply cond(H_rr) >= 1/(n eps) for a definite matrix).
//   Unstable modes.  Without pivoting D has the inertia of H_rr (Sylvester):
//   the number of negative pivots is the number of unstable modes (0 for a
//   stable packing; a compressed simple cubic lattice has some).
//   Residual.  The normwise backward error
//     eta = ||b - H u||_inf / (||H||_inf ||u||_inf + ||b||_inf)
//   is O(eps) for a stable factorisation; an indefinite matrix factorised
//   without pivoting can lose that, so eta > sqrt(eps) is refused.
#pragma once

#include "veridem/moduli/stiffness_matrix.hpp"

#include <Eigen/SparseCholesky>

#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace veridem {

template <class T> class StiffnessSolver {
 public:
  explicit StiffnessSolver(SparseMatrixOf<T> h) : h_(std::move(h)), h_norm_(infinity_norm(h_)) {
    ldlt_.compute(h_);
    const VectorOf<T> pivots = ldlt_.info() == Eigen::Success ? VectorOf<T>(ldlt_.vectorD()) : VectorOf<T>();
    const T largest = pivots.size() ? T(pivots.cwiseAbs().maxCoeff()) : T(0);
    const T smallest = pivots.size() ? T(pivots.cwiseAbs().minCoeff()) : T(0);
    const T limit = T(h_.rows()) * std::numeric_limits<T>::epsilon() * largest;
    if (ldlt_.info() != Eigen::Success || !(smallest > limit))
      throw std::runtime_error("linear_response: the stiffness matrix is singular (smallest pivot " + to_decimal(smallest) +
                               " <= n eps max|pivot| = " + to_decimal(limit) +
                               "): the contact network has a floppy mode beyond the 3 translations");
    for (Eigen::Index k = 0; k < pivots.size(); ++k) negative_pivots_ += pivots[k] < 0;
  }

  VectorOf<T> solve(const VectorOf<T>& b) const { return ldlt_.solve(b); }

  T backward_error(const VectorOf<T>& u, const VectorOf<T>& b) const {
    const VectorOf<T> r = b - h_ * u;
    const T scale = h_norm_ * max_abs(u) + max_abs(b);
    return scale > 0 ? T(max_abs(r) / scale) : T(0);
  }

  std::size_t negative_pivots() const { return negative_pivots_; }

 private:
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
  static T abs_of(const T& x) { return x < 0 ? T(-x) : x; }

  SparseMatrixOf<T> h_;
  T h_norm_;
  Eigen::SimplicialLDLT<SparseMatrixOf<T>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  std::size_t negative_pivots_ = 0;
};

}  // namespace veridem
