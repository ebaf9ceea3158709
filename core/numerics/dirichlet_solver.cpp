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

// Free sets up to this size are factored simplicial (no BLAS); larger ones supernodal (BLAS-3),
// then converted for row modifications. A supernodal factor pays a fixed cost per identity row,
// which only a large free set repays.
constexpr size_t kSimplicialFreeRows = 6000;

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

// One factored region: S = F plus margin rings, its coupling ring, and the factor of the
// embedding A_S(F). Only A is shared (read-only), so a Region can be built on another thread.
struct DirichletSolver::Region {
  explicit Region(Eigen::Index n) : local(static_cast<size_t>(n), -1) {}

  // Grows S around `free`, factors A_S(F) and makes the factor modifiable; false (and
  // `failure`) if A_FF is not positive definite.
  bool build(const Eigen::SparseMatrix<double>& A, std::span<const int> free, int margin_rings);
  void grow(const Eigen::SparseMatrix<double>& A, std::span<const int> free, int margin_rings);
  Eigen::SparseMatrix<double> embedded(const Eigen::SparseMatrix<double>& A) const;
  std::vector<int> elimination_order(const Eigen::SparseMatrix<double>& E) const;

  SparseCholesky cholesky{CholeskyOptions{false, true}};
  bool supernodal = false;  // kind `cholesky` was built for
  bool factored = false;
  std::string failure;
  std::vector<int> free;          // F the factor holds (global, sorted)
  int free_at_refactor = 0;       // |F| when S was built
  std::vector<int> rows;          // S, the factored rows (global, sorted)
  std::vector<int> margin;        // S∖F at the refactor (global), nearest rings first
  std::vector<int> coupling;      // the ring around S: fixed, coupled through the RHS only
  std::vector<int> local;         // global → index in rows, −1 outside
  std::vector<char> local_free;   // per region vertex
};

// S = F plus margin_rings − 1 rings of A's graph (room to grow by row adds); the outermost ring
// only couples its fixed values into the right-hand side, so it is not factored.
void DirichletSolver::Region::grow(const Eigen::SparseMatrix<double>& A,
                                   std::span<const int> free_set, int margin_rings) {
  std::vector<int> grown(free_set.begin(), free_set.end());
  for (int v : rows) local[static_cast<size_t>(v)] = -1;
  for (int v : grown) local[static_cast<size_t>(v)] = 0;  // 0 = reached, until numbered below
  size_t frontier_begin = 0, outer_ring_begin = grown.size();
  for (int ring = 0; ring < margin_rings; ++ring) {
    const size_t frontier_end = grown.size();
    outer_ring_begin = frontier_end;
    for (size_t i = frontier_begin; i < frontier_end; ++i)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, grown[i]); it; ++it)
        if (local[static_cast<size_t>(it.row())] < 0) {
          local[static_cast<size_t>(it.row())] = 0;
          grown.push_back(static_cast<int>(it.row()));
        }
    frontier_begin = frontier_end;
  }
  margin.assign(grown.begin() + static_cast<long>(free_set.size()),
                grown.begin() + static_cast<long>(outer_ring_begin));
  coupling.assign(grown.begin() + static_cast<long>(outer_ring_begin), grown.end());
  for (int v : coupling) local[static_cast<size_t>(v)] = -1;
  rows.assign(grown.begin(), grown.begin() + static_cast<long>(outer_ring_begin));
  std::sort(rows.begin(), rows.end());
  const int m = static_cast<int>(rows.size());
  for (int l = 0; l < m; ++l) local[static_cast<size_t>(rows[l])] = l;
  local_free.assign(static_cast<size_t>(m), 0);
  for (int v : free_set) local_free[static_cast<size_t>(local[static_cast<size_t>(v)])] = 1;
}

