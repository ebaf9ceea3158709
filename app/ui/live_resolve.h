// Re-solving the live tool when the selection changes, checked once per frame: every edit that
// changes the selection (a brush stroke, grow, shrink, invert, select all, select connected)
// re-solves without each edit having to ask, and a frame with many dabs re-solves once.
#pragma once
#include <cstdint>

#include "app/ui/document_session.h"
#include "app/ui/live_tool.h"

namespace sk::ui {

class LiveResolve {
 public:
  // The tool was just asked to solve the session's current selection (Start / Re-solve).
  void requested(const DocumentSession& session);
  // Call once per frame. When a tool runs in live mode and the session's selection differs from
  // the one it last solved (version first, then the weights, so a dab that changed nothing costs
  // no solve) and is not empty, queues one solve of `shape` (the active shape when null: the app
  // passes the posed mesh in a pose). True when it queued one.
  bool tick(const DocumentSession& session, LiveTool& tool, const ToolSettings& settings,
            const Positions* shape = nullptr);

 private:
  std::uint64_t version_ = 0;
  VertexWeights solved_;
};

}  // namespace sk::ui
