// The 3D viewport: its rectangle in the window, the orbit camera, the display options (wireframe,
// flat shading, selection overlay, heat map), the GL mesh it draws and the version of the shape it
// shows, and the drawing of one view (or the transfer dialog's two) into it. It needs a current GL
// context for its whole life.
#pragma once
#include <cstdint>
#include <string>

#include "app/gui/gl_mesh_view.h"
#include "app/gui/transfer_window.h"
#include "app/ui/camera.h"
#include "app/ui/document_session.h"
#include "render/mesh_renderer.h"

struct GLFWwindow;

namespace sk::gui {

class Viewport {
 public:
  explicit Viewport(const std::string& shader_dir) : programs_(shader_dir) {}

  // The viewport's rectangle in window pixels (origin top-left) this frame; the camera gets its
  // size, or one half's when `split` (the transfer preview shows two views side by side).
  void place(double x, double y, double width, double height, bool split);
  double x() const { return x_; }
  double y() const { return y_; }
  double width() const { return width_; }
  double height() const { return height_; }

  ui::OrbitCamera& camera() { return camera_; }
  render::DrawOptions& draw_options() { return draw_; }
  bool& heat_map() { return heat_map_; }

  // The shape shown besides the session's own (a tool preview, a pose) changed.
  void shown_changed() { ++shown_version_; }
  std::uint64_t shown_version() const { return shown_version_; }
  // A new document: everything is uploaded again.
  void forget_mesh() { view_.sync = {}; }

  // Frames the selected vertices of `shown` (all of them when none is selected) and prints the
  // box and the viewport, so scripts can tell where the parts are drawn.
  void frame(const Positions& shown, const VertexWeights& selection);
  // Draws the session (with `preview` shown instead of its shape when set).
  void render(GLFWwindow* window, const ui::DocumentSession& session, const Positions* preview);
  // Draws the transfer dialog's source and target side by side.
  void render_transfer(GLFWwindow* window, TransferWindow& transfer);

 private:
  struct FramebufferScale {
    int width = 0, height = 0, window_height = 0;
    double scale = 1.0;  // framebuffer pixels per window pixel
  };
  static FramebufferScale framebuffer_scale(GLFWwindow* window);
  // GL viewport + scissor on the window-pixel columns [x, x + w) of the viewport, `trim`
  // framebuffer pixels narrower on the right, with the backdrop drawn in it.
  void place_gl(const FramebufferScale& fb, double x, double w, int trim) const;

  render::MeshPrograms programs_;
  GlMeshView view_;
  ui::OrbitCamera camera_;
  render::DrawOptions draw_;
  bool heat_map_ = false;
  std::uint64_t shown_version_ = 0;
  double x_ = 0, y_ = 0, width_ = 1, height_ = 1;
};

}  // namespace sk::gui