// A_S(F): A on free×free and the identity on the fixed rows, lower triangle. Row adds grow the
// factor's pattern as rows become free, so the fixed rows carry no pattern of their own.
Eigen::SparseMatrix<double> DirichletSolver::Region::embedded(
    const Eigen::SparseMatrix<double>& A) const {
  const int m = static_cast<int>(rows.size());
  Eigen::SparseMatrix<double> E(m, m);
  std::vector<int> outer(static_cast<size_t>(m) + 1, 0);
  std::vector<int> inner;
  std::vector<double> values;
  for (int j = 0; j < m; ++j) {
    if (local_free[static_cast<size_t>(j)] == 0) {
      inner.push_back(j);
      values.push_back(1.0);
    } else {
      // Local numbering is monotone in the global one, so rows stay sorted.
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, rows[j]); it; ++it) {
        const int l = local[static_cast<size_t>(it.row())];
        if (l < j || local_free[static_cast<size_t>(l)] == 0) continue;
        inner.push_back(l);
        values.push_back(it.value());
      }
    }
    outer[static_cast<size_t>(j) + 1] = static_cast<int>(inner.size());
  }
  E.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), E.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), E.innerIndexPtr());
  std::copy(values.begin(), values.end(), E.valuePtr());
  return E;
}

// The elimination order of S: F by AMD of A_FF, then the margin, nearest rings first. Rows the
// brush frees later are eliminated after all of F, so adding them touches only the end of the
// factor instead of updating the whole elimination tree above them.
std::vector<int> DirichletSolver::Region::elimination_order(
    const Eigen::SparseMatrix<double>& E) const {
  std::vector<int> free_local;
  for (int l = 0; l < static_cast<int>(rows.size()); ++l)
    if (local_free[static_cast<size_t>(l)]) free_local.push_back(l);
  std::vector<int> free_index(rows.size(), -1);
  for (size_t f = 0; f < free_local.size(); ++f)
    free_index[static_cast<size_t>(free_local[f])] = static_cast<int>(f);
  std::vector<Eigen::Triplet<double>> entries;
  for (int l : free_local)
    for (Eigen::SparseMatrix<double>::InnerIterator it(E, l); it; ++it)
      entries.emplace_back(free_index[static_cast<size_t>(it.row())],
                           free_index[static_cast<size_t>(l)], it.value());
  const auto f = static_cast<Eigen::Index>(free_local.size());
  Eigen::SparseMatrix<double> A_FF(f, f);
  A_FF.setFromTriplets(entries.begin(), entries.end());
  std::vector<int> order;
  order.reserve(rows.size());
  for (int p : SparseCholesky::amd_ordering(A_FF)) order.push_back(free_local[static_cast<size_t>(p)]);
  for (int v : margin) order.push_back(local[static_cast<size_t>(v)]);
  return order;
}

bool DirichletSolver::Region::build(const Eigen::SparseMatrix<double>& A,
                                    std::span<const int> free_set, int margin_rings) {
  factored = false;
  grow(A, free_set, margin_rings);
  const bool use_supernodal = free_set.size() > kSimplicialFreeRows;
  if (use_supernodal != supernodal) {
    cholesky = SparseCholesky(CholeskyOptions{use_supernodal, true});
    supernodal = use_supernodal;
  }
  const Eigen::SparseMatrix<double> E = embedded(A);
  if (!cholesky.factor(E, elimination_order(E))) {
    failure = "Bandage system of " + std::to_string(free_set.size()) +
              " free vertices: " + cholesky.failure();
    return false;
  }
  cholesky.make_modifiable();
  free.assign(free_set.begin(), free_set.end());
  free_at_refactor = static_cast<int>(free_set.size());
  factored = true;
  return true;
}

DirichletSolver::DirichletSolver(Eigen::SparseMatrix<double> A, DirichletOptions options)
    : options_(options) {
  if (A.rows() != A.cols()) throw std::invalid_argument("DirichletSolver: A not square");
  A.makeCompressed();
  A_ = std::make_shared<const Eigen::SparseMatrix<double>>(std::move(A));
  options_.margin_rings = std::max(options_.margin_rings, 1);
  margin_rings_ = options_.margin_rings;
  ring_of_.assign(static_cast<size_t>(A_->rows()), -1);
}

