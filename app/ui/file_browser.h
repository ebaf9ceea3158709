// State of the in-app file browser (Debian has no native file-dialog library): the folder being
// shown, its entries filtered by extension, and the typed/selected file name.
#pragma once
#include <string>
#include <vector>

namespace sk::ui {

struct BrowserEntry {
  std::string name;
  bool is_directory = false;
};

class FileBrowser {
 public:
  // Inputs: extensions to list (lower case, with dot, e.g. ".gltf"); empty = every file.
  explicit FileBrowser(std::vector<std::string> extensions = {});

  // Shows `folder` (a file path shows its folder and selects the file). Returns "" or an error
  // message (folder kept as before).
  std::string open(const std::string& folder_or_file);
  std::string up();
  // Clicking an entry: a folder is entered, a file becomes the selected name.
  std::string activate(const BrowserEntry& entry);
  void refresh();

  const std::string& folder() const { return folder_; }
  const std::vector<BrowserEntry>& entries() const { return entries_; }
  std::string file_name;  // editable; may be a relative or absolute path
  // Absolute path of the chosen file ("" when no name is typed).
  std::string chosen_path() const;
  bool matches_filter(const std::string& name) const;

 private:
  std::vector<std::string> extensions_;
  std::string folder_;
  std::vector<BrowserEntry> entries_;
};

}  // namespace sk::ui
