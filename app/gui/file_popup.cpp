#include "app/gui/file_popup.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>

namespace sk::gui {

namespace {

void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

}  // namespace

void FilePopup::open(FilePurpose purpose) {
  purpose_ = purpose;
  pending_ = true;
}

const char* FilePopup::title() const {
  switch (purpose_) {
    case FilePurpose::open: return "Open glTF / GLB / OBJ";
    case FilePurpose::save_as: return "Export glTF morph targets";
    case FilePurpose::transfer_source: return "Transfer source";
    case FilePurpose::transfer_target: return "Transfer target";
    case FilePurpose::transfer_sculpt_obj: return "Sculpt OBJ";
  }
  return "";
}

void FilePopup::start(const std::string& document_path) {
  pending_ = false;
  error_.clear();
  if (!document_path.empty()) browser_.open(document_path);
  if (purpose_ == FilePurpose::save_as) {
    std::filesystem::path p(document_path.empty() ? "sculpts.glb" : document_path);
    browser_.file_name = p.filename().replace_extension(export_glb_ ? ".glb" : ".gltf").string();
  } else if (purpose_ == FilePurpose::open) {
    browser_.file_name.clear();
  }
  browser_.refresh();
  ImGui::OpenPopup("File");
}

void FilePopup::draw_export_options() {
  ImGui::Checkbox("Normal deltas", &export_options_.normal_deltas);
  tooltip("Also write NORMAL morph deltas (some importers recompute normals anyway)");
  ImGui::SameLine();
  ImGui::Checkbox("Sparse accessors", &export_options_.sparse);
  tooltip("Smaller files for local sculpts; some importers do not support sparse morph targets");
  ImGui::SameLine();
  const bool was_glb = export_glb_;
  if (ImGui::RadioButton(".glb", export_glb_)) export_glb_ = true;
  ImGui::SameLine();
  if (ImGui::RadioButton(".gltf", !export_glb_)) export_glb_ = false;
  // A format click renames the typed file to match; typing is never rewritten (the extension of
  // the confirmed name decides the format).
  std::filesystem::path name(browser_.file_name);
  if (export_glb_ != was_glb && !browser_.file_name.empty() &&
      (name.extension() == ".glb" || name.extension() == ".gltf" || name.extension().empty()))
    browser_.file_name = name.replace_extension(export_glb_ ? ".glb" : ".gltf").string();
}

std::optional<FileChoice> FilePopup::draw(const std::string& document_path, const KeyTapped& tapped) {
  if (pending_) start(document_path);
  ImGui::SetNextWindowSize(ImVec2(640, 460), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal("File", nullptr)) return std::nullopt;
  ImGui::TextUnformatted(title());
  if (ImGui::Button("Up")) error_ = browser_.up();
  ImGui::SameLine();
  ImGui::TextUnformatted(browser_.folder().c_str());
  bool double_clicked_file = false;
  ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 3), true);
  for (const ui::BrowserEntry& e : browser_.entries()) {
    const std::string label = (e.is_directory ? "[dir] " : "      ") + e.name;
    if (ImGui::Selectable(label.c_str(), !e.is_directory && e.name == browser_.file_name,
                          ImGuiSelectableFlags_AllowDoubleClick)) {
      const ui::BrowserEntry copy = e;  // activate() may rebuild entries()
      error_ = browser_.activate(copy);
      double_clicked_file = !copy.is_directory && ImGui::IsMouseDoubleClicked(0);
      break;
    }
  }
  ImGui::EndChild();
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool enter = ImGui::InputText("File", &browser_.file_name, ImGuiInputTextFlags_EnterReturnsTrue) ||
                     tapped(GLFW_KEY_ENTER) || tapped(GLFW_KEY_KP_ENTER);
  if (purpose_ == FilePurpose::save_as) draw_export_options();
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", error_.c_str());
  const bool ok = ImGui::Button(purpose_ == FilePurpose::save_as ? "Export" : "Open") || enter ||
                  double_clicked_file;
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel") || tapped(GLFW_KEY_ESCAPE);
  std::optional<FileChoice> choice;
  if (ok) {
    const std::string path = browser_.chosen_path();
    if (path.empty()) {
      error_ = "type or pick a file name";
    } else if (std::filesystem::is_directory(path)) {
      error_ = browser_.open(path);
      browser_.file_name.clear();
    } else {
      ImGui::CloseCurrentPopup();
      choice = FileChoice{purpose_, path};
    }
  } else if (cancel) {
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return choice;
}

}  // namespace sk::gui
