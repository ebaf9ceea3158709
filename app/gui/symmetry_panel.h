// The Symmetry section of the Sculpts panel: plane and matching mode, flip, mirror and split of the
// active sculpt and combine of its _L/_R pair, through ui::SymmetryActions (undoable session
// edits). It owns its state; the map is computed once per document on first use.
#pragma once
#include <functional>
#include <string>

#include "app/ui/document_session.h"
#include "app/ui/symmetry_actions.h"

namespace sk::gui {

class SymmetryPanel {
 public:
  // A new document: forget the map and the split width.
  void reset();
  // Call inside the Sculpts panel every frame. `before_edit` runs before a sculpt changes (the
  // app cancels its live tool there); `report` receives a failed action's one-line message and
  // `done` a finished one's (which sculpts it wrote, and a split's exact width).
  void draw(ui::DocumentSession& session, const std::function<void()>& before_edit,
            const std::function<void(const std::string&)>& report,
            const std::function<void(const std::string&)>& done);

 private:
  void draw_options();
  double default_split_width(const ui::DocumentSession& session) const;

  ui::SymmetryActions actions_;
  int plane_ = 0;            // index into x, y, z
  float split_width_ = 0;    // scene units; 0 = not chosen yet
  std::string summary_;      // the last map summary
};

}  // namespace sk::gui
