// The one rule for reusing a tool's precompute (its matrices and factorization) across requests,
// for every front end: the app's live tool, the transfer dialog, the Python handles and, through
// them, the Blender add-on.
//
// A precompute serves a request when it was built for the same input (one topology and rest,
// or one target document) and every setting its tool's table marks `precompute` (Bandage's power
// and Laplacian) is unchanged. Solve-side settings (keep volume, Relax's sweeps, the transfer
// method and mask) and the selection never invalidate it: the solver follows a changed free set
// itself (BandageSolver: row updates or a refactor of its region; Relaxer: a new region), so
// they change only what one solve costs.
#pragma once
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "core/base/settings.h"

namespace sk {

// Inputs: a tool's settings table and two lists of its values in table order (the values a
// precompute was built with, the wanted ones). True when every `precompute` setting is equal.
bool precompute_serves(std::span<const Setting> table, std::span<const double> built,
                       std::span<const double> wanted);

// One solver of a tool, rebuilt only when precompute_serves says it must be. Key identifies the
// input it was built for (a pointer, compared by identity). Not thread-safe: one caller at a time.
template <class Solver, class Key = const void*>
class SolverCache {
 public:
  explicit SolverCache(std::span<const Setting> table) : table_(table) {}

  // Inputs: the input's key, the wanted settings values (table order), and make() returning a
  // std::unique_ptr<Solver> built for them. Output: the cached solver when it serves them, else
  // make()'s (the old one is freed first).
  template <class Make>
  Solver& get(Key key, std::vector<double> values, Make&& make) {
    reused_ = solver_ && key == key_ && precompute_serves(table_, values_, values);
    if (!reused_) {
      solver_.reset();
      solver_ = make();
      key_ = key;
      values_ = std::move(values);
    }
    return *solver_;
  }
  // Whether the last get() kept the cached solver.
  bool reused() const { return reused_; }
  Solver* current() const { return solver_.get(); }
  void reset() { solver_.reset(); }

 private:
  std::span<const Setting> table_;
  std::unique_ptr<Solver> solver_;
  Key key_{};
  std::vector<double> values_;
  bool reused_ = false;
};

}  // namespace sk
