#include "app/ui/live_resolve.h"

namespace sk::ui {

void LiveResolve::requested(const DocumentSession& session) {
  version_ = session.selection_version();
  solved_ = session.selection();
}

bool LiveResolve::tick(const DocumentSession& session, LiveTool& tool, const ToolSettings& settings,
                       const Positions* shape) {
  if (session.selection_version() == version_) return false;
  const VertexWeights& selection = session.selection();
  const bool live = tool.kind() != ToolKind::none && settings.live;
  const bool changed = selection.size() != solved_.size() || selection != solved_;
  requested(session);
  if (!live || !changed || selection.size() == 0 || selection.maxCoeff() <= 0) return false;
  tool.request(tool.kind(), shape ? *shape : session.active_positions(), session.tool_selection(), settings);
  return true;
}

}  // namespace sk::ui
