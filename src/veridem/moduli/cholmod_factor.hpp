// A supernodal sparse Cholesky factor H = P^T L L^T P of a double matrix:
// CHOLMOD (SuiteSparse, via Eigen's CholmodSupport), with CHOLMOD's default
// choice of fill-reducing ordering (AMD, and METIS as well when AMD's fill
// is large; the one with less fill wins).  The fast route of
// stiffness_solve.hpp; Eigen's own SimplicialLDLT is the independent
// fallback.
#pragma once

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>

// OpenBLAS's thread count, if OpenBLAS is the BLAS behind CHOLMOD (weak: absent otherwise).
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

namespace veridem {

class CholmodFactor : private Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> {
  using Base = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>;

 public:
  explicit CholmodFactor(const Eigen::SparseMatrix<double>& h) {
    // One thread, as everywhere in veridem (docs/model.md, "Determinism"); on a shared
    // 2-core machine a second BLAS thread also made the factorisation 2-6x slower.
    if (openblas_set_num_threads) openblas_set_num_threads(1);
    cholmod().print = 0;  // an indefinite matrix is an expected outcome (reported by positive_definite), not a warning
    Base::compute(h);
  }

  // False for an indefinite or singular matrix: the factorisation stopped at a non-positive pivot.
  bool positive_definite() const { return Base::info() == Eigen::Success; }

  // min pivot / max pivot of the LL^T factor, (min L_kk / max L_kk)^2 (cholmod_rcond): the
  // same quantity stiffness_solve.hpp tests for a singular matrix with LDL^T.
  double pivot_ratio() { return cholmod_rcond(m_cholmodFactor, &cholmod()); }

  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return Base::solve(b); }
};

}  // namespace veridem
