// The "File" popup: the in-app file browser with what it is choosing a file for, and the export
// options it shows when saving. It owns its state; the app acts on the returned choice.
#pragma once
#include <functional>
#include <optional>
#include <string>

#include "app/ui/file_browser.h"
#include "core/io/io.h"

namespace sk::gui {

enum class FilePurpose { open, save_as, transfer_source, transfer_target, transfer_sculpt_obj };

struct FileChoice {
  FilePurpose purpose;
  std::string path;
};

// True when the key (GLFW code) was pressed this frame.
using KeyTapped = std::function<bool(int key)>;

class FilePopup {
 public:
  // Opens the popup at the next draw().
  void open(FilePurpose purpose);
  // Call every frame. `document_path` is the open document's path (start folder, export name).
  // Returns the confirmed choice in the frame the user confirms it.
  std::optional<FileChoice> draw(const std::string& document_path, const KeyTapped& tapped);
  // The export options the user set in the popup, for every save.
  const SaveOptions& export_options() const { return export_options_; }

 private:
  void start(const std::string& document_path);
  void draw_export_options();
  const char* title() const;

  FilePurpose purpose_ = FilePurpose::open;
  bool pending_ = false;
  ui::FileBrowser browser_{{".gltf", ".glb", ".obj"}};
  std::string error_;
  SaveOptions export_options_;
  bool export_glb_ = true;
};

}  // namespace sk::gui
