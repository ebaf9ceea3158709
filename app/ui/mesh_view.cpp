#include "app/ui/mesh_view.h"

namespace sk::ui {

Eigen::VectorXf displacement_heat(const Positions& a, const Positions& b) {
  Eigen::VectorXf heat = (a - b).rowwise().norm().cast<float>();
  const float peak = heat.size() ? heat.maxCoeff() : 0.f;
  if (peak > 0) heat /= peak;
  return heat;
}

}  // namespace sk::ui

#include "app/ui/document_session.h"

namespace sk::ui {

Eigen::VectorXf greyed_vertices(const DocumentSession& session) {
  const int active = session.active_sculpt();
  const std::string sculpt = active < 0 ? "" : session.document().sculpts[static_cast<size_t>(active)].name;
  const std::vector<Part>& parts = session.parts();
  const PartMask greyed = greyed_parts(parts, sculpt);
  Eigen::VectorXf values = Eigen::VectorXf::Zero(session.num_vertices());
  for (size_t p = 0; p < parts.size(); ++p)
    if (greyed[p]) values.segment(parts[p].first_vertex, parts[p].vertex_count).setOnes();
  return values;
}

void sync_view(const DocumentSession& session, const Positions* preview,
               std::uint64_t preview_version, bool heat, ViewSyncState& state, MeshView& view) {
  const Topology* topology = session.document().topology.get();
  const bool new_mesh = topology != state.topology;
  const bool new_shape = new_mesh || session.shape_version() != state.shape_version ||
                         preview_version != state.preview_version || heat != state.heat;
  if (!new_shape && session.selection_version() == state.selection_version) return;
  if (new_shape) {  // (a new mesh is a new shape too)
    Positions scratch;
    const Positions& shown = session.shown_positions(preview, scratch);
    if (new_mesh) view.set_mesh(*topology, shown);
    else view.update_positions(shown);
    view.update_greyed(greyed_vertices(session));
    if (heat) view.update_heat(displacement_heat(shown, session.document().rest));
    else if (state.heat || new_mesh) view.update_heat(Eigen::VectorXf());
  }
  if (new_mesh || session.selection_version() != state.selection_version)
    view.update_selection(session.selection());
  state = {topology, session.shape_version(), session.selection_version(), preview_version, heat};
}

}  // namespace sk::ui
