// DirichletSolver's cache state machine (none → refactor → solve-only / update / refactor, and
// adopting a region factored in the background) on the bi-Laplacian LᵀL of a grid graph: every
// transition is reached on purpose, and every path gives the answer of an independent fresh solve
// (Eigen SimplicialLDLT of A_FF) to 1e-9 relative. The transition tests run without the background
// refactor (the default), whose timing would make the path taken depend on the machine.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/numerics/dirichlet_solver.h"

namespace {

using sk::DirichletStats;
using sk::DirichletUpdate;
using sk::Positions;

const sk::DirichletOptions kForeground{2, false};
const sk::DirichletOptions kBackground{2, true};

// Grid of side×side vertices, 5-point graph Laplacian L; A = LᵀL (PD on every A_FF, F ≠ all).
struct Grid {
  int side;
  Eigen::SparseMatrix<double> A;
  Positions current;  // fixed rows are read from here: a wavy height field

  explicit Grid(int s) : side(s) {
    const int n = side * side;
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j) {
        const int v = index(i, j);
        int degree = 0;
        for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          if (i + di < 0 || i + di >= side || j + dj < 0 || j + dj >= side) continue;
          t.emplace_back(v, index(i + di, j + dj), -1.0);
          ++degree;
        }
        t.emplace_back(v, v, degree);
      }
    Eigen::SparseMatrix<double> L(n, n);
    L.setFromTriplets(t.begin(), t.end());
    A = Eigen::SparseMatrix<double>(L.transpose()) * L;
    A.makeCompressed();
    current.resize(n, 3);
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        current.row(index(i, j)) << i, j, 3.0 * std::sin(0.3 * i) * std::cos(0.2 * j) + 0.1 * i;
  }
  int index(int i, int j) const { return i * side + j; }

  // Vertices within `radius` (grid units) of (ci, cj), ascending.
  std::vector<int> disk(double ci, double cj, double radius) const {
    std::vector<int> free;
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        if (std::hypot(i - ci, j - cj) <= radius) free.push_back(index(i, j));
    return free;
  }

  // Independent reference: rows F of the minimiser, via Eigen on the extracted A_FF.
  Positions reference(const std::vector<int>& free) const {
    std::vector<int> local(static_cast<size_t>(A.rows()), -1);
    for (size_t k = 0; k < free.size(); ++k) local[static_cast<size_t>(free[k])] = static_cast<int>(k);
    std::vector<Eigen::Triplet<double>> t;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(free.size()), 3);
    for (size_t k = 0; k < free.size(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, free[k]); it; ++it) {
        const int l = local[static_cast<size_t>(it.row())];
        if (l >= 0) t.emplace_back(l, static_cast<int>(k), it.value());
        else rhs.row(static_cast<Eigen::Index>(k)) -= it.value() * current.row(it.row());
      }
    Eigen::SparseMatrix<double> Aff(rhs.rows(), rhs.rows());
    Aff.setFromTriplets(t.begin(), t.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Aff);
    EXPECT_EQ(ldlt.info(), Eigen::Success);
    return ldlt.solve(rhs);
  }
};

// Solves with `solver` and checks the free rows against the reference and every other row is
// left as it was in `out`.
DirichletStats solve_and_check(const Grid& g, sk::DirichletSolver& solver,
                               const std::vector<int>& free) {
  const Positions sentinel = Positions::Constant(g.current.rows(), 3, -7.25);
  Positions out = sentinel;
  DirichletStats stats;
  solver.solve(free, g.current, out, &stats);
  const Positions expected = g.reference(free);
  Positions got(expected.rows(), 3);
  std::vector<char> is_free(static_cast<size_t>(g.current.rows()), 0);
  for (size_t k = 0; k < free.size(); ++k) {
    got.row(static_cast<Eigen::Index>(k)) = out.row(free[k]);
    is_free[static_cast<size_t>(free[k])] = 1;
  }
  EXPECT_LE((got - expected).norm(), 1e-9 * expected.norm())
      << dirichlet_update_name(stats.update) << " with " << free.size() << " free";
  for (int v = 0; v < out.rows(); ++v)
    if (!is_free[static_cast<size_t>(v)]) {
      EXPECT_EQ(out.row(v), sentinel.row(v)) << "row " << v;
    }
  EXPECT_EQ(stats.free_vertices, static_cast<int>(free.size()));
  EXPECT_GE(stats.region_vertices, stats.free_vertices);
  EXPECT_GT(stats.factor_entries, 0);
  return stats;
}

std::vector<int> set_union(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> u;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(u));
  return u;
}

