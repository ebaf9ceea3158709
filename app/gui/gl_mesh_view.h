// The OpenGL side of sk::ui::MeshView: forwards to a render::MeshRenderer.
#pragma once
#include "render/mesh_renderer.h"
#include "app/ui/mesh_view.h"

namespace sk::gui {

class GlMeshView : public ui::MeshView {
 public:
  void set_mesh(const Topology& topology, const Positions& positions) override {
    renderer.set_mesh(topology, positions);
  }
  void update_positions(const Positions& positions) override { renderer.update_positions(positions); }
  void update_selection(const VertexWeights& weights) override { renderer.update_selection(weights); }
  void update_heat(const Eigen::VectorXf& values) override { renderer.update_heat(values); }
  void update_greyed(const Eigen::VectorXf& values) override { renderer.update_greyed(values); }

  render::MeshRenderer renderer;
  ui::ViewSyncState sync;
};

}  // namespace sk::gui
