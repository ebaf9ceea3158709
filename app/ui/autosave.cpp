#include "app/ui/autosave.h"

#include <cstdlib>
#include <filesystem>

#include "core/io/recovery.h"

namespace sk::ui {

void write_autosave(const std::string& path, const Document& doc, const VertexWeights& selection,
                    int active_sculpt, const RecoveryParts& parts) {
  // A missing folder surfaces as write_recovery's error naming the path.
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  write_recovery(path, doc, selection, active_sculpt, parts);
}

std::string default_recovery_path() {
  std::string base;
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg) base = std::string(xdg);
  else if (const char* home = std::getenv("HOME"); home && *home) base = std::string(home) + "/.local/state";
  else base = "/tmp";
  return base + "/sculptkit/recovery.skr";
}

bool RecoveryFile::exists() const { return std::filesystem::exists(path_); }

std::string RecoveryFile::tick(const DocumentSession& session, double now_s, bool force) {
  const std::uint64_t state = session.recovery_state_id();
  if (!force && !clock_.due(now_s, state)) return "";
  if (!session.modified()) return "";
  std::string failure;
  try {
    write_autosave(path_, session.document(), session.selection(), session.active_sculpt(),
                   session.recovery_parts());
  } catch (const std::exception& e) {
    failure = e.what();
  }
  clock_.mark_written(now_s, state);
  return failure;
}

void RecoveryFile::remove() const {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace sk::ui
