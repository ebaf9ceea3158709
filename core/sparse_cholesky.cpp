#include "sparse_cholesky.h"

#include <cholmod.h>

#include <stdexcept>

#include "sparse_cholesky_impl.h"

namespace sk {

SparseCholesky::Impl::Impl(CholeskyOptions opts) : options(opts) {
  cholmod_start(&common);
  common.print = 0;
  common.error_handler = nullptr;
  common.supernodal = options.supernodal ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
  // Keep LDLᵀ when simplicial so rowadd/rowdel can modify it; supernodal is always LLᵀ.
  common.final_ll = false;
  if (options.amd_only) {
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_AMD;
    common.postorder = true;
  }
}

SparseCholesky::Impl::~Impl() {
  if (factor) cholmod_free_factor(&factor, &common);
  cholmod_finish(&common);
}

cholmod_sparse SparseCholesky::Impl::view_lower(const Eigen::SparseMatrix<double>& A) {
  cholmod_sparse s{};
  s.nrow = static_cast<size_t>(A.rows());
  s.ncol = static_cast<size_t>(A.cols());
  s.nzmax = static_cast<size_t>(A.nonZeros());
  s.p = const_cast<int*>(A.outerIndexPtr());
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.nz = nullptr;
  s.x = const_cast<double*>(A.valuePtr());
  s.z = nullptr;
  s.stype = -1;  // symmetric, lower triangle used
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

SparseCholesky::SparseCholesky(CholeskyOptions options)
    : impl_(std::make_unique<Impl>(options)) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

bool SparseCholesky::factor(const Eigen::SparseMatrix<double>& A_in) {
  failure_.clear();
  if (A_in.rows() != A_in.cols()) throw std::invalid_argument("SparseCholesky: matrix not square");
  Eigen::SparseMatrix<double> lower = A_in.triangularView<Eigen::Lower>();
  lower.makeCompressed();
  cholmod_sparse view = Impl::view_lower(lower);
  auto& c = impl_->common;
  bool same_pattern = impl_->factor && impl_->analyzed_rows == lower.rows() &&
                      impl_->analyzed_nnz == lower.nonZeros();
  if (!same_pattern) {
    if (impl_->factor) cholmod_free_factor(&impl_->factor, &c);
    impl_->factor = cholmod_analyze(&view, &c);
    ++analyses_;
    if (!impl_->factor) {
      failure_ = "symbolic analysis failed (CHOLMOD status " + std::to_string(c.status) + ")";
      return false;
    }
    impl_->analyzed_rows = lower.rows();
    impl_->analyzed_nnz = lower.nonZeros();
  }
  cholmod_factorize(&view, impl_->factor, &c);
  if (c.status == CHOLMOD_NOT_POSDEF || impl_->factor->minor < impl_->factor->n) {
    failure_ = "matrix is not positive definite (pivot " + std::to_string(impl_->factor->minor) +
               " of " + std::to_string(impl_->factor->n) + ")";
    impl_->factored = false;
    return false;
  }
  if (c.status < CHOLMOD_OK) {
    failure_ = "numeric factorization failed (CHOLMOD status " + std::to_string(c.status) + ")";
    impl_->factored = false;
    return false;
  }
  impl_->factored = true;
  return true;
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& B) const {
  if (!factored()) throw std::logic_error("SparseCholesky::solve before a successful factor()");
  if (B.rows() != rows()) throw std::invalid_argument("SparseCholesky::solve: size mismatch");
  return impl_->solve_dense(B);
}

Eigen::MatrixXd SparseCholesky::Impl::solve_dense(const Eigen::MatrixXd& B) {
  cholmod_dense b{};
  b.nrow = static_cast<size_t>(B.rows());
  b.ncol = static_cast<size_t>(B.cols());
  b.nzmax = b.nrow * b.ncol;
  b.d = b.nrow;
  b.x = const_cast<double*>(B.data());
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor, &b, &common);
  if (!x) throw std::runtime_error("CHOLMOD solve failed");
  Eigen::MatrixXd X = Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(x->x), B.rows(), B.cols());
  cholmod_free_dense(&x, &common);
  return X;
}

bool SparseCholesky::factored() const { return impl_ && impl_->factored; }
int SparseCholesky::rows() const {
  return impl_ && impl_->factor ? static_cast<int>(impl_->factor->n) : 0;
}

}  // namespace sk
