#include "app/gui/dialogs.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>

namespace sk::gui {

namespace {

// Opens the modal `title` when `pending` is set (a popup opens from the frame that draws it).
void open_if(bool& pending, const char* title) {
  if (!pending) return;
  ImGui::OpenPopup(title);
  pending = false;
}

}  // namespace

void Dialogs::show_error(const std::string& message) {
  error_message_ = message;
  error_pending_ = true;
  std::fprintf(stderr, "sculptkit: error: %s\n", message.c_str());
}

bool Dialogs::request(const ui::PendingAction& action, bool document_modified) {
  if (unsaved_.request(action, document_modified)) return true;
  unsaved_pending_ = true;
  return false;
}

std::optional<std::vector<std::string>> Dialogs::save(const Document& doc, const std::string& path,
                                                      SaveOptions options) {
  auto warnings = split_.save(doc, path, std::move(options));
  if (!warnings) split_pending_ = true;
  return warnings;
}

void Dialogs::draw_error(const KeyTapped& tapped) {
  open_if(error_pending_, "Error");
  if (!ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::PushTextWrapPos(560);
  ImGui::TextUnformatted(error_message_.c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::Button("OK") || tapped(GLFW_KEY_ENTER) || tapped(GLFW_KEY_ESCAPE)) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

std::optional<ui::PromptOutcome> Dialogs::draw_unsaved(const KeyTapped& tapped) {
  open_if(unsaved_pending_, "Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return std::nullopt;
  ImGui::Text("The document has unsaved changes. Save them first?");
  std::optional<ui::PromptChoice> choice;
  if (ImGui::Button("Save")) choice = ui::PromptChoice::save;
  ImGui::SameLine();
  if (ImGui::Button("Discard")) choice = ui::PromptChoice::discard;
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || tapped(GLFW_KEY_ESCAPE)) choice = ui::PromptChoice::cancel;
  std::optional<ui::PromptOutcome> outcome;
  if (choice) {
    ImGui::CloseCurrentPopup();
    outcome = unsaved_.resolve(*choice);
  }
  ImGui::EndPopup();
  return outcome;
}

std::optional<ui::SplitChoice> Dialogs::draw_split(const KeyTapped& tapped) {
  open_if(split_pending_, "Split instances?");
  if (!ImGui::BeginPopupModal("Split instances?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return std::nullopt;
  if (split_.pending()) {
    ImGui::PushTextWrapPos(560);  // as the Error modal: an auto-sized window wraps at its own width
    ImGui::TextUnformatted(split_.pending()->question.c_str());
    ImGui::PopTextWrapPos();
  }
  std::optional<ui::SplitChoice> choice;
  if (ImGui::Button("Split instances")) choice = ui::SplitChoice::split;
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || tapped(GLFW_KEY_ESCAPE)) choice = ui::SplitChoice::cancel;
  if (choice) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return choice;
}

Dialogs::RecoveryAnswer Dialogs::draw_recovery_offer(const std::string& recovery_path, const KeyTapped& tapped) {
  open_if(offer_recovery_, "Restore unsaved work?");
  RecoveryAnswer answer;
  if (!ImGui::BeginPopupModal("Restore unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return answer;
  ImGui::Text("sculptkit did not close cleanly. A recovery copy exists:\n%s", recovery_path.c_str());
  // Enter restores, Esc discards (the keyboard path a person expects, and what the GUI test drives).
  if (ImGui::Button("Restore (Enter)") || tapped(GLFW_KEY_ENTER) || tapped(GLFW_KEY_KP_ENTER)) {
    ImGui::CloseCurrentPopup();
    answer.restore = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard (Esc)") || tapped(GLFW_KEY_ESCAPE)) {
    ImGui::CloseCurrentPopup();
    answer.discard = true;
  }
  ImGui::EndPopup();
  return answer;
}

}  // namespace sk::gui
