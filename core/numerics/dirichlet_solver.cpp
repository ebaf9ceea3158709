#include "core/numerics/dirichlet_solver.h"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <stdexcept>

namespace sk {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Regions from this size on are ordered with METIS: its analysis costs several times AMD's (paid
// only on refactors, which run off the UI thread), but the row adds of every dab get cheaper
// (Bandage/Dab update_p50). Below it AMD is as good and its analysis is cheap.
constexpr size_t kMetisRegionSize = 3000;

// Row modifications beyond this many (a deletion costs 1.5 adds) are slower than refactoring: the
// break-even of one change of many rows against a fresh refactor, measured from 5k to 100k free
// vertices, sits near this count at every size.
constexpr double kRowChangeBreakEven = 700;

// A region grown for the brush gets this many times the rings one dab grew by, so a stroke
// refactors about once per this many dabs, and no more rings than the cap (beyond it a change is
// a jump to another place, not brush growth).
constexpr int kDabsPerRegion = 3;
constexpr int kMaxMarginRings = 12;

bool change_too_large(int added, int removed) {
  return added + 1.5 * removed > kRowChangeBreakEven;
}

}  // namespace

const char* dirichlet_update_name(DirichletUpdate update) {
  switch (update) {
    case DirichletUpdate::none: return "none";
    case DirichletUpdate::solve_only: return "solve-only";
    case DirichletUpdate::update: return "update";
    case DirichletUpdate::refactor: return "refactor";
  }
  return "?";
}

DirichletSolver::DirichletSolver(Eigen::SparseMatrix<double> A, DirichletOptions options)
    : A_(std::move(A)), options_(options), cholesky_(CholeskyOptions{true, true}) {
  if (A_.rows() != A_.cols()) throw std::invalid_argument("DirichletSolver: A not square");
  A_.makeCompressed();
  local_.assign(static_cast<size_t>(A_.rows()), -1);
  options_.margin_rings = std::max(options_.margin_rings, 1);
  margin_rings_ = options_.margin_rings;
  ring_of_.assign(static_cast<size_t>(A_.rows()), -1);
}

// Rings of A's graph from the current free set out to the farthest vertex of `added` (none of
// them free), or 0 when one lies beyond kMaxMarginRings rings.
int DirichletSolver::rings_to(std::span<const int> added) {
  std::vector<int> reached(free_.begin(), free_.end());
  for (int v : reached) ring_of_[static_cast<size_t>(v)] = 0;
  size_t found = 0, frontier_begin = 0;
  int ring = 0;
  while (found < added.size() && ring < kMaxMarginRings) {
    ++ring;
    const size_t frontier_end = reached.size();
    for (size_t i = frontier_begin; i < frontier_end; ++i)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A_, reached[i]); it; ++it)
        if (ring_of_[static_cast<size_t>(it.row())] < 0) {
          ring_of_[static_cast<size_t>(it.row())] = ring;
          reached.push_back(static_cast<int>(it.row()));
        }
    frontier_begin = frontier_end;
    found = static_cast<size_t>(std::count_if(added.begin(), added.end(), [&](int v) {
      return ring_of_[static_cast<size_t>(v)] >= 0;
    }));
  }
  for (int v : reached) ring_of_[static_cast<size_t>(v)] = -1;
  return found == added.size() ? ring : 0;
}

