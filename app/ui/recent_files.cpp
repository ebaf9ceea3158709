#include "app/ui/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/atomic_file.h"

namespace sk::ui {

void RecentFiles::add(const std::string& path) {
  if (path.empty()) return;
  remove(path);
  paths_.insert(paths_.begin(), path);
  if (paths_.size() > capacity_) paths_.resize(capacity_);
}

void RecentFiles::remove(const std::string& path) {
  paths_.erase(std::remove(paths_.begin(), paths_.end(), path), paths_.end());
}

void RecentFiles::load(const std::string& file) {
  paths_.clear();
  if (!std::filesystem::exists(file)) return;
  std::istringstream in(read_file_bytes(file));
  std::string line;
  while (std::getline(in, line) && paths_.size() < capacity_) {
    if (!line.empty() && std::find(paths_.begin(), paths_.end(), line) == paths_.end())
      paths_.push_back(line);
  }
}

void RecentFiles::save(const std::string& file) const {
  std::filesystem::create_directories(std::filesystem::path(file).parent_path());
  std::string text;
  for (const std::string& p : paths_) text += p + "\n";
  write_file_atomic(file, text);
}

std::string config_dir() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    return std::string(xdg) + "/sculptkit";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.config/sculptkit";
  return "/tmp/sculptkit";
}

}  // namespace sk::ui
