// "Save changes?" logic for actions that would drop the current document (quit, open, restore).
// The app asks request(); if it says proceed, it does the action at once; otherwise it shows the
// prompt and later calls resolve() with the user's choice.
#pragma once
#include <optional>
#include <string>

namespace sk::ui {

struct PendingAction {
  enum Kind { quit, open_file, new_document, restore_recovery } kind = quit;
  std::string path;  // for open_file
};

enum class PromptChoice { save, discard, cancel };

// What the app must do after the user answered.
struct PromptOutcome {
  bool save_first = false;               // save the document, then run `action` if saving worked
  std::optional<PendingAction> action;   // nothing = cancelled
};

class UnsavedPrompt {
 public:
  // Returns true when the action may run now (no unsaved changes); else the prompt opens.
  bool request(const PendingAction& action, bool document_modified);
  bool open() const { return pending_.has_value(); }
  const std::optional<PendingAction>& pending() const { return pending_; }
  PromptOutcome resolve(PromptChoice choice);

 private:
  std::optional<PendingAction> pending_;
};

}  // namespace sk::ui
