// The app's modal prompts: the Error message, "Unsaved changes", "Split instances?" and the
// recovery offer at start. It owns their state and what waits on them (the pending action, the
// pending save, an accepted transfer waiting for its new document); each draw returns the user's
// answer for the app to act on.
#pragma once
#include <optional>
#include <string>

#include "app/gui/file_popup.h"
#include "app/gui/transfer_window.h"
#include "app/ui/split_prompt.h"
#include "app/ui/unsaved_prompt.h"

namespace sk::gui {

class Dialogs {
 public:
  // Prints the message and shows it in the Error modal.
  void show_error(const std::string& message);
  // True when `action` may run now; else "Unsaved changes" asks first.
  bool request(const ui::PendingAction& action, bool document_modified);
  // Writes `doc` (see ui::SplitPrompt::save); when refused, "Split instances?" asks.
  std::optional<std::vector<std::string>> save(const Document& doc, const std::string& path, SaveOptions options);
  ui::SplitPrompt& split() { return split_; }
  // Ask at the next draw whether to restore the recovery copy.
  void offer_recovery() { offer_recovery_ = true; }
  bool offering_recovery() const { return offer_recovery_; }
  // The transfer result that becomes the new document once the unsaved prompt lets it.
  std::optional<TransferWindow::Accepted>& accepted_transfer() { return accepted_transfer_; }

  // Call every frame, in this order; each returns the answer in the frame the user gives it.
  void draw_error(const KeyTapped& tapped);
  std::optional<ui::PromptOutcome> draw_unsaved(const KeyTapped& tapped);
  std::optional<ui::SplitChoice> draw_split(const KeyTapped& tapped);
  // Restore and/or discard the copy at `recovery_path` (both when both keys came in one frame).
  struct RecoveryAnswer {
    bool restore = false, discard = false;
  };
  RecoveryAnswer draw_recovery_offer(const std::string& recovery_path, const KeyTapped& tapped);

 private:
  std::string error_message_;
  bool error_pending_ = false;
  ui::UnsavedPrompt unsaved_;
  bool unsaved_pending_ = false;
  ui::SplitPrompt split_;
  bool split_pending_ = false;
  bool offer_recovery_ = false;
  std::optional<TransferWindow::Accepted> accepted_transfer_;
};

}  // namespace sk::gui
