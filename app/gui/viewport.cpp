#include "app/gui/viewport.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

#include "app/gui/gl_matrix.h"

namespace sk::gui {

void Viewport::place(double x, double y, double width, double height, bool split) {
  x_ = x;
  y_ = y;
  width_ = width;
  height_ = height;
  camera_.width = split ? width / 2 : width;
  camera_.height = height;
}

void Viewport::frame(const Positions& p, const VertexWeights& selection) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  bool any = false;
  for (int i = 0; i < p.rows(); ++i) {
    if (selection[i] > 0) {
      lo = lo.cwiseMin(p.row(i).transpose());
      hi = hi.cwiseMax(p.row(i).transpose());
      any = true;
    }
  }
  if (!any) {
    lo = p.colwise().minCoeff().transpose();
    hi = p.colwise().maxCoeff().transpose();
  }
  camera_.width = width_;
  camera_.height = height_;
  camera_.frame(0.5 * (lo + hi), std::max(0.5 * (hi - lo).norm(), 1e-3));
  std::printf("sculptkit: framed %s box min (%.6g, %.6g, %.6g) max (%.6g, %.6g, %.6g) in viewport %gx%g+%g+%g\n",
              any ? "selection" : "mesh", lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z(), width_, height_, x_, y_);
  std::fflush(stdout);
}

Viewport::FramebufferScale Viewport::framebuffer_scale(GLFWwindow* window) {
  FramebufferScale fb;
  int win_w = 0;
  glfwGetFramebufferSize(window, &fb.width, &fb.height);
  glfwGetWindowSize(window, &win_w, &fb.window_height);
  fb.scale = win_w > 0 ? double(fb.width) / win_w : 1.0;
  return fb;
}

void Viewport::place_gl(const FramebufferScale& fb, double x, double w, int trim) const {
  const int px = static_cast<int>(x * fb.scale);
  const int py = static_cast<int>((fb.window_height - y_ - height_) * fb.scale);
  const int pw = static_cast<int>(w * fb.scale) - trim, ph = static_cast<int>(height_ * fb.scale);
  glViewport(px, py, pw, ph);
  glEnable(GL_SCISSOR_TEST);
  glScissor(px, py, pw, ph);
  programs_.draw_background();
}

void Viewport::render(GLFWwindow* window, const ui::DocumentSession& session, const Positions* preview) {
  const FramebufferScale fb = framebuffer_scale(window);
  place_gl(fb, x_, width_, 0);
  ui::sync_view(session, preview, shown_version_, heat_map_, view_.sync, view_);
  const auto view = to_gl(camera_.view());
  const auto projection = to_gl(camera_.projection());
  render::DrawOptions options = draw_;
  options.show_heat = heat_map_;
  view_.renderer.draw(programs_, view.data(), projection.data(), options);
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, fb.width, fb.height);
}

void Viewport::render_transfer(GLFWwindow* window, TransferWindow& transfer) {
  const FramebufferScale fb = framebuffer_scale(window);
  const double half = width_ / 2;
  transfer.render(programs_, camera_, half, height_, draw_,
                  [&](int side) { place_gl(fb, x_ + side * half, half, side == 0 ? 2 : 0); });
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, fb.width, fb.height);
}

}  // namespace sk::gui
