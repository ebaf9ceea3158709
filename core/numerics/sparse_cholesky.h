// Sparse Cholesky factorization of symmetric positive-definite matrices via CHOLMOD, with the
// precompute/solve split interactive tools need: analyze once per sparsity pattern, factor
// whenever the values change, then back-substitute many right-hand sides in one call.
//
// For interactive Dirichlet problems whose free set changes a little at a time (Bandage painting),
// a simplicial LDLᵀ factor can also be modified in place: delete_row() turns row/column k into the
// identity, add_row() puts a row/column of the matrix back (CHOLMOD rowdel/rowadd, Davis & Hager).
//
// Threading: one object per thread; no method may be called concurrently on the same object
// (solve() may use one helper thread internally, joined before it returns).
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace sk {

struct CholeskyOptions {
  // Supernodal uses BLAS-3 (fast for large factors and many right-hand sides); simplicial LDLᵀ
  // is what CHOLMOD's row add/delete updates require (see make_modifiable()).
  bool supernodal = true;
  // AMD only: CHOLMOD's default silently switches to METIS on large systems, whose analysis is
  // far slower than AMD's.
  bool amd_only = true;
  // METIS nested dissection instead (overrides amd_only): a slower analysis, but a factor whose
  // row adds are cheaper on large bi-Laplacian regions, which pays off when one analysis serves
  // many row updates (the Dirichlet solver's large regions).
  bool metis = false;
};

// AMD order of a symmetric matrix (lower triangle read): position → row.
std::vector<int> amd_order(const Eigen::SparseMatrix<double>& A);

class SparseCholesky {
 public:
  explicit SparseCholesky(CholeskyOptions options = {});
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  // Inputs: A symmetric (only the lower triangle is read). Symbolic analysis is reused when the
  // lower triangle's sparsity pattern is identical to the last analyzed one.
  // Returns false (and sets failure()) when A is not positive definite.
  bool factor(const Eigen::SparseMatrix<double>& A);
  // Same with a given fill-reducing order (position → row, a permutation of A's rows), followed
  // by CHOLMOD's postorder; always a fresh symbolic analysis.
  bool factor(const Eigen::SparseMatrix<double>& A, std::span<const int> order);

  // Solve A X = B for all columns of B (one CHOLMOD call; for simplicial factors from 20k rows on,
  // two threads, each taking half of the columns). Requires a successful factor().
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;

  // Converts the factor to simplicial LDLᵀ (cheap: O(entries)), keeping its pattern, so that
  // add_row()/delete_row() can modify it. Requires a successful factor().
  void make_modifiable();
  // Row/column k (original, unpermuted numbering) becomes the identity: the factor then belongs to
  // A with row and column k replaced by e_k. Requires make_modifiable(). False on CHOLMOD failure.
  bool delete_row(int k);
  // Row/column k, currently the identity, becomes column `values` (rows `rows`, original
  // numbering, must include k and only rows that are not identity rows). Entries outside the
  // factor's pattern are fine: CHOLMOD grows the pattern of L. False (factor unusable) if not
  // positive definite.
  bool add_row(int k, std::span<const int> rows, std::span<const double> values);

  bool factored() const;
  int rows() const;
  // Stored entries of L (including explicit zeros kept for later modifications).
  long factor_entries() const;
  const std::string& failure() const { return failure_; }
  // Number of times a fresh symbolic analysis was computed (for tests of the cache).
  int analyses() const { return analyses_; }

 private:
  struct Impl;  // the CHOLMOD state, in sparse_cholesky.cpp
  std::unique_ptr<Impl> impl_;
  std::string failure_;
  int analyses_ = 0;
};

}  // namespace sk
