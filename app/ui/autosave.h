// Crash safety: the open document is written to a recovery file every minute (when it changed)
// and on every Apply; the next start offers to restore it. A clean quit or save removes it.
// The file format is core/recovery.h (read it back with sk::read_recovery).
#pragma once
#include <cstdint>
#include <string>
#include <utility>

#include "app/ui/document_session.h"
#include "core/io/recovery.h"
#include "core/mesh/document.h"
#include "core/mesh/selection.h"

namespace sk::ui {

// Inputs: recovery path, session parts (parts: DocumentSession::recovery_parts()). Creates the recovery folder if needed, then writes with
// sk::write_recovery (atomic: a crash mid-write leaves the previous recovery file).
void write_autosave(const std::string& path, const Document& doc, const VertexWeights& selection,
                    int active_sculpt, const RecoveryParts& parts = {});

// $XDG_STATE_HOME/sculptkit/recovery.skr (or ~/.local/state/..., or /tmp/sculptkit/...).
std::string default_recovery_path();

// When to autosave: `interval_s` after the last write, and only if the state changed since.
class AutosaveClock {
 public:
  explicit AutosaveClock(double interval_s = 60.0) : interval_s_(interval_s) {}
  bool due(double now_s, std::uint64_t state_id) const {
    return state_id != written_state_ && now_s - written_at_s_ >= interval_s_;
  }
  void mark_written(double now_s, std::uint64_t state_id) {
    written_at_s_ = now_s;
    written_state_ = state_id;
  }
  // The session was saved or loaded: that state needs no recovery copy.
  void mark_clean(double now_s, std::uint64_t state_id) { mark_written(now_s, state_id); }

 private:
  double interval_s_;
  double written_at_s_ = 0;
  std::uint64_t written_state_ = 0;
};

// The running app's recovery file: where it is and when the session is written to it.
class RecoveryFile {
 public:
  RecoveryFile(std::string path, double interval_s) : path_(std::move(path)), clock_(interval_s) {}
  const std::string& path() const { return path_; }
  bool exists() const;
  // At `now_s`: writes the session when it is modified and the clock is due (or `force`).
  // Returns "" or what failed (the next try waits a whole interval either way).
  std::string tick(const DocumentSession& session, double now_s, bool force);
  // The session was saved or loaded: that state needs no recovery copy.
  void mark_clean(const DocumentSession& session, double now_s) { clock_.mark_clean(now_s, session.recovery_state_id()); }
  // A clean exit or a save: nothing to recover.
  void remove() const;

 private:
  std::string path_;
  AutosaveClock clock_;
};

}  // namespace sk::ui
