// GPU buffers of one mesh and the passes that draw it: shaded surface (smooth or flat) with
// selection and heat overlays and back-face tint, plus a polygon-edge wireframe. Connectivity is
// uploaded once (set_mesh); a solve re-uploads only positions and normals (update_positions).
#pragma once
#include <Eigen/Core>
#include <array>

#include "core/mesh/mesh.h"
#include "core/mesh/vertex_normal_cache.h"
#include "render/shader_program.h"

namespace sk::render {

struct DrawOptions {
  bool flat_shading = false;
  bool wireframe = false;
  bool show_selection = true;
  bool show_heat = false;
  std::array<float, 3> albedo{0.62f, 0.60f, 0.57f};
  std::array<float, 4> wire_colour{0.08f, 0.09f, 0.11f, 0.55f};
};

// The programs every mesh draw uses; built once per GL context.
struct MeshPrograms {
  ShaderProgram surface, wire, background;
  explicit MeshPrograms(const std::string& shader_dir);
  // Studio backdrop over the current viewport.
  void draw_background() const;

 private:
  unsigned empty_vao_ = 0;
};

class MeshRenderer {
 public:
  MeshRenderer();
  ~MeshRenderer();
  MeshRenderer(const MeshRenderer&) = delete;
  MeshRenderer& operator=(const MeshRenderer&) = delete;

  void set_mesh(const Topology& topology, const Positions& positions);
  void update_positions(const Positions& positions);
  void update_selection(const Eigen::VectorXd& weights);
  void update_heat(const Eigen::VectorXf& values);  // empty = all zero
  void update_greyed(const Eigen::VectorXf& values);  // 1 = drawn greyed; empty = none
  bool empty() const { return num_vertices_ == 0; }
  int num_vertices() const { return num_vertices_; }

  // view and projection: column-major 4×4.
  void draw(const MeshPrograms& programs, const float* view, const float* projection,
            const DrawOptions& options) const;

 private:
  // One float per vertex into `vbo` (zeros when `values` is not one per vertex).
  void upload_scalars(unsigned vbo, const Eigen::VectorXf& values);

  unsigned vao_ = 0, wire_vao_ = 0;
  unsigned position_vbo_ = 0, normal_vbo_ = 0, selection_vbo_ = 0, heat_vbo_ = 0, greyed_vbo_ = 0;
  unsigned triangle_ebo_ = 0, edge_ebo_ = 0;
  int num_vertices_ = 0;
  long triangle_indices_ = 0, edge_indices_ = 0;
  const Topology* topology_raw_ = nullptr;  // for normals
  VertexNormalCache normals_;  // a preview moves a few vertices: only their normals are redone
};

// Reads the framebuffer region (x, y, w, h in pixels, origin bottom-left) and writes it as a PNG,
// top row first. Throws sk::Error naming `path` on failure.
void write_framebuffer_png(const std::string& path, int x, int y, int width, int height);

}  // namespace sk::render
