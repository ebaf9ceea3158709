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

// The parent's ordering restricted to the ascending index list `subset`, renumbered into the
// subset: an ordering for the principal submatrix A(subset, subset).
std::vector<int> restrict_ordering(std::span<const int> parent_ordering, std::span<const int> subset,
                                   int parent_rows);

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
  // As factor(A), but with the given fill-reducing ordering (ordering[k] = the row eliminated
  // k-th; CHOLMOD may postorder it) instead of AMD: a fresh symbolic analysis without the
  // ordering's cost, e.g. for principal submatrices ordered like an already analyzed parent
  // (see restrict_ordering()) or Dirichlet regions that eliminate their identity rows last.
  bool factor(const Eigen::SparseMatrix<double>& A, std::span<const int> ordering);

  // The fill-reducing ordering of the current analysis (ordering[k] = row eliminated k-th).
  std::span<const int> ordering() const;
  // AMD ordering of a symmetric matrix (lower triangle read; ordering[k] = row eliminated k-th).
  static std::vector<int> amd_ordering(const Eigen::SparseMatrix<double>& A);

  // Solve A X = B for all columns of B (one CHOLMOD call; for simplicial factors from 20k rows on,
  // two threads, each taking half of the columns). Requires a successful factor().
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;

  // Solve A X = B in place for all columns of B. Simplicial factors back-substitute blocks of
  // columns held row by row (each entry of L updates a whole row of a block, which is what makes
  // many right-hand sides cheap), the blocks split over `threads` (0 = hardware concurrency);
  // supernodal ones call solve(). Requires a successful factor().
  void solve_in_place(Eigen::MatrixXd& B, int threads = 0) const;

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

  bool factor_with(const Eigen::SparseMatrix<double>& A, std::span<const int> ordering);
};

}  // namespace sk
