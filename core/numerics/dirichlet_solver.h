// The interactive solver layer of Bandage: minimise ½ XᵀAX over the rows X_F of a free set F with
// every other row fixed, i.e. solve A_FF X_F = −A_FC X_C (3 columns in one call), for a global
// symmetric matrix A that never changes while F changes with every brush dab.
//
// Precompute/solve split and cache (keyed on the free set; A is fixed per object):
// - solve_only: F unchanged (new positions, e.g. another sculpt): back-substitution only.
// - update:     F changed by a few rows inside the cached region: the simplicial LDLᵀ factor is
//               modified in place, CHOLMOD rowdel per removed and rowadd per added vertex.
// - refactor:   first solve, a jump, a large change or growth past the region: a new region
//               S = F + (margin − 1) rings of A's graph is factored from scratch (the next
//               ring only enters the right-hand side; the margin grows to a few times what
//               one brush dab grew past the region, so a stroke refactors only every few
//               dabs).
// The factor is always of the embedding A_S(F): A_FF on F and the identity on S∖F. Its
// elimination order is F by AMD, then S∖F nearest rings first, and the identity rows carry no
// pattern: a row add grows the factor's pattern (CHOLMOD updates it) and, coming after all of F
// in the order, touches only the end of the factor. So a refactor costs about what factoring
// A_FF alone costs: simplicial for small F; supernodal with the system BLAS for large F (where
// each identity row adds a small fixed cost), then converted to simplicial LDLᵀ for row updates.
// Why: a dab changes a few dozen rows, and a row update costs a small fraction of a factorization
// up to a break-even change size (measured by the Bandage benchmarks, figures in the README).
//
// Background refactor (options.background_refactor, off by default): after a call that changed F, a fresh region
// around it is factored on a helper thread while row updates serve the next dabs; the call that
// outgrows the current region adopts it (waiting for it if needed) and row-updates it to its F.
//
// Threading contract: a DirichletSolver is self-contained and NOT thread-safe. Use one per
// document on one thread at a time (it may be moved between threads between calls). solve() is
// synchronous; callers wanting "newest request wins" run it on a worker thread and simply pass the
// newest free set: skipping intermediate sets is always valid (the difference is just larger).
#pragma once
#include <Eigen/SparseCore>
#include <memory>
#include <span>
#include <vector>

#include "core/base/background_job.h"
#include "core/mesh/mesh.h"
#include "core/numerics/sparse_cholesky.h"

namespace sk {

enum class DirichletUpdate { none, solve_only, update, refactor };
const char* dirichlet_update_name(DirichletUpdate update);

struct DirichletStats {
  DirichletUpdate update = DirichletUpdate::none;
  int free_vertices = 0;
  int added = 0, removed = 0;  // rows modified in place (update) or the change size (refactor)
  int region_vertices = 0;     // |S|, the size of the factored system
  long factor_entries = 0;
  double factor_ms = 0;  // refactorization or row modifications (and any wait for the background)
  double solve_ms = 0;   // right-hand side + back-substitution
  bool adopted = false;  // the factor came from the background refactor (then updated by rows)
};

struct DirichletOptions {
  // Rings of A's graph around F: the outermost carries the fixed values coupled to F through the
  // right-hand side; the inner ones are factored as identity rows, room to grow by row adds
  // before a refactor is needed. The initial margin: growth past the region widens it.
  int margin_rings = 2;
  // After a call that changed F, factor a fresh region around it on a background thread while
  // row updates serve the next calls; a call that outgrows the current region takes (or waits
  // for) that factor instead of refactoring from scratch. Off by default: a brush dab measured in
  // 3D also reaches vertices many graph rings away (across a lip, onto another part), outside any
  // region grown in A's graph, so on a real stroke the prepared region is rarely the one needed
  // and its factorization only takes CPU from the dabs (Live/BandageStroke).
  bool background_refactor = false;
};

class DirichletSolver {
 public:
  // Inputs: A symmetric n×n (full storage) that is positive definite on every principal
  // submatrix A_FF the caller will ask for.
  explicit DirichletSolver(Eigen::SparseMatrix<double> A, DirichletOptions options = {});
  ~DirichletSolver();  // waits for a background refactor still running
  DirichletSolver(DirichletSolver&&) noexcept;
  DirichletSolver& operator=(DirichletSolver&&) noexcept;

  // Inputs: free (sorted, unique, non-empty, < n), current (n×3, fixed rows read from here).
  // Output: rows F of `out` (n×3) are set to the minimiser; no other row is touched.
  // Throws std::runtime_error if A_FF is not positive definite.
  void solve(std::span<const int> free, const Positions& current, Positions& out,
             DirichletStats* stats = nullptr);

  // Back-substitution with a given right-hand side on the free set of the last solve():
  // rows F of `out` (n×3) become A_FF⁻¹ rhs_F (rows F of `rhs`, n×3, are read). Requires a
  // successful solve(); costs what a solve-only call costs.
  void solve_free_rhs(const Positions& rhs, Positions& out);

  // One factored region S ⊇ F with its factor; defined in the .cpp.
  struct Region;

 private:
  void refactor(std::span<const int> free);
  // Row updates for a change inside the region; false if the change must be refactored instead.
  bool try_update(std::span<const int> free, int& added, int& removed);
  int rings_to(std::span<const int> added);
  // Swaps in the background region when it is done, or (wait) once it finishes; false if none.
  bool adopt_background(bool wait);
  void start_background();
  void solve_region(const Positions& current, Positions& out);
  void back_substitute(const Eigen::MatrixXd& region_rhs, Positions& out);

  std::shared_ptr<const Eigen::SparseMatrix<double>> A_;  // shared with the background task
  DirichletOptions options_;
  std::unique_ptr<Region> region_;  // the factor solves use
  std::unique_ptr<Region> spare_;   // recycled for the next background refactor
  BackgroundJob<std::unique_ptr<Region>> next_;  // background refactor in flight, if valid
  int margin_rings_ = 2;      // current margin (options_.margin_rings, widened by growth)
  std::vector<int> ring_of_;  // scratch of rings_to(): −1 everywhere between calls
};

}  // namespace sk
