// Most-recently-used file list (newest first, no duplicates), stored one path a line.
#pragma once
#include <string>
#include <vector>

namespace sk::ui {

class RecentFiles {
 public:
  explicit RecentFiles(std::size_t capacity = 10) : capacity_(capacity) {}
  void add(const std::string& path);  // moves an existing entry to the front
  void remove(const std::string& path);
  const std::vector<std::string>& paths() const { return paths_; }

  // Load ignores a missing file; save writes atomically. Both throw sk::Error on IO failure.
  void load(const std::string& file);
  void save(const std::string& file) const;

 private:
  std::size_t capacity_;
  std::vector<std::string> paths_;
};

// $XDG_CONFIG_HOME/sculptkit (or ~/.config/sculptkit, or /tmp/sculptkit without HOME).
std::string config_dir();

}  // namespace sk::ui
