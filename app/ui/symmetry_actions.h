// The symmetry buttons of the Sculpts panel as undoable session edits: flip, mirror, split into
// _L/_R and combine, on the map of core/tools/symmetry computed once per document and reused.
// Each call is one undo entry and returns "" on success, else a message (no change made).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/ui/document_session.h"
#include "core/tools/symmetry/symmetry_ops.h"

namespace sk::ui {

class SymmetryActions {
 public:
  // Plane and matching mode the next action uses (a change recomputes the map on next use).
  SymmetryMapOptions& options() { return options_; }

  // One line for the panel: matched fraction, seam and unmatched counts.
  std::string map_summary(const DocumentSession& session);

  // Sculpt `index`'s other-side version: replaces the sculpt of the swapped name (smile_L →
  // smile_R) when there is one, else adds it (as <name>_flipped when the name has no side).
  std::string flip(DocumentSession& session, int index);
  // Makes sculpt `index` symmetric, keeping the given side.
  std::string mirror(DocumentSession& session, int index, MirrorSide keep);
  // Adds <name>_L and <name>_R with a falloff `width` scene units wide.
  std::string split(DocumentSession& session, int index, double width);
  // Adds the sum of the sculpts as `name`.
  std::string combine(DocumentSession& session, const std::vector<int>& indices, const std::string& name);

 private:
  // The operations for the session's document, or nullptr with `error` set.
  const SymmetryOps* ops(const DocumentSession& session, std::string& error);

  SymmetryMapOptions options_;
  SymmetryMapCache cache_;
  std::optional<SymmetryOps> ops_;
  int ops_computation_ = 0;  // the cache computation ops_ was built from
};

}  // namespace sk::ui
