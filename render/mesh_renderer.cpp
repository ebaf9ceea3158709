#include "render/mesh_renderer.h"

#include <GLFW/glfw3.h>

#include <vector>

namespace sk::render {

MeshPrograms::MeshPrograms(const std::string& dir)
    : surface(dir, "mesh.vert", "mesh.frag"),
      wire(dir, "wire.vert", "wire.frag"),
      background(dir, "background.vert", "background.frag") {
  glGenVertexArrays(1, &empty_vao_);
}

void MeshPrograms::draw_background() const {
  glDisable(GL_DEPTH_TEST);
  background.use();
  background.set("u_top", 0.30f, 0.32f, 0.35f);
  background.set("u_bottom", 0.11f, 0.115f, 0.125f);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
}

MeshRenderer::MeshRenderer() {
  glGenVertexArrays(1, &vao_);
  glGenVertexArrays(1, &wire_vao_);
  unsigned buffers[7];
  glGenBuffers(7, buffers);
  position_vbo_ = buffers[0];
  normal_vbo_ = buffers[1];
  selection_vbo_ = buffers[2];
  heat_vbo_ = buffers[3];
  triangle_ebo_ = buffers[4];
  edge_ebo_ = buffers[5];
  greyed_vbo_ = buffers[6];

  auto attribute = [](unsigned vbo, int location, int components) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  glBindVertexArray(vao_);
  attribute(position_vbo_, 0, 3);
  attribute(normal_vbo_, 1, 3);
  attribute(selection_vbo_, 2, 1);
  attribute(heat_vbo_, 3, 1);
  attribute(greyed_vbo_, 4, 1);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangle_ebo_);
  glBindVertexArray(wire_vao_);
  attribute(position_vbo_, 0, 3);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edge_ebo_);
  glBindVertexArray(0);
}

MeshRenderer::~MeshRenderer() {
  unsigned buffers[7] = {position_vbo_, normal_vbo_, selection_vbo_, heat_vbo_, triangle_ebo_, edge_ebo_, greyed_vbo_};
  glDeleteBuffers(7, buffers);
  glDeleteVertexArrays(1, &vao_);
  glDeleteVertexArrays(1, &wire_vao_);
}

void MeshRenderer::set_mesh(const Topology& topology, const Positions& positions) {
  topology_raw_ = &topology;
  normals_ = VertexNormalCache{};
  num_vertices_ = topology.num_vertices();
  // Fan triangulation for the surface only; the wireframe uses the polygon edges.
  std::vector<unsigned> triangles;
  triangles.reserve(static_cast<std::size_t>(topology.face_vertices().size()) * 2);
  for (int f = 0; f < topology.num_faces(); ++f) {
    auto face = topology.face(f);
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      triangles.push_back(static_cast<unsigned>(face[0]));
      triangles.push_back(static_cast<unsigned>(face[k]));
      triangles.push_back(static_cast<unsigned>(face[k + 1]));
    }
  }
  std::vector<unsigned> edges;
  edges.reserve(topology.edges().size() * 2);
  for (const auto& e : topology.edges()) {
    edges.push_back(static_cast<unsigned>(e[0]));
    edges.push_back(static_cast<unsigned>(e[1]));
  }
  triangle_indices_ = static_cast<long>(triangles.size());
  edge_indices_ = static_cast<long>(edges.size());
  glBindVertexArray(0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangle_ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size() * 4), triangles.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edge_ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(edges.size() * 4), edges.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);

  const GLsizeiptr n = num_vertices_;
  for (unsigned vbo : {position_vbo_, normal_vbo_}) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, n * 12, nullptr, GL_DYNAMIC_DRAW);
  }
  const std::vector<float> zeros(static_cast<std::size_t>(n), 0.f);
  for (unsigned vbo : {selection_vbo_, heat_vbo_, greyed_vbo_}) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, n * 4, zeros.data(), GL_DYNAMIC_DRAW);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  update_positions(positions);
}

void MeshRenderer::update_positions(const Positions& positions) {
  if (!topology_raw_ || positions.rows() != num_vertices_) return;
  const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> p = positions.cast<float>();
  const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> n =
      normals_.update(*topology_raw_, positions).cast<float>();
  glBindBuffer(GL_ARRAY_BUFFER, position_vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(p.size() * 4), p.data());
  glBindBuffer(GL_ARRAY_BUFFER, normal_vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(n.size() * 4), n.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void MeshRenderer::update_selection(const Eigen::VectorXd& weights) {
  if (weights.size() != num_vertices_) return;
  const Eigen::VectorXf w = weights.cast<float>();
  glBindBuffer(GL_ARRAY_BUFFER, selection_vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(w.size() * 4), w.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void MeshRenderer::update_heat(const Eigen::VectorXf& values) { upload_scalars(heat_vbo_, values); }

void MeshRenderer::update_greyed(const Eigen::VectorXf& values) { upload_scalars(greyed_vbo_, values); }

void MeshRenderer::upload_scalars(unsigned vbo, const Eigen::VectorXf& values) {
  const Eigen::VectorXf v = values.size() == num_vertices_ ? values : Eigen::VectorXf::Zero(num_vertices_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(v.size() * 4), v.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void MeshRenderer::draw(const MeshPrograms& programs, const float* view, const float* projection,
                        const DrawOptions& options) const {
  if (empty()) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  // Push the surface back a little so the wireframe on top of it passes the depth test.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  const ShaderProgram& s = programs.surface;
  s.use();
  s.set("u_view", view);
  s.set("u_projection", projection);
  s.set("u_flat", options.flat_shading);
  s.set("u_show_selection", options.show_selection);
  s.set("u_show_heat", options.show_heat);
  s.set("u_albedo", options.albedo[0], options.albedo[1], options.albedo[2]);
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(triangle_indices_), GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  if (options.wireframe) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    const ShaderProgram& w = programs.wire;
    w.use();
    w.set("u_view", view);
    w.set("u_projection", projection);
    w.set("u_colour", options.wire_colour[0], options.wire_colour[1], options.wire_colour[2],
          options.wire_colour[3]);
    glBindVertexArray(wire_vao_);
    glDrawElements(GL_LINES, static_cast<GLsizei>(edge_indices_), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_BLEND);
  }
  glBindVertexArray(0);
}

}  // namespace sk::render
