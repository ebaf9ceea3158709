// Undo/redo history of document edits. Each entry carries the two closures that move the session
// between the states before and after the edit; a state id lets the app tell whether the current
// state is the one last saved (so undoing back to it clears the "unsaved" flag).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sk::ui {

struct UndoEntry {
  std::string label;            // shown in Edit ▸ Undo <label>
  std::function<void()> undo;   // restores the state before the edit
  std::function<void()> redo;   // re-applies the edit
  std::size_t bytes = 0;        // memory the closures hold (for the history limit)
};

class UndoStack {
 public:
  // Inputs: memory budget for the whole history; the oldest entries are dropped beyond it.
  explicit UndoStack(std::size_t max_bytes = std::size_t(512) << 20) : max_bytes_(max_bytes) {}

  // Records an edit that has ALREADY been applied; clears the redo branch.
  void push(UndoEntry entry);
  bool can_undo() const { return cursor_ > 0; }
  bool can_redo() const { return cursor_ < entries_.size(); }
  const std::string& undo_label() const;  // "" when nothing to undo
  const std::string& redo_label() const;
  void undo();
  void redo();
  void clear();

  // Identifies the current state: equal ids mean the same document content.
  std::uint64_t state_id() const { return cursor_ == 0 ? base_id_ : ids_[cursor_ - 1]; }
  std::size_t size() const { return entries_.size(); }

 private:
  void enforce_budget();

  std::vector<UndoEntry> entries_;
  std::vector<std::uint64_t> ids_;
  std::size_t cursor_ = 0;  // entries_[0, cursor_) are applied
  std::uint64_t next_id_ = 1;
  std::uint64_t base_id_ = 0;  // id of the state before entries_[0]
  std::size_t max_bytes_;
};

}  // namespace sk::ui
