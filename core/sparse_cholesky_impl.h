// Internal: the CHOLMOD state behind SparseCholesky, for core modules that modify factors
// in place (row add/delete). Not part of the public core API.
#pragma once
#include <cholmod.h>

#include "sparse_cholesky.h"

namespace sk {

struct SparseCholesky::Impl {
  explicit Impl(CholeskyOptions options);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // A non-owning CHOLMOD view of the lower triangle of a compressed column-major matrix.
  static cholmod_sparse view_lower(const Eigen::SparseMatrix<double>& lower);
  Eigen::MatrixXd solve_dense(const Eigen::MatrixXd& B);

  CholeskyOptions options;
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  long analyzed_rows = -1;
  long analyzed_nnz = -1;
  bool factored = false;
};

}  // namespace sk
