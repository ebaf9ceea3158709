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

}  // namespace sk::ui
