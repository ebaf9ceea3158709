// The status bar along the bottom of the window: the document's size, the shown shape, the tool
// and its last solve, the frame time and the last status message. It owns the message (each is
// also printed, so scripts and the GUI tests read what the user saw).
#pragma once
#include <string>

#include "app/ui/document_session.h"
#include "app/ui/live_tool.h"

namespace sk::gui {

class StatusBar {
 public:
  // A new document (its quads are counted once here).
  void set_document(const Topology& topology) { num_quads_ = topology.num_quads(); }
  // Shows and prints a message.
  void say(const std::string& message);
  // Window pixels: the bar spans the window's width, `height` high at the bottom.
  void draw(const ui::DocumentSession& session, const ui::LiveTool& tool, bool symmetry, double frame_ms,
            float height) const;

 private:
  std::string message_;
  int num_quads_ = 0;
};

}  // namespace sk::gui
