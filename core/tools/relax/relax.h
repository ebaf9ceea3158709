// Rest-aware Relax (§4 of Pixar's "Sculpt Processing for Character Rigging", after de Goes et al.
// 2018 "Patch-Based Surface Relaxation"). The 2018 talk is not public in full: this formulation is
// reconstructed from the patent abstract (US10740968B2) and public re-implementations.
//
// Precompute on the rest mesh X̄ (once per topology + rest): span-aware weights w_ij from decal
// maps (decal_map.h) and rest Laplacian coordinates δ̄_i = Σ_j w_ij (x̄_j − x̄_i).
// Explicit solver (Jacobi sweeps, parallel over the selected region):
//   δ_i = Σ_j w_ij (x_j − x_i),  C_i = Σ_j w_ij (x_j − x_i)(x̄_j − x̄_i)ᵀ + λ_i n_i n̄_iᵀ,
//   R_i = polar rotation of C_i,  x_i ← x_i + s_i h (δ_i − α R_i δ̄_i),
// with n_i, n̄_i the current and rest 1-ring normals (the term makes R_i unique on planar rings and
// keeps rigid motions exact) and s_i the painted weight. α = 1 restores the rest detail up to a
// local rotation, α = 0 is span-aware smoothing (keeps the modelled edge spans, shrinks). With
// volume β > 0 the step is also taken in the current 1-ring's decal chart, lifted back onto the
// current 1-ring fan (so the vertex stays on the surface) and blended with the 3-D step by β.
// Implicit solver (beyond the talk): fix R_i, solve min Σ_{i moving} ‖δ_i(X) − α R_i δ̄_i‖² for the
// moving vertices with all others fixed (sparse Cholesky of LᵀL restricted to the region, cached
// per region), re-estimate R_i (closest_rotation), repeat `implicit_steps` times.
//
// Which solver: explicit sweeps remove high-frequency noise in 5–20 iterations at
// O(region · iterations) and give a smooth preview while painting, but move tangential span errors
// only diffusively, so slid edge loops come back slowly. The implicit solve reaches the fixed
// point δ = α R δ̄ in a step or two, so use it for slid edge loops and large rotations of the rest
// detail. Because it converges, it
// also restores the rest's metric inside the region: it undoes sculpted stretching and bulging
// (on the ICT smile it returns the region to the neutral), so paint only the damaged area. It costs
// a factorization per new region (cached while the region is unchanged) and ignores `step`,
// `iterations`, `rotation_interval` and `volume`.
//
// Threading contract: construction is the expensive, read-only precompute. relax() may be called
// from one thread at a time per Relaxer (it keeps a per-region factorization cache and scratch
// buffers); its sweeps run on a team of up to `threads` threads (core/numerics/parallel.h). Use
// one Relaxer per worker thread for concurrent relaxes. Inputs are only read.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/selection.h"
#include "core/tools/relax/relax_settings.h"

namespace sk {

// Defaults and ranges: relax_settings.h (kRelaxSettings).
struct RelaxOptions {
  int iterations = relax_settings::iterations.fallback;  // explicit sweeps
  double step = relax_settings::step.fallback;           // h, the paper's half step
  double alpha = relax_settings::alpha.fallback;         // rest influence α
  double volume = relax_settings::volume.fallback;       // β: weight of the chart step
  bool pin_border = relax_settings::pin_border.fallback != 0;  // pin selected border vertices
  RelaxSolver solver = static_cast<RelaxSolver>(relax_settings::solver.fallback);
  int implicit_steps = relax_settings::implicit_steps.fallback;  // local/global rounds
  // Explicit: re-fit R_i every this many sweeps (1 = every sweep, as in the formulation). A refit
  // sweep costs several plain ones; lagging it by a few sweeps barely changes the restoration and
  // keeps rest and rigid motions exact fixed points.
  int rotation_interval = relax_settings::rotation_interval.fallback;
  int threads = relax_settings::threads.fallback;  // explicit: 0 = one per core
};

// Throws sk::Error("relax", …) naming the first option outside its kRelaxSettings range.
void check_relax_options(const RelaxOptions& options);

struct RelaxStats {
  int moving_vertices = 0;        // selected, not pinned
  int pinned_border_vertices = 0; // selected but pinned by pin_border
  int rotation_steps = 0;         // explicit: Newton steps of the rotation fits, all vertices
  int factorizations = 0;         // implicit: 1 when the region's factor was (re)computed
};

class Relaxer {
 public:
  // Inputs: topology and rest positions (n×3, finite). Throws sk::Error on size mismatch or
  // non-finite rest positions.
  Relaxer(TopologyPtr topology, const Positions& rest);
  ~Relaxer();
  Relaxer(const Relaxer&) = delete;
  Relaxer& operator=(const Relaxer&) = delete;

  // Inputs: current positions (n×3), selection weights (n, in [0, 1]; > 0 = selected), options.
  // Output: relaxed positions; rows of unmoved vertices are bit-for-bit copies of `current`.
  // Throws sk::Error for size mismatches, non-finite input or out-of-range options.
  Positions relax(const Positions& current, const VertexWeights& selection,
                  const RelaxOptions& options, RelaxStats* stats = nullptr);
  // Same, overwriting only the moved rows of `shape`: apart from one scan of the selection
  // weights, the cost is proportional to the selected region, not the mesh.
  void relax_in_place(Positions& shape, const VertexWeights& selection,
                      const RelaxOptions& options, RelaxStats* stats = nullptr);

  // Vertices whose rest ring got uniform weights (degenerate decal map or collinear spokes).
  int num_uniform_fallback_vertices() const { return uniform_fallbacks_; }
  // Span-aware weight of ring(v)[k] (for tests and tools).
  double weight(int v, int k) const { return weight_[row_start_[v] + k]; }

  struct Region;         // CSR restricted to the moving vertices and their 1-ring halo
  struct ImplicitCache;  // factorization of the last region

 private:
  // Positions in the region's local order (3 per vertex, then one padding entry so that the
  // sweeps load each vertex as one 4-wide vector), double-buffered for Jacobi sweeps.
  using Buffers = std::array<std::vector<double>, 2>;
  // The region of this selection; rebuilt only when the selection or pin_border changes.
  const Region& region_for(const VertexWeights& selection, bool pin_border);
  void run_explicit(const Region& region, Buffers& x, const RelaxOptions& options,
                    RelaxStats& stats);
  void run_implicit(const Region& region, Buffers& x, const RelaxOptions& options,
                    RelaxStats& stats);

  TopologyPtr topology_;
  // Full-mesh CSR over ring order: neighbour, weight, w·(x̄_j − x̄_i), rest chart spoke ū.
  std::vector<int> row_start_, neighbour_;
  std::vector<double> weight_;
  std::vector<Eigen::Vector3d> weighted_rest_edge_;
  std::vector<Eigen::Vector2d> rest_spoke_;
  std::vector<Eigen::Vector3d> rest_delta_, rest_normal_;
  std::vector<Eigen::Vector2d> rest_chart_delta_;  // Σ w ū
  std::vector<double> normal_weight_;              // λ_i
  std::vector<char> closed_ring_;
  int uniform_fallbacks_ = 0;
  std::vector<int> local_index_;  // scratch, −1 outside the current region
  std::unique_ptr<Region> region_;
  Buffers positions_;
  std::vector<Eigen::Matrix3d> rotation_;     // explicit: R_i, warm start between sweeps
  std::vector<Eigen::Vector3d> target_;       // explicit: α R_i δ̄_i
  std::unique_ptr<ImplicitCache> implicit_;
};

}  // namespace sk
