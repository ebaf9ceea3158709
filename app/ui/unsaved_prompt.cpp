#include "app/ui/unsaved_prompt.h"

namespace sk::ui {

bool UnsavedPrompt::request(const PendingAction& action, bool document_modified) {
  if (!document_modified) return true;
  pending_ = action;
  return false;
}

PromptOutcome UnsavedPrompt::resolve(PromptChoice choice) {
  PromptOutcome out;
  if (!pending_) return out;
  if (choice != PromptChoice::cancel) {
    out.action = pending_;
    out.save_first = choice == PromptChoice::save;
  }
  pending_.reset();
  return out;
}

}  // namespace sk::ui