TEST(DirichletSolver, FirstSolveRefactorsThenSameSetIsSolveOnly) {
  Grid g(30);
  sk::DirichletSolver solver(g.A, kForeground);
  const std::vector<int> free = g.disk(15, 15, 6);
  DirichletStats s = solve_and_check(g, solver, free);
  EXPECT_EQ(s.update, DirichletUpdate::refactor);
  EXPECT_EQ(s.added, static_cast<int>(free.size()));
  s = solve_and_check(g, solver, free);
  EXPECT_EQ(s.update, DirichletUpdate::solve_only);
  EXPECT_EQ(s.added + s.removed, 0);
  // New fixed values, same free set: still solve-only, and the answer follows the new values.
  g.current.col(2) *= -0.5;
  s = solve_and_check(g, solver, free);
  EXPECT_EQ(s.update, DirichletUpdate::solve_only);
}

TEST(DirichletSolver, GrowthInsideTheRegionIsARowUpdate) {
  Grid g(30);
  sk::DirichletSolver solver(g.A, kForeground);
  const std::vector<int> free = g.disk(15, 15, 6);
  solve_and_check(g, solver, free);
  // One grid ring more: inside the factored margin (A couples 2 grid rings).
  const std::vector<int> grown = g.disk(15, 15, 7);
  const DirichletStats s = solve_and_check(g, solver, grown);
  EXPECT_EQ(s.update, DirichletUpdate::update);
  EXPECT_EQ(s.added, static_cast<int>(grown.size() - free.size()));
  EXPECT_EQ(s.removed, 0);
}

TEST(DirichletSolver, ShrinkingIsARowUpdateAndRegrowingToo) {
  Grid g(30);
  sk::DirichletSolver solver(g.A, kForeground);
  const std::vector<int> free = g.disk(15, 15, 7);
  solve_and_check(g, solver, free);
  const std::vector<int> shrunk = g.disk(15, 15, 6);
  DirichletStats s = solve_and_check(g, solver, shrunk);
  EXPECT_EQ(s.update, DirichletUpdate::update);
  EXPECT_EQ(s.removed, static_cast<int>(free.size() - shrunk.size()));
  EXPECT_EQ(s.added, 0);
  // Removing and adding in one call (the disk slides by one cell).
  const std::vector<int> slid = g.disk(15, 16, 6);
  s = solve_and_check(g, solver, slid);
  EXPECT_EQ(s.update, DirichletUpdate::update);
  EXPECT_GT(s.added, 0);
  EXPECT_GT(s.removed, 0);
  s = solve_and_check(g, solver, free);
  EXPECT_EQ(s.update, DirichletUpdate::update);
}

TEST(DirichletSolver, GrowthPastTheRegionRefactors) {
  Grid g(40);
  sk::DirichletSolver solver(g.A, kForeground);
  const std::vector<int> free = g.disk(10, 10, 5);
  solve_and_check(g, solver, free);
  // A second disk far away: its vertices are outside the factored region.
  const DirichletStats s = solve_and_check(g, solver, set_union(free, g.disk(30, 30, 2)));
  EXPECT_EQ(s.update, DirichletUpdate::refactor);
  // The new region serves row updates again.
  EXPECT_EQ(solve_and_check(g, solver, set_union(g.disk(10, 10, 6), g.disk(30, 30, 2))).update,
            DirichletUpdate::update);
}

TEST(DirichletSolver, LargeChangesAndCollapsesRefactor) {
  Grid g(60);
  sk::DirichletSolver solver(g.A, kForeground);
  solve_and_check(g, solver, g.disk(30, 30, 10));
  // Many more rows than the break-even of row updates, even though all lie near the region.
  DirichletStats s = solve_and_check(g, solver, g.disk(30, 30, 22));
  EXPECT_EQ(s.update, DirichletUpdate::refactor);
  // Shrinking to less than half of the set the region was built for: a smaller region is cheaper.
  s = solve_and_check(g, solver, g.disk(30, 30, 8));
  EXPECT_EQ(s.update, DirichletUpdate::refactor);
}

// Regions of several thousand rows are ordered differently (nested dissection): the same
// transitions give the same answers there.
// Both factor kinds: a free set of about 3.4k rows is factored simplicial, one of 6.4k
// supernodal and then converted; row adds past the factored pattern follow in both.
TEST(DirichletSolver, LargeRegionsKeepEveryPathExact) {
  for (const int radius : {33, 45}) {
    Grid g(2 * radius + 10);
    const int c = radius + 5;
    sk::DirichletSolver solver(g.A, kForeground);
    EXPECT_EQ(solve_and_check(g, solver, g.disk(c, c, radius)).update, DirichletUpdate::refactor);
    EXPECT_EQ(solve_and_check(g, solver, g.disk(c, c, radius + 1)).update, DirichletUpdate::update);
    EXPECT_EQ(solve_and_check(g, solver, g.disk(c, c, radius + 1)).update,
              DirichletUpdate::solve_only);
    EXPECT_EQ(solve_and_check(g, solver, g.disk(c, c + 1, radius)).update, DirichletUpdate::update);
  }
}

