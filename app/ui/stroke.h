// The viewport's mouse gestures without a window: hover picking, painting the selection with the
// brush (LMB on the mesh, Ctrl subtracts, Shift smooths) and navigation (a drag with button 0 on
// the background or with Alt orbits, Alt+RMB dollies, any other drag pans: Maya's Alt+LMB/MMB/RMB;
// the wheel zooms to the point under the cursor). The window layer passes one frame's mouse state as plain values; the stroke owns the brush and the
// ray caster over the shape the viewport shows.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "app/ui/brush_controller.h"
#include "app/ui/camera.h"
#include "app/ui/document_session.h"
#include "core/geometry/raycast.h"

namespace sk::ui {

// One frame of mouse input. Buttons: 0 left, 1 right, 2 middle.
struct PointerInput {
  double window_x = 0, window_y = 0;  // cursor in window pixels (gesture deltas)
  double x = 0, y = 0;                // cursor in the camera's pixels (rays and dabs)
  bool in_viewport = false;           // over the viewport and not taken by a panel
  bool can_paint = true;              // false while the viewport shows something else (no picking)
  bool clicked[3] = {};               // pressed this frame
  bool down[3] = {};                  // held
  bool alt = false, ctrl = false, shift = false;
  double wheel = 0;                   // scroll steps this frame
};

// The shape the viewport shows: a reference to stored positions, or to `scratch` when it has to
// be computed.
using ShownPositions = std::function<const Positions&(Positions& scratch)>;
// The scene part (glTF node) showing a vertex ("" for a single mesh).
using PartOfVertex = std::function<std::string(int vertex)>;

class Stroke {
 public:
  BrushController& brush() { return brush_; }

  // A new document: the picker and the brush's mirror map are rebuilt on first use.
  void forget_mesh();
  // Once per frame before handle(): builds the picker, or refits it when the session's shape or
  // the shown preview (`preview_version`) changed since.
  void update_picker(const DocumentSession& session, std::uint64_t preview_version, const ShownPositions& shown);
  // One frame of input. True when a paint stroke ended this frame (the session recorded it).
  bool handle(const PointerInput& input, OrbitCamera& camera, DocumentSession& session,
              const ShownPositions& shown, const PartOfVertex& part_of);

  bool painting() const { return painting_; }
  bool navigating() const { return navigating_; }
  // The mesh point under the cursor this frame, if any.
  const std::optional<RayHit>& hover() const { return hover_; }
  // The part the current (or last) paint stroke started on.
  const std::string& part() const { return part_; }

 private:
  void start_gesture(int button, const PointerInput& input, DocumentSession& session,
                     const OrbitCamera& camera, const ShownPositions& shown, const PartOfVertex& part_of);
  void navigate(const PointerInput& input, double dx, double dy, OrbitCamera& camera);
  void paint(const PointerInput& input, bool first, const OrbitCamera& camera, DocumentSession& session,
             const ShownPositions& shown);

  BrushController brush_;
  std::unique_ptr<RayCaster> picker_;
  std::uint64_t picker_shape_version_ = 0, picker_preview_version_ = 0;
  bool painting_ = false, navigating_ = false;
  int nav_button_ = -1;
  bool nav_alt_ = false;
  std::string part_;
  std::optional<RayHit> hover_;
  double last_x_ = 0, last_y_ = 0;  // window pixels
};

}  // namespace sk::ui
