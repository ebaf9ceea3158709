#include "app/ui/stroke.h"

#include <cmath>

namespace sk::ui {

void Stroke::forget_mesh() {
  picker_.reset();
  brush_.forget_mesh();
}

void Stroke::update_picker(const DocumentSession& session, std::uint64_t preview_version,
                           const ShownPositions& shown) {
  const std::uint64_t shape = session.shape_version();
  Positions scratch;
  if (!picker_) {
    picker_ = std::make_unique<RayCaster>(session.document().topology, shown(scratch));
  } else if (shape != picker_shape_version_ || preview_version != picker_preview_version_) {
    picker_->refit(shown(scratch));
  } else {
    return;
  }
  picker_shape_version_ = shape;
  picker_preview_version_ = preview_version;
}

bool Stroke::handle(const PointerInput& input, OrbitCamera& camera, DocumentSession& session,
                    const ShownPositions& shown, const PartOfVertex& part_of) {
  hover_.reset();
  if (input.in_viewport && input.can_paint && picker_ && !navigating_) {
    const Ray ray = camera.ray_through(input.x, input.y);
    hover_ = picker_->cast(ray.origin, ray.direction);
  }
  const double dx = input.window_x - last_x_, dy = input.window_y - last_y_;
  last_x_ = input.window_x;
  last_y_ = input.window_y;

  for (int button = 0; button < 3; ++button)
    if (input.clicked[button] && input.in_viewport && !painting_ && !navigating_)
      start_gesture(button, input, session, camera, shown, part_of);
  bool ended = false;
  if (painting_) {
    if (input.down[0]) {
      paint(input, false, camera, session, shown);
    } else {
      painting_ = false;
      session.end_stroke();
      ended = true;
    }
  }
  if (navigating_) navigate(input, dx, dy, camera);
  if (input.in_viewport && input.wheel != 0) {
    const double factor = std::pow(0.85, input.wheel);
    if (hover_) camera.zoom_to(factor, hover_->point);
    else camera.dolly(factor);
  }
  return ended;
}

// LMB on the mesh paints; any other press (or Alt+LMB, or LMB on the background) navigates.
void Stroke::start_gesture(int button, const PointerInput& input, DocumentSession& session,
                           const OrbitCamera& camera, const ShownPositions& shown, const PartOfVertex& part_of) {
  if (button == 0 && !input.alt && hover_ && input.can_paint) {
    painting_ = true;
    part_ = part_of(hover_->vertex);
    session.begin_stroke();
    paint(input, true, camera, session, shown);
  } else {
    navigating_ = true;
    nav_button_ = button;
    nav_alt_ = input.alt;
  }
}

void Stroke::navigate(const PointerInput& input, double dx, double dy, OrbitCamera& camera) {
  if (!input.down[nav_button_]) {
    navigating_ = false;
  } else if (dx != 0 || dy != 0) {
    if (nav_button_ == 0) camera.orbit(dx, dy);
    else if (nav_button_ == 1 && nav_alt_) camera.dolly(std::exp(-(dx + dy) * 0.005));
    else camera.pan(dx, dy);
  }
}

void Stroke::paint(const PointerInput& input, bool first, const OrbitCamera& camera, DocumentSession& session,
                   const ShownPositions& shown) {
  const BrushMode mode = BrushController::mode_for(input.ctrl, input.shift);
  // The dabs measure distances on the shape the user sees, the same for every dab of the frame:
  // computed once, at the first that lands (no copy unless a partial weight blends).
  Positions scratch;
  const Positions* shape = nullptr;
  for (const Eigen::Vector2d& point : brush_.dab_points(input.x, input.y, first)) {
    const Ray ray = camera.ray_through(point.x(), point.y());
    const auto hit = picker_ ? picker_->cast(ray.origin, ray.direction) : std::nullopt;
    if (!hit) continue;
    brush_.landed(point.x(), point.y());
    const BrushDab dab = brush_.dab(hit->point, camera.world_per_pixel(camera.project(hit->point).z()), mode);
    if (!shape) shape = &shown(scratch);
    apply_dab(session.selection_for_stroke(), *session.document().topology, *shape, dab,
              brush_.mirror(session.document().rest));
    session.keep_selection_editable();
  }
}

}  // namespace sk::ui
