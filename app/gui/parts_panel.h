// The Parts window (the outliner) in the viewport's bottom-right corner: every part with its mesh,
// vertex count and the sculpts its mesh carries, greyed where the active sculpt is missing, and
// Hide / Isolate / Lock / Show all. It owns the picked row the part commands act on.
#pragma once
#include <optional>
#include <string>

#include "app/ui/commands.h"
#include "app/ui/document_session.h"
#include "core/geometry/raycast.h"

namespace sk::gui {

class PartsPanel {
 public:
  // A new document: the first row is picked.
  void reset() { picked_ = 0; }
  // Window pixels: the window's bottom-right corner goes at (right, bottom).
  void draw(const ui::DocumentSession& session, ui::CommandSet& commands, float right, float bottom);
  // The row the part commands act on; whether it names a part of the session.
  int picked() const { return picked_; }
  bool has_pick(const ui::DocumentSession& session) const;
  // The part commands act on the part under the cursor (which becomes the picked row), else on
  // the picked row.
  void pick_under_cursor(const ui::DocumentSession& session, const std::optional<RayHit>& hover);
  // The status line after a part command: the hidden and the locked parts.
  static std::string report(const ui::DocumentSession& session);

 private:
  void draw_rows(const ui::DocumentSession& session, ui::CommandSet& commands);

  int picked_ = 0;
};

}  // namespace sk::gui
