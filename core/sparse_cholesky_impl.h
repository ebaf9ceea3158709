// Internal: the CHOLMOD state behind SparseCholesky, for core modules that need raw access.
// Not part of the public core API.
#pragma once
#include <cholmod.h>

#include <vector>

#include "sparse_cholesky.h"

namespace sk {

struct SparseCholesky::Impl {
  explicit Impl(CholeskyOptions options);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // A non-owning CHOLMOD view of the lower triangle of a compressed column-major matrix.
  static cholmod_sparse view_lower(const Eigen::SparseMatrix<double>& lower);
  bool same_pattern(const Eigen::SparseMatrix<double>& lower) const;
  void remember_pattern(const Eigen::SparseMatrix<double>& lower);
  Eigen::MatrixXd solve_dense(const Eigen::MatrixXd& B);

  CholeskyOptions options;
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  std::vector<int> analyzed_outer, analyzed_inner;  // pattern the symbolic analysis belongs to
  std::vector<int> inverse_perm;                    // original index → position in the factor
  // Workspace reused by cholmod_solve2 across calls.
  cholmod_dense* solution = nullptr;
  cholmod_dense* workspace_y = nullptr;
  cholmod_dense* workspace_e = nullptr;
  bool factored = false;
};

}  // namespace sk
