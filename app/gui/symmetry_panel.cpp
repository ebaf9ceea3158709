#include "app/gui/symmetry_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "core/tools/symmetry/symmetry_map.h"

namespace sk::gui {
namespace {

constexpr const char* kPlanes[] = {"x", "y", "z"};
constexpr const char* kMatches[] = {"topology", "position"};

std::string quoted(const std::string& name) { return "'" + name + "'"; }

// The names of the sculpts from index `first` on, quoted, joined by " and ".
std::string names_from(const Document& doc, size_t first) {
  std::string out;
  for (size_t i = first; i < doc.sculpts.size(); ++i) out += (out.empty() ? "" : " and ") + quoted(doc.sculpts[i].name);
  return out;
}

}  // namespace

void SymmetryPanel::reset() {
  actions_ = ui::SymmetryActions();
  actions_.options().plane = parse_symmetry_plane(kPlanes[plane_], "plane");
  split_width_ = 0;
  summary_.clear();
}

double SymmetryPanel::default_split_width(const ui::DocumentSession& session) const {
  const Positions& rest = session.document().rest;
  if (rest.rows() == 0) return 1.0;
  return std::max(sk::default_split_width(rest, parse_symmetry_plane(kPlanes[plane_], "plane")), 1e-6);
}

void SymmetryPanel::draw_options() {
  if (ImGui::Combo("Plane", &plane_, kPlanes, 3)) {
    actions_.options().plane = parse_symmetry_plane(kPlanes[plane_], "plane");
    split_width_ = 0;
    summary_.clear();
  }
  int match = actions_.options().match == SymmetryMatch::topology ? 0 : 1;
  if (ImGui::Combo("Match by", &match, kMatches, 2)) {
    actions_.options().match = match == 0 ? SymmetryMatch::topology : SymmetryMatch::position;
    summary_.clear();
  }
}

void SymmetryPanel::draw(ui::DocumentSession& session, const std::function<void()>& before_edit,
                         const std::function<void(const std::string&)>& report,
                         const std::function<void(const std::string&)>& done) {
  if (!ImGui::TreeNode("Symmetry")) return;
  draw_options();
  if (ImGui::Button("Check map")) summary_ = actions_.map_summary(session);
  if (!summary_.empty()) ImGui::TextWrapped("%s", summary_.c_str());
  const int active = session.active_sculpt();
  const std::string name = active >= 0 ? session.document().sculpts[active].name : "";
  // Runs an action; on success reports `what` followed by the sculpts it added (or `changed`).
  auto run = [&](const std::function<std::string()>& action, const std::string& what, const std::string& changed,
                 const std::string& tail) {
    before_edit();
    const size_t before = session.document().sculpts.size();
    if (const std::string message = action(); !message.empty()) {
      report(message);
      return;
    }
    const std::string added = names_from(session.document(), before), into = added.empty() ? quoted(changed) : added;
    done(what + " " + quoted(name) + (into == quoted(name) ? "" : " into " + into) + tail);
  };
  ImGui::BeginDisabled(active < 0);
  if (ImGui::Button("Flip")) {
    const std::string other = flipped_sculpt_name(name);
    run([&] { return actions_.flip(session, active); }, "flipped", other.empty() ? name + "_flipped" : other, "");
  }
  ImGui::SameLine();
  if (ImGui::Button("Mirror +"))
    run([&] { return actions_.mirror(session, active, MirrorSide::positive); }, "mirrored", name, " (+ side kept)");
  ImGui::SameLine();
  if (ImGui::Button("Mirror -"))
    run([&] { return actions_.mirror(session, active, MirrorSide::negative); }, "mirrored", name, " (- side kept)");
  if (split_width_ <= 0) split_width_ = static_cast<float>(default_split_width(session));
  ImGui::SetNextItemWidth(90);
  ImGui::DragFloat("##split_width", &split_width_, split_width_ * 0.01f, 1e-6f, 1e6f, "%.3g");
  ImGui::SameLine();
  if (ImGui::Button("Split into _L/_R")) {
    char width[64];
    std::snprintf(width, sizeof width, " with a %.17g wide falloff", static_cast<double>(split_width_));
    run([&] { return actions_.split(session, active, split_width_); }, "split", name, width);
  }
  // Combine needs the active sculpt's other side (smile_L with smile_R) in the document.
  const std::string other = flipped_sculpt_name(name);
  const int other_index = other.empty() ? -1 : session.document().find_sculpt(other);
  ImGui::BeginDisabled(other_index < 0);
  if (ImGui::Button("Combine _L + _R"))
    run([&] { return actions_.combine(session, {active, other_index}, combined_sculpt_name(name)); }, "combined",
        combined_sculpt_name(name), " (with '" + other + "')");
  ImGui::EndDisabled();
  ImGui::EndDisabled();
  ImGui::TreePop();
}

}  // namespace sk::gui