// S = F plus margin_rings − 1 rings of A's graph (room to grow by row adds); the outermost ring
// only couples its fixed values into the right-hand side, so it is not factored: as identity rows
// in A_SS's pattern it would cost fill, and make row adds next to it more expensive.
void DirichletSolver::grow_region(std::span<const int> free) {
  std::vector<int> grown(free.begin(), free.end());
  for (int v : region_) local_[static_cast<size_t>(v)] = -1;
  for (int v : grown) local_[static_cast<size_t>(v)] = 0;  // 0 = reached, until numbered below
  size_t frontier_begin = 0, outer_ring_begin = grown.size();
  for (int ring = 0; ring < margin_rings_; ++ring) {
    const size_t frontier_end = grown.size();
    outer_ring_begin = frontier_end;
    for (size_t i = frontier_begin; i < frontier_end; ++i)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A_, grown[i]); it; ++it)
        if (local_[static_cast<size_t>(it.row())] < 0) {
          local_[static_cast<size_t>(it.row())] = 0;
          grown.push_back(static_cast<int>(it.row()));
        }
    frontier_begin = frontier_end;
  }
  coupling_.assign(grown.begin() + static_cast<long>(outer_ring_begin), grown.end());
  for (int v : coupling_) local_[static_cast<size_t>(v)] = -1;
  region_.assign(grown.begin(), grown.begin() + static_cast<long>(outer_ring_begin));
  std::sort(region_.begin(), region_.end());
  const int m = static_cast<int>(region_.size());
  for (int l = 0; l < m; ++l) local_[static_cast<size_t>(region_[l])] = l;
  local_free_.assign(static_cast<size_t>(m), 0);
  for (int v : free) local_free_[static_cast<size_t>(local_[static_cast<size_t>(v)])] = 1;
}

// A_S(F): A on free×free, identity on the fixed diagonal, explicit zeros elsewhere in the
// pattern of A_SS so that later row adds stay inside the analysed pattern.
Eigen::SparseMatrix<double> DirichletSolver::embedded_region_matrix() const {
  const int m = static_cast<int>(region_.size());
  Eigen::SparseMatrix<double> E(m, m);
  std::vector<int> outer(static_cast<size_t>(m) + 1, 0);
  std::vector<int> inner;
  std::vector<double> values;
  for (int j = 0; j < m; ++j) {
    const bool free_j = local_free_[static_cast<size_t>(j)] != 0;
    // Lower triangle only (local numbering is monotone in the global one, so rows stay sorted).
    for (Eigen::SparseMatrix<double>::InnerIterator it(A_, region_[j]); it; ++it) {
      const int l = local_[static_cast<size_t>(it.row())];
      if (l < j) continue;
      const bool both_free = free_j && local_free_[static_cast<size_t>(l)] != 0;
      inner.push_back(l);
      values.push_back(both_free ? it.value() : (l == j ? 1.0 : 0.0));
    }
    outer[static_cast<size_t>(j) + 1] = static_cast<int>(inner.size());
  }
  E.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), E.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), E.innerIndexPtr());
  std::copy(values.begin(), values.end(), E.valuePtr());
  return E;
}

void DirichletSolver::refactor(std::span<const int> free) {
  have_factor_ = false;
  grow_region(free);
  // Large regions: nested dissection makes the many row updates that follow cheaper than the
  // extra analysis costs (sparse_cholesky.h); small ones: AMD, whose analysis is ~10× faster.
  const bool metis = region_.size() >= kMetisRegionSize;
  if (metis != cholesky_metis_) {
    cholesky_ = SparseCholesky(CholeskyOptions{true, !metis, metis});
    cholesky_metis_ = metis;
  }
  const Eigen::SparseMatrix<double> E = embedded_region_matrix();
  if (!cholesky_.factor(E))
    throw std::runtime_error("Bandage system of " + std::to_string(free.size()) +
                             " free vertices: " + cholesky_.failure());
  cholesky_.make_modifiable();
  free_.assign(free.begin(), free.end());
  free_at_refactor_ = static_cast<int>(free.size());
  have_factor_ = true;
}

