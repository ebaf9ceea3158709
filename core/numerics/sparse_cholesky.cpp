#include "core/numerics/sparse_cholesky.h"

#include "core/base/cpu_clones.h"
#include "core/numerics/parallel.h"

#include <cholmod.h>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace sk {

// The CHOLMOD state behind SparseCholesky.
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

SparseCholesky::Impl::Impl(CholeskyOptions opts) : options(opts) {
  cholmod_start(&common);
  common.print = 0;
  common.error_handler = nullptr;
  common.supernodal = options.supernodal ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
  // Keep LDLᵀ when simplicial so rowadd/rowdel can modify it; supernodal is always LLᵀ.
  common.final_ll = false;
  if (options.metis) {
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_METIS;
    common.postorder = true;
  } else if (options.amd_only) {
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_AMD;
    common.postorder = true;
  }
}

SparseCholesky::Impl::~Impl() {
  if (factor) cholmod_free_factor(&factor, &common);
  cholmod_finish(&common);
}

SparseCholesky::Impl::SolveLane::SolveLane() {
  cholmod_start(&common);
  common.print = 0;
  common.error_handler = nullptr;
}

SparseCholesky::Impl::SolveLane::~SolveLane() {
  cholmod_free_dense(&solution, &common);
  cholmod_free_dense(&workspace_y, &common);
  cholmod_free_dense(&workspace_e, &common);
  cholmod_finish(&common);
}

