// One open document in the app: the loaded sk::Document, which sculpt is active, the selection
// (per document, so it survives switching sculpts), the preview weight of the active sculpt and
// the undo history of every edit. Plain state + operations; no window, no OpenGL.
#pragma once
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/mesh/document.h"
#include "core/mesh/selection.h"
#include "app/ui/parts_state.h"
#include "core/io/recovery.h"
#include "core/rig/pose.h"
#include "app/ui/undo_stack.h"

namespace sk::ui {

class DocumentSession {
 public:
  explicit DocumentSession(Document doc);

  const Document& document() const { return doc_; }
  int num_vertices() const { return doc_.num_vertices(); }

  // -1 means the rest shape.
  int active_sculpt() const { return active_; }
  void set_active_sculpt(int index);  // clamps to [-1, sculpts-1]; not an edit
  // Shape the tools work on: the active sculpt at full strength (a dense copy kept until the shape
  // changes), or rest.
  const Positions& active_positions() const;
  // What the viewport shows: rest + preview_weight · (active − rest).
  Positions display_positions() const;
  // The same shape without a copy: active_positions(), or `scratch` filled with the blend when a
  // partial weight needs one.
  const Positions& display_positions(Positions& scratch) const;
  // What the viewport draws and picks: `preview` (a tool's result) if given, else
  // display_positions(), with the hidden parts collapsed (collapse_hidden); `scratch` holds the
  // copy when one is needed.
  const Positions& shown_positions(const Positions* preview, Positions& scratch) const;
  double preview_weight() const { return preview_weight_; }
  void set_preview_weight(double w);

  const VertexWeights& selection() const { return selection_; }
  // A brush stroke: begin snapshots the selection, the brush edits selection_for_stroke(), end
  // records one undo entry (nothing when the stroke changed no weight).
  void begin_stroke();
  VertexWeights& selection_for_stroke();
  void end_stroke(const std::string& label = "Paint selection");
  // Whole-selection edits (grow, shrink, invert, clear, select connected).
  void set_selection(VertexWeights weights, const std::string& label);

  // The document's parts (core/io/document_parts.h), with the sculpts their meshes carry now.
  const std::vector<Part>& parts() const;
  // Hidden and locked parts (view state, not an edit: undo keeps it). The selection never holds a
  // hidden or locked vertex: setting a state drops them, and so do every selection edit, the
  // end of a stroke and undo/redo.
  const PartsState& parts_state() const { return parts_state_; }
  void set_parts_state(PartsState state);
  // Changes whenever what the recovery copy holds changes: an edit, an undo/redo or a change of
  // the hidden and locked parts (not an edit, but kept in the copy).
  std::uint64_t recovery_state_id() const { return history_.state_id() * 0x9E3779B97F4A7C15ull + parts_changes_; }
  // The parts and their hidden and locked state, for the recovery copy.
  RecoveryParts recovery_parts() const;
  // A restored document has no scene: its parts are the recorded ones (recorded_parts), with
  // their hidden and locked state. Nothing changes when none were recorded (older files).
  void restore_parts(RecoveryParts recovered);
  // Zeroes the selection on hidden and locked parts (the brush calls it after each dab).
  void keep_selection_editable();
  // What the tools get: the selection on the parts editable_parts() allows for the active sculpt.
  VertexWeights tool_selection() const;

  // Sculpt edits; each is one undo entry. Return "" on success, else a message (no change made).
  std::string set_sculpt_positions(int index, const Positions& positions, const std::string& label);
  std::string reset_sculpt_to_rest(int index);
  std::string add_sculpt(Sculpt sculpt, const std::string& label = "Add sculpt");
  std::string add_sculpts(std::vector<Sculpt> sculpts, const std::string& label);
  // A corrective made in `pose` (core/tools/corrective add_corrective: the sculpt appended, its pose
  // in the glTF extras), made the active sculpt; undo restores the sculpts and the extras.
  std::string add_corrective(const std::string& name, const Positions& sculpt, const Rig& rig, const Pose& pose);
  std::string copy_sculpt(int index);
  std::string delete_sculpt(int index);
  std::string rename_sculpt(int index, const std::string& name);
  // "New sculpt from rest": a copy of the rest, made active, that the meshes of the `scope` parts
  // carry (so the tools change only them) before it moves any vertex; parts() lists it on them.
  std::string add_sculpt_from_rest(const PartMask& scope);
  // A name not used by any sculpt, derived from `base` (base, base_2, base_3, …).
  std::string unique_name(const std::string& base) const;

  UndoStack& history() { return history_; }
  const UndoStack& history() const { return history_; }
  void undo();
  void redo();

  // Unsaved changes: the current state differs from the one last saved/loaded.
  bool modified() const { return history_.state_id() != saved_state_; }
  void mark_saved(const std::string& path);

  // Counters the view compares to decide what to re-upload (positions vs selection).
  std::uint64_t shape_version() const { return shape_version_; }
  std::uint64_t selection_version() const { return selection_version_; }

 private:
  void insert_sculpt_at(int index, Sculpt sculpt);
  void erase_sculpt_at(int index);
  void touch_shape() { ++shape_version_; }
  // The sculpts' names or positions changed (so may the parts carrying them).
  void touch_sculpts() { ++shape_version_, ++sculpts_version_; }

  std::string active_name() const;

  Document doc_;
  // The active sculpt's dense copy, valid for that sculpt at that shape_version_.
  struct ActiveShape {
    int sculpt = -1;
    std::uint64_t version = 0;
    Positions positions;
  };
  mutable ActiveShape active_shape_;
  // Per sculpt name: the meshes a sculpt from the rest was made for (add_sculpt_from_rest).
  std::map<std::string, std::set<std::string>> declared_meshes_;
  std::vector<Part> recorded_parts_;  // restored from a recovery file; empty: from the document
  mutable std::vector<Part> parts_;
  mutable std::uint64_t parts_version_ = 0;  // sculpts_version_ the parts were computed at
  PartsState parts_state_;
  std::uint64_t parts_changes_ = 0;  // set_parts_state calls that changed the state
  int active_ = -1;
  double preview_weight_ = 1.0;
  VertexWeights selection_;
  VertexWeights stroke_start_;
  bool in_stroke_ = false;
  UndoStack history_;
  std::uint64_t saved_state_ = 0;
  std::uint64_t shape_version_ = 1, selection_version_ = 1, sculpts_version_ = 1;
};

}  // namespace sk::ui
