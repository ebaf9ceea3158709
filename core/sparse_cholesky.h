// Sparse Cholesky factorization of symmetric positive-definite matrices via CHOLMOD, with the
// precompute/solve split interactive tools need: analyze once per sparsity pattern, factor
// whenever the values change, then back-substitute many right-hand sides in one call.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>

namespace sk {

struct CholeskyOptions {
  // Supernodal uses BLAS-3 (fast for large factors and many right-hand sides); simplicial LDLᵀ
  // is what CHOLMOD's row add/delete updates require.
  bool supernodal = true;
  // AMD only: CHOLMOD's default silently switches to METIS on large systems, whose analysis costs
  // 0.8–2.6 s at 100k–500k (shared/notes/solver-measurements.md §3.7).
  bool amd_only = true;
};

class SparseCholesky {
 public:
  explicit SparseCholesky(CholeskyOptions options = {});
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  // Inputs: A symmetric (only the lower triangle is read). Symbolic analysis is reused when A
  // has the same size and nonzero count as the last analyzed matrix.
  // Returns false (and sets failure()) when A is not positive definite.
  bool factor(const Eigen::SparseMatrix<double>& A);

  // Solve A X = B for all columns of B in one CHOLMOD call. Requires a successful factor().
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;

  bool factored() const;
  int rows() const;
  const std::string& failure() const { return failure_; }
  // Number of times a fresh symbolic analysis was computed (for tests of the cache).
  int analyses() const { return analyses_; }

  // Raw handles for advanced users (row modifications); null before factor().
  struct Impl;
  Impl* impl() { return impl_.get(); }

 private:
  std::unique_ptr<Impl> impl_;
  std::string failure_;
  int analyses_ = 0;
};

}  // namespace sk