DirichletSolver::~DirichletSolver() = default;  // next_ joins a background refactor still running
DirichletSolver::DirichletSolver(DirichletSolver&&) noexcept = default;
DirichletSolver& DirichletSolver::operator=(DirichletSolver&&) noexcept = default;

// Rings of A's graph from the current free set out to the farthest vertex of `added` (none of
// them free), or 0 when one lies beyond kMaxMarginRings rings.
int DirichletSolver::rings_to(std::span<const int> added) {
  std::vector<int> reached(region_->free.begin(), region_->free.end());
  for (int v : reached) ring_of_[static_cast<size_t>(v)] = 0;
  size_t found = 0, frontier_begin = 0;
  int ring = 0;
  while (found < added.size() && ring < kMaxMarginRings) {
    ++ring;
    const size_t frontier_end = reached.size();
    for (size_t i = frontier_begin; i < frontier_end; ++i)
      for (Eigen::SparseMatrix<double>::InnerIterator it(*A_, reached[i]); it; ++it)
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

void DirichletSolver::refactor(std::span<const int> free) {
  if (!region_) region_ = std::make_unique<Region>(A_->rows());
  if (!region_->build(*A_, free, margin_rings_)) throw std::runtime_error(region_->failure);
}

bool DirichletSolver::try_update(std::span<const int> free, int& added, int& removed) {
  Region& r = *region_;
  std::vector<int> to_add, to_remove;
  std::set_difference(free.begin(), free.end(), r.free.begin(), r.free.end(),
                      std::back_inserter(to_add));
  std::set_difference(r.free.begin(), r.free.end(), free.begin(), free.end(),
                      std::back_inserter(to_remove));
  added = static_cast<int>(to_add.size());
  removed = static_cast<int>(to_remove.size());
  if (change_too_large(added, removed) || 2 * static_cast<int>(free.size()) < r.free_at_refactor)
    return false;
  for (int v : to_add)
    if (r.local[static_cast<size_t>(v)] < 0) {
      // Grew past the region: the next one gets room for a few dabs of this growth.
      const int rings = rings_to(to_add);
      if (rings > 0) margin_rings_ = std::min(std::max(margin_rings_, 1 + kDabsPerRegion * rings),
                                              kMaxMarginRings);
      return false;
    }
  r.factored = false;  // until every row is in: a failed modification leaves it unusable
  for (int v : to_remove) {
    const int l = r.local[static_cast<size_t>(v)];
    r.local_free[static_cast<size_t>(l)] = 0;
    if (!r.cholesky.delete_row(l)) return false;
  }
  std::vector<int> rows;
  std::vector<double> values;
  for (int v : to_add) {
    const int l = r.local[static_cast<size_t>(v)];
    r.local_free[static_cast<size_t>(l)] = 1;
    rows.clear();
    values.clear();
    for (Eigen::SparseMatrix<double>::InnerIterator it(*A_, v); it; ++it) {
      const int row = r.local[static_cast<size_t>(it.row())];
      if (row >= 0 && r.local_free[static_cast<size_t>(row)]) {
        rows.push_back(row);
        values.push_back(it.value());
      }
    }
    if (!r.cholesky.add_row(l, rows, values)) return false;
  }
  r.free.assign(free.begin(), free.end());
  r.factored = true;
  return true;
}

bool DirichletSolver::adopt_background(bool wait) {
  if (!next_.valid()) return false;
  if (!wait && !next_.ready()) return false;
  std::unique_ptr<Region> done = next_.take();
  if (!done->factored) {  // its free set was not positive definite: nothing to adopt
    spare_ = std::move(done);
    return false;
  }
  spare_ = std::move(region_);
  region_ = std::move(done);
  return true;
}

void DirichletSolver::start_background() {
  if (!options_.background_refactor || next_.valid()) return;
  std::unique_ptr<Region> target =
      spare_ ? std::move(spare_) : std::make_unique<Region>(A_->rows());
  next_ = BackgroundJob<std::unique_ptr<Region>>(
      [A = A_, target = std::move(target), free = region_->free,
       margin = margin_rings_](const std::atomic<bool>&) mutable {
        try {
          target->build(*A, free, margin);
        } catch (const std::exception& e) {
          target->factored = false;
          target->failure = e.what();
        }
        return std::move(target);
      });
}

// RHS −A_FC X_C: the fixed vertices that can couple to F are the region's fixed rows and the
// outer coupling ring — a band around the free set, not the whole free set.
void DirichletSolver::solve_region(const Positions& current, Positions& out) {
  const Region& r = *region_;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(r.rows.size()), 3);
  auto couple = [&](int fixed) {
    const Eigen::RowVector3d x = current.row(fixed);
    for (Eigen::SparseMatrix<double>::InnerIterator it(*A_, fixed); it; ++it) {
      const int l = r.local[static_cast<size_t>(it.row())];
      if (l >= 0 && r.local_free[static_cast<size_t>(l)]) rhs.row(l) -= it.value() * x;
    }
  };
  for (size_t c = 0; c < r.rows.size(); ++c)
    if (!r.local_free[c]) couple(r.rows[c]);
  for (int v : r.coupling) couple(v);
  back_substitute(rhs, out);
}

void DirichletSolver::back_substitute(const Eigen::MatrixXd& region_rhs, Positions& out) {
  const Region& r = *region_;
  const Eigen::MatrixXd solution = r.cholesky.solve(region_rhs);
  for (int v : r.free) out.row(v) = solution.row(r.local[static_cast<size_t>(v)]);
}

void DirichletSolver::solve_free_rhs(const Positions& rhs, Positions& out) {
  if (!region_ || !region_->factored)
    throw std::logic_error("DirichletSolver::solve_free_rhs before solve()");
  if (rhs.rows() != A_->rows() || out.rows() != A_->rows())
    throw std::invalid_argument("DirichletSolver::solve_free_rhs: row count differs from A");
  const Region& r = *region_;
  Eigen::MatrixXd region_rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(r.rows.size()), 3);
  for (int v : r.free) region_rhs.row(r.local[static_cast<size_t>(v)]) = rhs.row(v);
  back_substitute(region_rhs, out);
}

