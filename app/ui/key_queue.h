// Key presses queued between frames, so a press and release within one frame (fast typists,
// xdotool) still reaches the frame's shortcuts and dialogs. Keys are the command table's codes.
#pragma once
#include <utility>
#include <vector>

namespace sk::ui {

class KeyQueue {
 public:
  struct Press {
    int key, mods;
  };
  // A press (or auto-repeat) from the window system.
  void pressed(int key, int mods) { queued_.push_back({key, mods}); }
  // Start of a frame: the presses queued since the last frame are this frame's.
  void begin_frame() {
    frame_.clear();
    frame_.swap(queued_);
  }
  const std::vector<Press>& frame_presses() const { return frame_; }
  // Pressed this frame (even if already released).
  bool tapped(int key) const {
    for (const Press& press : frame_)
      if (press.key == key) return true;
    return false;
  }

 private:
  std::vector<Press> queued_, frame_;
};

}  // namespace sk::ui
