// Correctives made in pose: the rest-space delta that, added under linear blend skinning, takes
// the posed mesh to a fixed posed mesh, stored as a morph target with the pose it was made in.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/document.h"
#include "core/rig/pose.h"
#include "core/rig/skin.h"

namespace sk {

struct CorrectiveOptions {
  // A vertex whose blended matrix has σ_min < singular_ratio · σ_ref (σ_ref: the largest σ_max
  // over the moved vertices) is solved by the regularised least squares, not inverted.
  double singular_ratio = 0.05;
  // Weight of the edge term Σ |d_i − d_j|² of that least squares, in units of σ_ref².
  double smoothness = 1e-2;
  // A vertex within this fraction of the fixed mesh's bounding-box diagonal of its posed position
  // counts as not moved by the fix (its delta is exactly zero); 0: only identical positions.
  double static_tolerance = 0;
};

struct CorrectiveStats {
  int moved = 0;               // vertices the fix moves
  int regularised = 0;         // of those, solved by the regularised least squares
  double max_residual = 0;     // max |skin(base + d) − fixed| over all vertices (document units)
  double max_inverted_residual = 0;  // the same over the inverted (not regularised) vertices
};

// Inputs: topology, per vertex blended skinning matrix (n), base = rest + active shapes (n×3), the
// posed mesh the fix was made on (n×3: base skinned), fixed posed positions (n×3). Output: deltas
// d (n×3) with posed + L·d = fixed (L: the blend's linear part) where L is invertible, the
// regularised least squares elsewhere, exactly 0 where fixed equals posed.
Positions invert_skinning(const Topology& topology, const std::vector<BlendedMatrix>& blended,
                          const Positions& base, const Positions& posed, const Positions& fixed,
                          const CorrectiveOptions& options = {}, CorrectiveStats* stats = nullptr);

// Inputs: skinned glTF document, its rig, a pose, fixed posed positions (n×3). Output: the
// corrective as a full sculpt (rest + d): what skinning adds back on top of the pose's shapes.
Positions corrective_sculpt(const Document& doc, const Rig& rig, const Pose& pose, const Positions& fixed,
                            const CorrectiveOptions& options = {}, CorrectiveStats* stats = nullptr);

// Mesh extras key: per corrective target name, the pose it was made in (animation, time, and the
// local rotation [x, y, z, w] and translation of every joint, by node name).
inline constexpr const char* kCorrectivePosesKey = "sculptkit_corrective_poses";

// Appends sculpt `name` (full positions, n×3) to the document and records `pose` under
// kCorrectivePosesKey in the extras of every mesh it moves, so that the write appends it as a
// target after the mesh's existing ones. Throws sk::Error(doc.path, …) if the name is taken.
void add_corrective(Document& doc, const std::string& name, const Positions& sculpt, const Rig& rig,
                    const Pose& pose);

}  // namespace sk
