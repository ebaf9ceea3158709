#include "app/ui/undo_stack.h"

namespace sk::ui {

namespace {
const std::string kEmpty;
}

void UndoStack::push(UndoEntry entry) {
  entries_.resize(cursor_);
  ids_.resize(cursor_);
  entries_.push_back(std::move(entry));
  ids_.push_back(next_id_++);
  cursor_ = entries_.size();
  enforce_budget();
}

const std::string& UndoStack::undo_label() const {
  return can_undo() ? entries_[cursor_ - 1].label : kEmpty;
}

const std::string& UndoStack::redo_label() const {
  return can_redo() ? entries_[cursor_].label : kEmpty;
}

void UndoStack::undo() {
  if (!can_undo()) return;
  --cursor_;
  entries_[cursor_].undo();
}

void UndoStack::redo() {
  if (!can_redo()) return;
  entries_[cursor_].redo();
  ++cursor_;
}

void UndoStack::clear() {
  base_id_ = state_id();
  entries_.clear();
  ids_.clear();
  cursor_ = 0;
}

void UndoStack::enforce_budget() {
  std::size_t total = 0;
  for (const UndoEntry& e : entries_) total += e.bytes;
  // Keep at least the newest entry even when it alone exceeds the budget.
  std::size_t drop = 0;
  while (total > max_bytes_ && entries_.size() - drop > 1) total -= entries_[drop++].bytes;
  if (drop == 0) return;
  base_id_ = ids_[drop - 1];
  entries_.erase(entries_.begin(), entries_.begin() + static_cast<long>(drop));
  ids_.erase(ids_.begin(), ids_.begin() + static_cast<long>(drop));
  cursor_ -= drop;
}

}  // namespace sk::ui
