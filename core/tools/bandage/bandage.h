// Bandage (§3 of "Sculpt Processing for Character Rigging"): replaces a painted region of a
// collapsed or entangled pose with the smooth surface that minimises the Laplacian energy of the
// WHOLE mesh, ‖L X‖²_M summed over every vertex, with every unpainted vertex fixed. For power k
// the system is A_FF X_F = −A_FC X_C with A = K (M⁻¹K)^(k−1) (K, M: stiffness and lumped mass of
// the Laplacian, built on the REST mesh); the result is C^(k−1) across the selection border.
//
// Selection semantics: weight > 0 = free. The bandaged positions are blended with the input by the
// weight (soft brush falloff); unselected vertices are copied bit for bit.
//
// Threading contract: a BandageSolver is self-contained (it owns its matrices and factor; the
// topology it shares is immutable) and NOT thread-safe. Keep one per document, call it from one
// thread at a time — typically the app's bandage worker, which always takes the newest request
// and drops older ones. Passing a free set that differs from the previous call by any amount is
// always valid; only the cost changes (solve-only < update < refactor, see bandage_solver.h).
#pragma once
#include <string>

#include "core/numerics/dirichlet_solver.h"
#include "core/geometry/laplacian.h"
#include "core/mesh/mesh.h"
#include "core/mesh/selection.h"
#include "core/tools/bandage/bandage_settings.h"

namespace sk {

// Defaults and ranges: bandage_settings.h (kBandageSettings).
struct BandageOptions {
  int power = bandage_settings::power.fallback;  // 1 membrane, 2 thin plate, 3 minimal variation
  LaplacianKind laplacian = static_cast<LaplacianKind>(bandage_settings::laplacian.fallback);
  // Keep volume: the smooth fill shrinks tubes (a bent elbow loses volume). When on, the energy is minimised subject to every touched closed
  // component having its REST volume: the fill is moved along its smoothest volume-changing
  // displacement A_FF⁻¹ ∇V_F (C^(k−1) at the border like the fill; one extra back-substitution
  // per step, re-evaluated until it settles) by the amplitude that gives the exact volume.
  // Open components are left as filled, with a message.
  bool keep_volume = bandage_settings::keep_volume.fallback != 0;
};

struct BandageStats {
  DirichletUpdate update = DirichletUpdate::none;  // none = nothing solved (empty selection)
  int free_vertices = 0;
  int added = 0, removed = 0;  // free-set change handled by this call
  double volume_change = 0;    // keep_volume: Σ over touched components of ΔV / rest volume
  int volume_steps = 0;        // keep_volume: outer steps (one back-substitution each)
  int region_vertices = 0;     // rows of the factored system (free set plus margin)
  long factor_entries = 0;     // stored entries of its factor (what one back-substitution streams)
  double factor_ms = 0, solve_ms = 0, total_ms = 0;
  std::string message;  // human-readable note (e.g. why nothing was done)
};

// Inputs: Laplacian, power k ≥ 1. Output: the symmetric energy matrix K (M⁻¹K)^(k−1).
Eigen::SparseMatrix<double> bandage_energy_matrix(const Laplacian& laplacian, int power);

class BandageSolver {
 public:
  // Inputs: shared connectivity, rest positions (the Laplacian's geometry), options.
  // Precomputes L, M and A once (O(n)); throws sk::Error("bandage", …) for a bad power.
  BandageSolver(TopologyPtr topology, const Positions& rest, BandageOptions options = {});

  // Inputs: current positions (the pose or sculpt to fix, n×3) and selection weights (n, in
  // [0, 1]). Output: the bandaged positions. An empty selection returns `current` unchanged
  // with stats->message set. Throws sk::Error naming "selection" when a selection covers a
  // whole connected component (nothing would anchor the fill there) or has bad weights, naming
  // "positions" for non-finite or mis-sized input, and "bandage" if the result is not finite.
  Positions solve(const Positions& current, const VertexWeights& selection,
                  BandageStats* stats = nullptr);
  // Same, writing into `out` (resized to n×3 if needed). Interactive callers keep `out` alive
  // between calls so a 200k-vertex result does not cost a fresh 4.8 MB allocation per dab.
  void solve(const Positions& current, const VertexWeights& selection, Positions& out,
             BandageStats* stats = nullptr);

  // True when this solver was built for this topology and rest and its precompute serves
  // `options` (solver_cache.h's rule); keep_volume is switched with set_keep_volume().
  bool matches(const TopologyPtr& topology, const Positions& rest,
               const BandageOptions& options) const;
  void set_keep_volume(bool on) { options_.keep_volume = on; }

  const BandageOptions& options() const { return options_; }

 private:
  void check_components(std::span<const int> free) const;
  void restore_rest_volume(std::span<const int> free, const VertexWeights& selection,
                           Positions& result, BandageStats& stats);
  std::vector<char> closed_touched_components(std::span<const int> free,
                                              std::string& message) const;

  TopologyPtr topology_;
  Positions rest_;
  BandageOptions options_;
  std::vector<int> component_size_;
  std::vector<double> component_rest_volume_;
  std::vector<char> component_closed_;
  double rest_diagonal_ = 0;  // how far keep volume may move a vertex
  Positions volume_gradient_, volume_direction_;  // keep-volume scratch, zero between calls
  DirichletSolver solver_;
};

// Throws sk::Error("bandage", …) for an option outside its kBandageSettings range.
void check_bandage_options(const BandageOptions& options);

// The options as values of kBandageSettings, in table order (the solver cache's key).
std::vector<double> setting_values(const BandageOptions& options);

// One-shot convenience (the CLI): builds a solver and solves once.
Positions bandage(TopologyPtr topology, const Positions& rest, const Positions& current,
                  const VertexWeights& selection, const BandageOptions& options,
                  BandageStats* stats = nullptr);

}  // namespace sk