TEST(DirichletSolver, SolveFreeRhsInvertsTheFreeBlock) {
  Grid g(30);
  sk::DirichletSolver solver(g.A, kForeground);
  const std::vector<int> free = g.disk(12, 14, 6);
  Positions out = g.current;
  solver.solve(free, g.current, out);
  solver.solve(g.disk(12, 14, 7), g.current, out);  // an updated factor, not a fresh one
  const std::vector<int> grown = g.disk(12, 14, 7);
  Positions rhs = Positions::Zero(g.current.rows(), 3);
  for (int v : grown) rhs.row(v) = g.current.row(v) * 0.01 + Eigen::RowVector3d(1, -2, 0.5);
  Positions x = Positions::Zero(g.current.rows(), 3);
  solver.solve_free_rhs(rhs, x);
  // A_FF x_F = rhs_F, checked by multiplying back with A restricted to F.
  std::vector<char> is_free(static_cast<size_t>(g.current.rows()), 0);
  for (int v : grown) is_free[static_cast<size_t>(v)] = 1;
  double worst = 0, scale = 0;
  for (int v : grown) {
    Eigen::RowVector3d ax = Eigen::RowVector3d::Zero();
    for (Eigen::SparseMatrix<double>::InnerIterator it(g.A, v); it; ++it)
      if (is_free[static_cast<size_t>(it.row())]) ax += it.value() * x.row(it.row());
    worst = std::max(worst, (ax - rhs.row(v)).norm());
    scale = std::max(scale, rhs.row(v).norm());
  }
  EXPECT_LE(worst, 1e-9 * scale);
}

TEST(DirichletSolver, RejectsBadCallsWithoutChangingState) {
  Grid g(10);
  sk::DirichletSolver solver(g.A, kForeground);
  Positions out = g.current;
  Positions rhs = Positions::Zero(g.current.rows(), 3);
  EXPECT_THROW(solver.solve_free_rhs(rhs, out), std::logic_error);
  EXPECT_THROW(solver.solve({}, g.current, out), std::invalid_argument);
  Positions short_positions = Positions::Zero(5, 3);
  const std::vector<int> free = g.disk(5, 5, 2);
  EXPECT_THROW(solver.solve(free, short_positions, out), std::invalid_argument);
  EXPECT_THROW(sk::DirichletSolver(Eigen::SparseMatrix<double>(3, 4)), std::invalid_argument);
  // Still usable: the first real solve is a refactor with the right answer.
  EXPECT_EQ(solve_and_check(g, solver, free).update, DirichletUpdate::refactor);
}

// A growing stroke with the background refactor on: a call that outgrows the region takes the
// factor prepared meanwhile (waiting for it if needed) instead of refactoring, with exact answers.
// How many calls the current region still serves before one is adopted depends on when the
// background finishes, so the count is compared with the same stroke refactored in the foreground.
struct StrokeCounts {
  int adopted = 0, refactors = 0;
};

StrokeCounts sliding_stroke(const Grid& g, const sk::DirichletOptions& options) {
  sk::DirichletSolver solver(g.A, options);
  StrokeCounts counts;
  for (int k = 0; k < 12; ++k) {
    // A disk sliding right and growing: each call adds a crescent of a few cells.
    const DirichletStats s = solve_and_check(g, solver, g.disk(35, 20 + 1.5 * k, 6 + 0.5 * k));
    counts.adopted += s.adopted;
    counts.refactors += s.update == DirichletUpdate::refactor;
    if (s.adopted) {
      EXPECT_EQ(s.update, DirichletUpdate::update);
    }
  }
  return counts;
}

TEST(DirichletSolver, BackgroundRegionIsAdoptedWhenTheStrokeOutgrowsTheRegion) {
  Grid g(70);
  const StrokeCounts foreground = sliding_stroke(g, kForeground);
  const StrokeCounts background = sliding_stroke(g, kBackground);
  EXPECT_EQ(foreground.adopted, 0);
  EXPECT_GT(foreground.refactors, 2);  // the stroke outgrows its region several times
  EXPECT_GT(background.adopted, 0);
  EXPECT_LT(background.refactors, foreground.refactors);
}

// A solver destroyed (or moved from) while its background refactor runs waits for it safely.
TEST(DirichletSolver, MovingAndDestroyingDuringABackgroundRefactorIsSafe) {
  Grid g(40);
  auto solver = std::make_unique<sk::DirichletSolver>(g.A, kBackground);
  Positions out = g.current;
  solver->solve(g.disk(20, 20, 5), g.current, out);
  solver->solve(g.disk(20, 20, 6), g.current, out);  // an update: starts the background refactor
  sk::DirichletSolver moved = std::move(*solver);
  solver.reset();
  EXPECT_EQ(solve_and_check(g, moved, g.disk(20, 21, 7)).free_vertices,
            static_cast<int>(g.disk(20, 21, 7).size()));
}

}  // namespace
