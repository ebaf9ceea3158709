// The Pose window over the viewport: animation (or bind pose), time slider, play/pause and the
// name the next Apply gives its corrective, over ui::PoseController. It owns its state; the app
// shows posed() instead of the session's shape, hands it to Bandage/Relax, and on Apply passes
// the tool's result to apply().
#pragma once
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "app/ui/document_session.h"
#include "app/ui/pose_controller.h"

namespace sk::gui {

class PosePanel {
 public:
  // A new document: its animations, back to the bind pose.
  void reset(const Document& doc);
  // Once per frame before the viewport: advances play; true when the mesh shown in pose changed
  // (a new time, shapes edited, or the pose switched on or off).
  bool update(const ui::DocumentSession& session);
  // The posed mesh the viewport shows and the tools edit; nullptr at the bind pose.
  const Positions* posed() const { return pose_.posed() ? &shown_ : nullptr; }
  bool playing() const { return pose_.playing(); }
  // Play/pause (the P command); false when there is no animation to play.
  bool can_play() const { return pose_.posed(); }
  void toggle_play() { pose_.set_playing(!pose_.playing()); }
  // Draws the window at the viewport's top right (window pixels), only for a character with an
  // animation. `locked`: a tool's result is
  // pending, so the pose cannot change; `before_change` runs before it does.
  void draw(const ui::DocumentSession& session, float right, float top, bool locked,
            const std::function<void()>& before_change);
  // Stores `fixed` as a corrective named as in the window (or its default name); returns "" and
  // sets `report` (the inversion's line), else a message.
  std::string apply(ui::DocumentSession& session, const Positions& fixed, std::string& report);

 private:
  ui::PoseController pose_;
  Positions shown_;
  std::uint64_t shown_version_ = 0;
  bool was_posed_ = false;
  std::string name_;  // typed corrective name ("" = the default)
  std::chrono::steady_clock::time_point last_tick_ = std::chrono::steady_clock::now();
};

}  // namespace sk::gui