bool SparseCholesky::Impl::SolveLane::solve(const cholmod_factor* L, const Eigen::MatrixXd& B,
                                            Eigen::Index first, Eigen::Index count) {
  cholmod_dense b{};
  b.nrow = static_cast<size_t>(B.rows());
  b.ncol = static_cast<size_t>(count);
  b.nzmax = b.nrow * b.ncol;
  b.d = b.nrow;
  b.x = const_cast<double*>(B.data() + first * B.rows());
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  // solve2 reuses the solution and workspace buffers between calls (no allocation per solve).
  return cholmod_solve2(CHOLMOD_A, const_cast<cholmod_factor*>(L), &b, nullptr, &solution, nullptr,
                        &workspace_y, &workspace_e, &common) != 0;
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

bool SparseCholesky::Impl::same_pattern(const Eigen::SparseMatrix<double>& lower) const {
  const size_t cols = static_cast<size_t>(lower.cols()) + 1;
  const size_t nnz = static_cast<size_t>(lower.nonZeros());
  return factor && analyzed_outer.size() == cols && analyzed_inner.size() == nnz &&
         std::equal(analyzed_outer.begin(), analyzed_outer.end(), lower.outerIndexPtr()) &&
         std::equal(analyzed_inner.begin(), analyzed_inner.end(), lower.innerIndexPtr());
}

void SparseCholesky::Impl::remember_pattern(const Eigen::SparseMatrix<double>& lower) {
  analyzed_outer.assign(lower.outerIndexPtr(), lower.outerIndexPtr() + lower.cols() + 1);
  analyzed_inner.assign(lower.innerIndexPtr(), lower.innerIndexPtr() + lower.nonZeros());
  const int* perm = static_cast<const int*>(factor->Perm);
  inverse_perm.assign(factor->n, 0);
  for (size_t k = 0; k < factor->n; ++k) inverse_perm[static_cast<size_t>(perm[k])] = static_cast<int>(k);
}

SparseCholesky::SparseCholesky(CholeskyOptions options)
    : impl_(std::make_unique<Impl>(options)) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

std::vector<int> SparseCholesky::amd_ordering(const Eigen::SparseMatrix<double>& A) {
  Eigen::SparseMatrix<double> lower = A.triangularView<Eigen::Lower>();
  lower.makeCompressed();
  cholmod_sparse view = Impl::view_lower(lower);
  cholmod_common c;
  cholmod_start(&c);
  c.print = 0;
  c.error_handler = nullptr;
  std::vector<int> ordering(static_cast<size_t>(A.rows()));
  const bool ok = cholmod_amd(&view, nullptr, 0, ordering.data(), &c) != 0;
  cholmod_finish(&c);
  if (!ok) throw std::runtime_error("AMD ordering failed");
  return ordering;
}

bool SparseCholesky::factor(const Eigen::SparseMatrix<double>& A) { return factor_with(A, {}); }

bool SparseCholesky::factor(const Eigen::SparseMatrix<double>& A, std::span<const int> ordering) {
  if (static_cast<Eigen::Index>(ordering.size()) != A.rows())
    throw std::invalid_argument("SparseCholesky: ordering size mismatch");
  return factor_with(A, ordering);
}

// An empty ordering: AMD (or METIS), analysis reused for an unchanged pattern; otherwise the
// given ordering and always a fresh analysis.
bool SparseCholesky::factor_with(const Eigen::SparseMatrix<double>& A_in, std::span<const int> ordering) {
  failure_.clear();
  if (A_in.rows() != A_in.cols()) throw std::invalid_argument("SparseCholesky: matrix not square");
  Eigen::SparseMatrix<double> lower = A_in.triangularView<Eigen::Lower>();
  lower.makeCompressed();
  cholmod_sparse view = Impl::view_lower(lower);
  auto& c = impl_->common;
  impl_->factored = false;
  // A factor converted for row modifications is simplicial; a supernodal request re-analyzes.
  const bool kind_matches =
      impl_->factor && (impl_->factor->is_super != 0) == impl_->options.supernodal;
  if (!ordering.empty() || !kind_matches || !impl_->same_pattern(lower)) {
    if (impl_->factor) cholmod_free_factor(&impl_->factor, &c);
    if (ordering.empty()) {
      impl_->factor = cholmod_analyze(&view, &c);
    } else {
      const auto methods = c.nmethods;
      const auto method = c.method[0];
      c.nmethods = 1;
      c.method[0].ordering = CHOLMOD_GIVEN;
      impl_->factor = cholmod_analyze_p(&view, const_cast<int*>(ordering.data()), nullptr, 0, &c);
      c.nmethods = methods;
      c.method[0] = method;
    }
    ++analyses_;
    if (!impl_->factor) {
      failure_ = "symbolic analysis failed (CHOLMOD status " + std::to_string(c.status) + ")";
      impl_->analyzed_outer.clear();
      return false;
    }
    impl_->remember_pattern(lower);
    // A given ordering is not the pattern's own: the next plain factor() must analyze afresh.
    if (!ordering.empty()) impl_->analyzed_outer.clear();
  }
  cholmod_factorize(&view, impl_->factor, &c);
  if (c.status == CHOLMOD_NOT_POSDEF || impl_->factor->minor < impl_->factor->n) {
    failure_ = "matrix is not positive definite (pivot " + std::to_string(impl_->factor->minor) +
               " of " + std::to_string(impl_->factor->n) + ")";
    return false;
  }
  if (c.status < CHOLMOD_OK) {
    failure_ = "numeric factorization failed (CHOLMOD status " + std::to_string(c.status) + ")";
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

// Multi-column solves of large simplicial factors are split over two threads, each streaming the
// factor for its own columns: a simplicial back-substitution is bound by memory latency, not
// bandwidth, so the lanes overlap (3 columns, 2 + 1). Sharing L is safe: a dense solve (no Bset) only reads it, and each lane has its own
// Common and buffers. Supernodal solves already run BLAS-3 on every thread BLAS has.
constexpr Eigen::Index kTwoLaneRows = 20000;

Eigen::MatrixXd SparseCholesky::Impl::solve_dense(const Eigen::MatrixXd& B) {
  const Eigen::Index columns = B.cols();
  const bool two_lanes = !factor->is_super && columns >= 2 && B.rows() >= kTwoLaneRows;
  const Eigen::Index first_lane = two_lanes ? (columns + 1) / 2 : columns;
  bool lane_ok[2] = {true, true};
  run_team(first_lane < columns ? 2 : 1, [&](int t) {
    lane_ok[t] = t == 0 ? lanes[0].solve(factor, B, 0, first_lane)
                        : lanes[1].solve(factor, B, first_lane, columns - first_lane);
  });
  const bool ok = lane_ok[0], helper_ok = lane_ok[1];
  if (!ok || !helper_ok)
    throw std::runtime_error("CHOLMOD solve failed (status " +
                             std::to_string(ok ? lanes[1].common.status : lanes[0].common.status) +
                             ")");
  Eigen::MatrixXd X(B.rows(), columns);
  X.leftCols(first_lane) = Eigen::Map<const Eigen::MatrixXd>(
      static_cast<const double*>(lanes[0].solution->x), B.rows(), first_lane);
  if (first_lane < columns)
    X.rightCols(columns - first_lane) = Eigen::Map<const Eigen::MatrixXd>(
        static_cast<const double*>(lanes[1].solution->x), B.rows(), columns - first_lane);
  return X;
}

namespace {

// L D Lᵀ y = y (or L Lᵀ) in place for one block: y holds the permuted rows, W columns each.
// CHOLMOD keeps each column's diagonal entry first.
template <int W>
inline __attribute__((always_inline)) void substitute_block(const cholmod_factor& L, double* y) {
  const int n = static_cast<int>(L.n);
  const int* start = static_cast<const int*>(L.p);
  const int* count = static_cast<const int*>(L.nz);
  const int* row = static_cast<const int*>(L.i);
  const double* value = static_cast<const double*>(L.x);
  const bool ll = L.is_ll != 0;
  for (int j = 0; j < n; ++j) {
    double yj[W];
    const int diagonal = start[j];
    for (int w = 0; w < W; ++w) yj[w] = ll ? y[j * W + w] / value[diagonal] : y[j * W + w];
    bool zero = true;
    for (int w = 0; w < W; ++w) {
      y[j * W + w] = yj[w];
      zero &= yj[w] == 0.0;
    }
    if (zero) continue;  // sparse right-hand sides: nothing to propagate
    for (int q = diagonal + 1; q < diagonal + count[j]; ++q) {
      double* yi = y + static_cast<std::ptrdiff_t>(row[q]) * W;
      const double l = value[q];
      for (int w = 0; w < W; ++w) yi[w] -= l * yj[w];
    }
  }
  if (!ll)
    for (int j = 0; j < n; ++j)
      for (int w = 0; w < W; ++w) y[j * W + w] /= value[start[j]];
  for (int j = n - 1; j >= 0; --j) {
    double yj[W];
    const int diagonal = start[j];
    for (int w = 0; w < W; ++w) yj[w] = y[j * W + w];
    for (int q = diagonal + 1; q < diagonal + count[j]; ++q) {
      const double* yi = y + static_cast<std::ptrdiff_t>(row[q]) * W;
      const double l = value[q];
      for (int w = 0; w < W; ++w) yj[w] -= l * yi[w];
    }
    for (int w = 0; w < W; ++w) y[j * W + w] = ll ? yj[w] / value[diagonal] : yj[w];
  }
}

// The block widths solve_in_place() uses.
SK_X86_64_V3_CLONES void substitute_4(const cholmod_factor& L, double* y) {
  substitute_block<4>(L, y);
}
SK_X86_64_V3_CLONES void substitute_8(const cholmod_factor& L, double* y) {
  substitute_block<8>(L, y);
}
SK_X86_64_V3_CLONES void substitute_16(const cholmod_factor& L, double* y) {
  substitute_block<16>(L, y);
}

}  // namespace

void SparseCholesky::solve_in_place(Eigen::MatrixXd& B, int threads) const {
  if (!factored()) throw std::logic_error("SparseCholesky::solve before a successful factor()");
  if (B.rows() != rows()) throw std::invalid_argument("SparseCholesky::solve: size mismatch");
  const cholmod_factor* L = impl_->factor;
  if (L->is_super) {
    B = impl_->solve_dense(B);
    return;
  }
  // Columns per block: up to two cache lines per block row, so the rows L touches stay in cache
  // while each entry of L costs one vector update; fewer for a few columns.
  const int W = B.cols() <= 4 ? 4 : B.cols() <= 8 ? 8 : 16;
  const int n = rows();
  const int* perm = static_cast<const int*>(L->Perm);
  const int blocks = static_cast<int>((B.cols() + W - 1) / W);
  const int team = team_size(threads, blocks, 1);
  run_team(team, [&](int t) {
    std::vector<double> y(static_cast<size_t>(n) * W);
    for (int block = chunk_begin(blocks, t, team); block < chunk_begin(blocks, t + 1, team); ++block) {
      const int first = block * W;
      const int width = std::min<int>(W, static_cast<int>(B.cols()) - first);
      if (width < W) std::fill(y.begin(), y.end(), 0.0);
      const double* b = B.col(first).data();
      for (int k = 0; k < n; ++k) {
        double* yr = y.data() + static_cast<size_t>(k) * W;
        for (int w = 0; w < width; ++w) yr[w] = b[perm[k] + static_cast<std::ptrdiff_t>(w) * n];
      }
      if (W == 4) substitute_4(*L, y.data());
      else if (W == 8) substitute_8(*L, y.data());
      else substitute_16(*L, y.data());
      double* x = B.col(first).data();
      for (int k = 0; k < n; ++k) {
        const double* yr = y.data() + static_cast<size_t>(k) * W;
        for (int w = 0; w < width; ++w) x[perm[k] + static_cast<std::ptrdiff_t>(w) * n] = yr[w];
      }
    }
  });
}

std::span<const int> SparseCholesky::ordering() const {
  if (!impl_ || !impl_->factor) return {};
  return {static_cast<const int*>(impl_->factor->Perm), impl_->factor->n};
}

std::vector<int> restrict_ordering(std::span<const int> parent_ordering, std::span<const int> subset,
                                   int parent_rows) {
  std::vector<int> index(static_cast<size_t>(parent_rows), -1);
  for (size_t i = 0; i < subset.size(); ++i) index[static_cast<size_t>(subset[i])] = static_cast<int>(i);
  std::vector<int> ordering;
  ordering.reserve(subset.size());
  for (int v : parent_ordering)
    if (index[static_cast<size_t>(v)] >= 0) ordering.push_back(index[static_cast<size_t>(v)]);
  return ordering;
}

void SparseCholesky::make_modifiable() {
  if (!factored()) throw std::logic_error("SparseCholesky::make_modifiable before factor()");
  auto* L = impl_->factor;
  if (!L->is_super && !L->is_ll) return;
  // to simplicial LDLᵀ, packed, monotonic: the pattern already covers every later modification.
  if (!cholmod_change_factor(CHOLMOD_REAL, false, false, true, true, L, &impl_->common))
    throw std::runtime_error("CHOLMOD change_factor failed (status " +
                             std::to_string(impl_->common.status) + ")");
}

bool SparseCholesky::delete_row(int k) {
  auto* L = impl_->factor;
  if (!factored() || L->is_super || L->is_ll)
    throw std::logic_error("SparseCholesky::delete_row needs make_modifiable()");
  const size_t position = static_cast<size_t>(impl_->inverse_perm.at(static_cast<size_t>(k)));
  if (!cholmod_rowdel(position, nullptr, L, &impl_->common)) {
    failure_ = "row delete failed (CHOLMOD status " + std::to_string(impl_->common.status) + ")";
    impl_->factored = false;
    return false;
  }
  return true;
}

bool SparseCholesky::add_row(int k, std::span<const int> rows, std::span<const double> values) {
  auto* L = impl_->factor;
  if (!factored() || L->is_super || L->is_ll)
    throw std::logic_error("SparseCholesky::add_row needs make_modifiable()");
  if (rows.size() != values.size()) throw std::invalid_argument("add_row: size mismatch");
  const auto& iperm = impl_->inverse_perm;
  // CHOLMOD works on the permuted matrix PAPᵀ: column `position`, rows in factor order, sorted.
  std::vector<std::pair<int, double>> entries(rows.size());
  for (size_t e = 0; e < rows.size(); ++e)
    entries[e] = {iperm.at(static_cast<size_t>(rows[e])), values[e]};
  std::sort(entries.begin(), entries.end());
  std::vector<int> column_start = {0, static_cast<int>(entries.size())};
  std::vector<int> row_index(entries.size());
  std::vector<double> value(entries.size());
  for (size_t e = 0; e < entries.size(); ++e) std::tie(row_index[e], value[e]) = entries[e];
  cholmod_sparse R{};
  R.nrow = L->n;
  R.ncol = 1;
  R.nzmax = entries.size();
  R.p = column_start.data();
  R.i = row_index.data();
  R.x = value.data();
  R.stype = 0;
  R.itype = CHOLMOD_INT;
  R.xtype = CHOLMOD_REAL;
  R.dtype = CHOLMOD_DOUBLE;
  R.sorted = 1;
  R.packed = 1;
  const size_t position = static_cast<size_t>(iperm.at(static_cast<size_t>(k)));
  if (!cholmod_rowadd(position, &R, L, &impl_->common) ||
      impl_->common.status == CHOLMOD_NOT_POSDEF) {
    failure_ = "row add failed: matrix not positive definite (CHOLMOD status " +
               std::to_string(impl_->common.status) + ")";
    impl_->factored = false;
    return false;
  }
  return true;
}

bool SparseCholesky::factored() const { return impl_ && impl_->factored; }
int SparseCholesky::rows() const {
  return impl_ && impl_->factor ? static_cast<int>(impl_->factor->n) : 0;
}

long SparseCholesky::factor_entries() const {
  if (!impl_ || !impl_->factor) return 0;
  const auto* L = impl_->factor;
  if (L->is_super) return static_cast<long>(L->xsize);
  long total = 0;
  const int* nz = static_cast<const int*>(L->nz);
  for (size_t j = 0; j < L->n; ++j) total += nz[j];
  return total;
}

}  // namespace sk
