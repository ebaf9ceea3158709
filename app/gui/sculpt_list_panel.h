// The Sculpts section of the Tools window: the rest and every sculpt (click to make it active),
// the preview weight, Rename, Copy, Delete, Reset, New sculpt from rest (with its parts) and the
// Symmetry section. It owns its state; edits go through the session (undoable).
#pragma once
#include <functional>
#include <string>

#include "app/gui/file_popup.h"
#include "app/gui/symmetry_panel.h"
#include "app/ui/document_session.h"

namespace sk::gui {

class SculptListPanel {
 public:
  // A new document.
  void reset() { symmetry_.reset(); }
  // Call inside the Tools window every frame. `before_edit` runs before the active sculpt changes
  // or one is deleted or created (the app cancels its live tool there); `report` receives a
  // failed edit's message and `done` a finished symmetry action's.
  void draw(ui::DocumentSession& session, const std::function<void()>& before_edit,
            const std::function<void(const std::string&)>& report,
            const std::function<void(const std::string&)>& done, const KeyTapped& tapped);

 private:
  void draw_list(ui::DocumentSession& session, const std::function<void()>& before_edit);
  void draw_edit_buttons(ui::DocumentSession& session, const std::function<void()>& before_edit,
                         const std::function<void(const std::string&)>& report);
  void draw_rename_popup(ui::DocumentSession& session, const std::function<void(const std::string&)>& report,
                         const KeyTapped& tapped);
  // Which parts a new sculpt from the rest covers; ticking one instance ticks its whole mesh.
  void draw_new_sculpt_popup(ui::DocumentSession& session, const std::function<void()>& before_edit,
                             const std::function<void(const std::string&)>& report, const KeyTapped& tapped);

  SymmetryPanel symmetry_;
  std::string rename_buffer_;
  PartMask new_sculpt_scope_;
};

}  // namespace sk::gui
