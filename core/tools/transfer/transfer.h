// Sculpt Transfer (Pixar, "Sculpt Processing for Character Rigging", §2): refit a source
// character's sculpts onto a target character with the same connectivity but a different shape
// and world orientation. Precompute once per target (the factored edge Laplacian K) and once per
// source rest (per-face rotations and right-hand-side operators), then solve any number of
// sculpts by back-substitution, many right-hand sides per pass.
//
// Per face f (triangles, quads and n-gons alike), with edge matrices dȲ (source rest),
// dY (source sculpt), dX̄ (target rest), each augmented by the column √area·n̂:
//   F̄_f = argmin ‖[dY|√a n̂] − F [dȲ|√ā n̂̄]‖²   (full rank even for planar polygons)
//   R_f = closest rotation of [dX̄|·][dȲ|·]ᵀ    (Kabsch, never a reflection; pixar only)
//   F_f = R_f F̄_f R_fᵀ  (pixar)  or  F̄_f  (sp04, Sumner–Popović 2004)
//   X   = argmin Σ_f w_f ‖dX_f − F_f dX̄_f‖²,  K = Σ_f w_f D_fᵀD_f factored once per target.
//
// Static vertices and translation (K has a 3-D null space per connected component): per
// component of the weighted face graph, with d_i = source displacement of vertex i and
// "static" = |d_i| ≤ tol:
//   - every vertex static → the component is the target rest, bit for bit;
//   - some static        → the static vertices are held exactly at the target rest (Dirichlet)
//                          and the moved ones solved with K restricted to them (one extra
//                          factorization per distinct moved set, ordered like K; sculpts
//                          sharing a set share it);
//   - none static        → solved with the shared factor, then translated so the component's
//                          mean displacement is R_c·mean(d_i), R_c the Kabsch rotation of the
//                          source component onto the target's (identity for sp04): a rigidly
//                          moved part moves by the rotated displacement.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/tools/transfer/transfer_settings.h"

namespace sk {

// Defaults and ranges: transfer_settings.h (kTransferSettings).
struct TransferOptions {
  TransferMethod method = static_cast<TransferMethod>(transfer_settings::method.fallback);
  // A source vertex is static when it moves at most this × the source rest's bbox diagonal.
  double static_tolerance = transfer_settings::static_tolerance.fallback;
  // Optional per-target-vertex weights in [0, 1] (empty = 1 everywhere): output = rest +
  // mask · (transferred − rest).
  Eigen::VectorXd mask;
  // true: static vertices of partly moved parts stay exactly at the target rest (one extra
  // factorization per distinct moved set). false: every sculpt uses only the shared factor and
  // the static vertices just fix the part's translation (their mean displacement is zero); they
  // may then drift slightly (a few percent of the motion on a face's jawOpen).
  bool hold_static_vertices = transfer_settings::hold_static_vertices.fallback != 0;
  // Sculpts back-substituted per pass (3 columns each); bounds the RHS memory.
  int sculpts_per_solve = transfer_settings::sculpts_per_solve.fallback;
  int threads = transfer_settings::threads.fallback;  // face/vertex loops; 0 = hardware concurrency
};

// Throws sk::Error("transfer", …) for an option outside its kTransferSettings range, naming
// "mask" for a mask weight outside [0, 1]. Front ends that take raw values (the Python module)
// call it; transfer_sculpts does not repeat it, because adding the call there changed the last
// bit of a few ICT transfer coordinates (the CLI's files must stay byte-identical).
void check_transfer_options(const TransferOptions& options);

// Called after each sculpt is assembled and after each block is solved, with the fraction of
// the work done in [0, 1]. Return false to cancel; the solve stops at the next call.
using TransferProgress = std::function<bool(double fraction)>;

namespace detail {
struct TransferTargetData;  // the precompute's internals, in transfer.cpp
}

// Everything that depends only on the target: connectivity, rest, face weights, the connected
// parts and the factored edge Laplacian K. Built by precompute_transfer_target(), read by
// transfer_sculpts(); movable, not copyable.
class TransferTarget {
 public:
  TransferTarget(TransferTarget&&) noexcept;
  TransferTarget& operator=(TransferTarget&&) noexcept;
  ~TransferTarget();

  const TopologyPtr& topology() const;
  const Positions& rest() const;  // #V × 3
  // Target faces too degenerate to fit (weight 0 in K).
  int num_degenerate_faces() const;
  // Connected components of the weighted face graph (what K's translation null space follows).
  int num_components() const;
  // K = Σ_f w_f D_fᵀ D_f, lower triangle (#V × #V), and the vertex held at u = 0 in each
  // component; the factor is K with those rows and columns replaced by the identity.
  const Eigen::SparseMatrix<double>& laplacian() const;
  std::span<const int> pinned_vertices() const;
  // Stored entries of the factor (a value and a row index each).
  long factor_entries() const;

 private:
  explicit TransferTarget(std::unique_ptr<detail::TransferTargetData> data);
  std::unique_ptr<detail::TransferTargetData> data_;

  friend TransferTarget precompute_transfer_target(TopologyPtr, const Positions&, const std::string&);
  friend struct TransferTargetAccess;
};

// Inputs: target topology and rest positions (rows = topology vertices). Output: the factored
// precompute. Throws sk::Error naming `target_name` on a size mismatch or a failed factorization.
TransferTarget precompute_transfer_target(TopologyPtr topology, const Positions& target_rest,
                                          const std::string& target_name = "target");

struct TransferResult {
  std::vector<Positions> sculpts;  // target-shaped sculpts, in input order (fewer if cancelled)
  bool cancelled = false;
  int degenerate_target_faces = 0;  // weight 0 in K
  int degenerate_source_faces = 0;  // took the mean transform of their nearest valid neighbours
};

// Inputs: the target precompute, the source rest (same vertex count) and source sculpts (full
// positions). Output: transferred sculpts. Throws sk::Error on size mismatches.
TransferResult transfer_sculpts(const TransferTarget& target, const Positions& source_rest,
                                std::span<const Positions* const> source_sculpts,
                                const TransferOptions& options = {},
                                const TransferProgress& progress = {});

}  // namespace sk
