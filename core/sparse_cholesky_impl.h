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

  // One solve's CHOLMOD state: its Common (CHOLMOD is thread-safe per Common) and the buffers
  // cholmod_solve2 reuses across calls.
  struct SolveLane {
    SolveLane();
    ~SolveLane();
    SolveLane(const SolveLane&) = delete;
    SolveLane& operator=(const SolveLane&) = delete;
    // Solves for columns [first, first + count) of B into `solution`; false on CHOLMOD failure.
    bool solve(const cholmod_factor* L, const Eigen::MatrixXd& B, Eigen::Index first,
               Eigen::Index count);
    cholmod_common common{};
    cholmod_dense* solution = nullptr;
    cholmod_dense* workspace_y = nullptr;
    cholmod_dense* workspace_e = nullptr;
  };

  CholeskyOptions options;
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  std::vector<int> analyzed_outer, analyzed_inner;  // pattern the symbolic analysis belongs to
  std::vector<int> inverse_perm;                    // original index → position in the factor
  SolveLane lanes[2];  // the second runs on a helper thread for large multi-column solves
  bool factored = false;
};

}  // namespace sk
