// What the app needs from a renderer, as an interface (polyscope's render-engine idea) so the
// upload logic is testable without a GPU. The OpenGL implementation lives in app/gui.
#pragma once
#include <Eigen/Core>
#include <cstdint>

#include "core/mesh/mesh.h"
#include "core/mesh/selection.h"

namespace sk::ui {

class MeshView {
 public:
  virtual ~MeshView() = default;
  // New connectivity: rebuilds every buffer.
  virtual void set_mesh(const Topology& topology, const Positions& positions) = 0;
  // Same connectivity, moved vertices: re-uploads positions (and normals) only.
  virtual void update_positions(const Positions& positions) = 0;
  virtual void update_selection(const VertexWeights& weights) = 0;
  // Per-vertex scalar in [0, 1] for the heat map; an empty vector turns it off.
  virtual void update_heat(const Eigen::VectorXf& values) = 0;
  // Per vertex 1 where its part lacks the active sculpt (drawn greyed), else 0.
  virtual void update_greyed(const Eigen::VectorXf& values) = 0;
};

// Per-vertex displacement magnitude |a − b| scaled to [0, 1] by its maximum (all zero if equal).
Eigen::VectorXf displacement_heat(const Positions& a, const Positions& b);

}  // namespace sk::ui

namespace sk::ui {

class DocumentSession;

// What was last uploaded to a view, so sync_view() re-uploads only what changed.
struct ViewSyncState {
  const Topology* topology = nullptr;
  std::uint64_t shape_version = 0, selection_version = 0, preview_version = 0;
  bool heat = false;
};

// Per vertex: 1 on the parts greyed_parts() greys for the session's active sculpt, else 0.
Eigen::VectorXf greyed_vertices(const DocumentSession& session);

// Brings `view` up to date with the session: a new topology → set_mesh; a changed shape (sculpt
// switch, edit, or a new preview result `preview`, numbered by `preview_version`) → positions
// only, with the greyed parts (greyed_vertices); a changed selection → selection only. `heat` shows |shown − rest| as the heat map.
void sync_view(const DocumentSession& session, const Positions* preview,
               std::uint64_t preview_version, bool heat, ViewSyncState& state, MeshView& view);

}  // namespace sk::ui