void DirichletSolver::solve(std::span<const int> free, const Positions& current, Positions& out,
                            DirichletStats* stats) {
  if (free.empty()) throw std::invalid_argument("DirichletSolver::solve: empty free set");
  if (current.rows() != A_->rows() || out.rows() != A_->rows())
    throw std::invalid_argument("DirichletSolver::solve: position count differs from A");
  DirichletStats local_stats;
  DirichletStats& s = stats ? *stats : local_stats;
  s = DirichletStats{};
  const auto start = Clock::now();
  const bool have_factor = region_ && region_->factored;
  if (have_factor && std::equal(free.begin(), free.end(), region_->free.begin(),
                                region_->free.end())) {
    s.update = DirichletUpdate::solve_only;
  } else {
    // A finished background region is built around a newer free set with the current margin.
    s.adopted = adopt_background(false);
    if (region_ && region_->factored && try_update(free, s.added, s.removed)) {
      s.update = DirichletUpdate::update;
    } else if (!s.adopted && adopt_background(true) && try_update(free, s.added, s.removed)) {
      s.update = DirichletUpdate::update;
      s.adopted = true;
    } else {
      if (!have_factor) s.added = static_cast<int>(free.size());
      refactor(free);
      s.update = DirichletUpdate::refactor;
      s.adopted = false;  // an adopted region the stroke had outgrown too is not what it solves with
    }
  }
  s.factor_ms = ms_since(start);
  const auto solve_start = Clock::now();
  solve_region(current, out);
  s.solve_ms = ms_since(solve_start);
  s.free_vertices = static_cast<int>(region_->free.size());
  s.region_vertices = static_cast<int>(region_->rows.size());
  s.factor_entries = region_->cholesky.factor_entries();
  // The region is now behind the free set: prepare the next one while the brush moves on.
  if (s.update == DirichletUpdate::update) start_background();
}

}  // namespace sk