bool DirichletSolver::try_update(std::span<const int> free, int& added, int& removed) {
  std::vector<int> to_add, to_remove;
  std::set_difference(free.begin(), free.end(), free_.begin(), free_.end(),
                      std::back_inserter(to_add));
  std::set_difference(free_.begin(), free_.end(), free.begin(), free.end(),
                      std::back_inserter(to_remove));
  added = static_cast<int>(to_add.size());
  removed = static_cast<int>(to_remove.size());
  if (change_too_large(added, removed) || 2 * static_cast<int>(free.size()) < free_at_refactor_)
    return false;
  for (int v : to_add)
    if (local_[static_cast<size_t>(v)] < 0) {
      // Grew past the region: the next one gets room for a few dabs of this growth.
      const int rings = rings_to(to_add);
      if (rings > 0) margin_rings_ = std::min(std::max(margin_rings_, 1 + kDabsPerRegion * rings),
                                              kMaxMarginRings);
      return false;
    }
  for (int v : to_remove) {
    const int l = local_[static_cast<size_t>(v)];
    local_free_[static_cast<size_t>(l)] = 0;
    if (!cholesky_.delete_row(l)) return false;
  }
  std::vector<int> rows;
  std::vector<double> values;
  for (int v : to_add) {
    const int l = local_[static_cast<size_t>(v)];
    local_free_[static_cast<size_t>(l)] = 1;
    rows.clear();
    values.clear();
    for (Eigen::SparseMatrix<double>::InnerIterator it(A_, v); it; ++it) {
      const int r = local_[static_cast<size_t>(it.row())];
      if (r >= 0 && local_free_[static_cast<size_t>(r)]) {
        rows.push_back(r);
        values.push_back(it.value());
      }
    }
    if (!cholesky_.add_row(l, rows, values)) return false;
  }
  free_.assign(free.begin(), free.end());
  return true;
}

// RHS −A_FC X_C: the fixed vertices that can couple to F are the region's fixed rows and the
// outer coupling ring — a band around the free set, not the whole free set.
void DirichletSolver::solve_region(const Positions& current, Positions& out) {
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(region_.size()), 3);
  auto couple = [&](int fixed) {
    const Eigen::RowVector3d x = current.row(fixed);
    for (Eigen::SparseMatrix<double>::InnerIterator it(A_, fixed); it; ++it) {
      const int l = local_[static_cast<size_t>(it.row())];
      if (l >= 0 && local_free_[static_cast<size_t>(l)]) rhs.row(l) -= it.value() * x;
    }
  };
  for (size_t c = 0; c < region_.size(); ++c)
    if (!local_free_[c]) couple(region_[c]);
  for (int v : coupling_) couple(v);
  back_substitute(rhs, out);
}

void DirichletSolver::back_substitute(const Eigen::MatrixXd& region_rhs, Positions& out) {
  const Eigen::MatrixXd solution = cholesky_.solve(region_rhs);
  for (int v : free_) out.row(v) = solution.row(local_[static_cast<size_t>(v)]);
}

void DirichletSolver::solve_free_rhs(const Positions& rhs, Positions& out) {
  if (!have_factor_) throw std::logic_error("DirichletSolver::solve_free_rhs before solve()");
  if (rhs.rows() != A_.rows() || out.rows() != A_.rows())
    throw std::invalid_argument("DirichletSolver::solve_free_rhs: row count differs from A");
  Eigen::MatrixXd region_rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(region_.size()), 3);
  for (int v : free_) region_rhs.row(local_[static_cast<size_t>(v)]) = rhs.row(v);
  back_substitute(region_rhs, out);
}

void DirichletSolver::solve(std::span<const int> free, const Positions& current, Positions& out,
                            DirichletStats* stats) {
  if (free.empty()) throw std::invalid_argument("DirichletSolver::solve: empty free set");
  if (current.rows() != A_.rows() || out.rows() != A_.rows())
    throw std::invalid_argument("DirichletSolver::solve: position count differs from A");
  DirichletStats local_stats;
  DirichletStats& s = stats ? *stats : local_stats;
  s = DirichletStats{};
  const auto start = Clock::now();
  const bool same_set = have_factor_ && std::equal(free.begin(), free.end(), free_.begin(),
                                                   free_.end());
  if (same_set) {
    s.update = DirichletUpdate::solve_only;
  } else if (have_factor_ && try_update(free, s.added, s.removed)) {
    s.update = DirichletUpdate::update;
  } else {
    if (!have_factor_) s.added = static_cast<int>(free.size());
    refactor(free);
    s.update = DirichletUpdate::refactor;
  }
  s.factor_ms = ms_since(start);
  const auto solve_start = Clock::now();
  solve_region(current, out);
  s.solve_ms = ms_since(solve_start);
  s.free_vertices = static_cast<int>(free_.size());
  s.region_vertices = static_cast<int>(region_.size());
  s.factor_entries = cholesky_.factor_entries();
}

}  // namespace sk
