#include "app/ui/file_browser.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace sk::ui {

namespace {
std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

FileBrowser::FileBrowser(std::vector<std::string> extensions) : extensions_(std::move(extensions)) {
  std::error_code ec;
  folder_ = fs::current_path(ec).string();
  refresh();
}

bool FileBrowser::matches_filter(const std::string& name) const {
  if (extensions_.empty()) return true;
  const std::string ext = lower(fs::path(name).extension().string());
  return std::find(extensions_.begin(), extensions_.end(), ext) != extensions_.end();
}

std::string FileBrowser::open(const std::string& folder_or_file) {
  std::error_code ec;
  fs::path p = fs::absolute(folder_or_file, ec);
  if (ec) return folder_or_file + ": " + ec.message();
  if (fs::is_regular_file(p, ec)) {
    file_name = p.filename().string();
    p = p.parent_path();
  }
  if (!fs::is_directory(p, ec)) return p.string() + ": not a folder";
  fs::directory_iterator probe(p, ec);
  if (ec) return p.string() + ": " + ec.message();
  folder_ = p.lexically_normal().string();
  if (folder_.size() > 1 && folder_.back() == '/') folder_.pop_back();
  refresh();
  return "";
}

std::string FileBrowser::up() {
  return open(fs::path(folder_).parent_path().string());
}

std::string FileBrowser::activate(const BrowserEntry& entry) {
  if (entry.is_directory) return open((fs::path(folder_) / entry.name).string());
  file_name = entry.name;
  return "";
}

void FileBrowser::refresh() {
  entries_.clear();
  std::error_code ec;
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code type_ec;
    const bool dir = it->is_directory(type_ec);
    if (dir || matches_filter(name)) entries_.push_back({name, dir});
  }
  std::sort(entries_.begin(), entries_.end(), [](const BrowserEntry& a, const BrowserEntry& b) {
    if (a.is_directory != b.is_directory) return a.is_directory;
    return a.name < b.name;
  });
}

std::string FileBrowser::chosen_path() const {
  if (file_name.empty()) return "";
  const fs::path p(file_name);
  return (p.is_absolute() ? p : fs::path(folder_) / p).lexically_normal().string();
}

}  // namespace sk::ui
