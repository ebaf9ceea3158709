// The parts panel's state: which parts are hidden (per part) and which are locked (per mesh: an
// edit of a shared mesh reaches every instance, so locking one instance locks them all), and
// which vertices that leaves to the brush, the selection commands and the tools. View state:
// not an edit, so undo leaves it as it is.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/parts.h"
#include "core/mesh/selection.h"

namespace sk::ui {

struct PartsState {
  std::vector<bool> hidden;  // per part
  std::vector<bool> locked;  // per part, equal over the instances of a mesh
  bool operator==(const PartsState&) const = default;
};

// Every part shown and unlocked.
PartsState initial_parts_state(const std::vector<Part>& parts);

// Hides a shown part, shows a hidden one.
PartsState toggle_hidden(PartsState state, int part);
// Shows only `part`; when it already is the only part shown, shows every part again.
PartsState isolate(PartsState state, int part);
PartsState show_all(PartsState state);
// Locks the part's mesh (every instance of it), or unlocks it when it is locked.
PartsState toggle_locked(const std::vector<Part>& parts, PartsState state, int part);

bool any_hidden(const PartsState& state);
// Moves every vertex of a hidden part onto its part's first vertex, so its faces have no area:
// nothing is drawn or picked there. `shown`: n×3 positions to draw.
void collapse_hidden(const std::vector<Part>& parts, const PartsState& state, Positions& shown);

// Inputs: parts, state, the active sculpt's name ("" for the rest). Output: per part, whether the
// tools may change it: shown, unlocked, and its mesh carries the sculpt (every part when no part
// carries it, as for a sculpt just made from the rest).
PartMask editable_parts(const std::vector<Part>& parts, const PartsState& state, const std::string& sculpt);

// Per part: drawn greyed, because its mesh does not carry the active sculpt.
PartMask greyed_parts(const std::vector<Part>& parts, const std::string& sculpt);

// The parts "New sculpt from rest" covers unless the user changes them: the parts with selected
// vertices (weights > 0), widened to whole meshes; every part when nothing is selected.
PartMask new_sculpt_parts(const std::vector<Part>& parts, const VertexWeights& selection);

// "Body, EyeL": the parts carrying the sculpt, for the sculpt list.
std::string parts_carrying_text(const std::vector<Part>& parts, const std::string& sculpt);

}  // namespace sk::ui
