#include "app/ui/parts_state.h"

#include <algorithm>

namespace sk::ui {

PartsState initial_parts_state(const std::vector<Part>& parts) {
  return {std::vector<bool>(parts.size(), false), std::vector<bool>(parts.size(), false)};
}

PartsState toggle_hidden(PartsState state, int part) {
  state.hidden[static_cast<size_t>(part)] = !state.hidden[static_cast<size_t>(part)];
  return state;
}

PartsState isolate(PartsState state, int part) {
  const size_t p = static_cast<size_t>(part);
  bool alone = !state.hidden[p];
  for (size_t q = 0; q < state.hidden.size(); ++q) alone = alone && (q == p || state.hidden[q]);
  if (alone) return show_all(std::move(state));
  for (size_t q = 0; q < state.hidden.size(); ++q) state.hidden[q] = q != p;
  return state;
}

PartsState show_all(PartsState state) {
  std::fill(state.hidden.begin(), state.hidden.end(), false);
  return state;
}

PartsState toggle_locked(const std::vector<Part>& parts, PartsState state, int part) {
  const bool lock = !state.locked[static_cast<size_t>(part)];
  for (size_t q = 0; q < parts.size(); ++q)
    if (parts[q].mesh == parts[static_cast<size_t>(part)].mesh) state.locked[q] = lock;
  return state;
}

bool any_hidden(const PartsState& state) {
  return std::any_of(state.hidden.begin(), state.hidden.end(), [](bool b) { return b; });
}

void collapse_hidden(const std::vector<Part>& parts, const PartsState& state, Positions& shown) {
  for (size_t p = 0; p < parts.size(); ++p)
    if (state.hidden[p] && parts[p].vertex_count > 0)
      shown.middleRows(parts[p].first_vertex, parts[p].vertex_count).rowwise() =
          Eigen::RowVector3d(shown.row(parts[p].first_vertex));
}

PartMask editable_parts(const std::vector<Part>& parts, const PartsState& state, const std::string& sculpt) {
  PartMask scope = sculpt.empty() ? PartMask(parts.size(), true) : parts_carrying(parts, sculpt);
  if (std::none_of(scope.begin(), scope.end(), [](bool b) { return b; })) scope.assign(parts.size(), true);
  for (size_t p = 0; p < parts.size(); ++p) scope[p] = scope[p] && !state.hidden[p] && !state.locked[p];
  return scope;
}

PartMask greyed_parts(const std::vector<Part>& parts, const std::string& sculpt) {
  PartMask greyed(parts.size(), false);
  if (sculpt.empty()) return greyed;
  for (size_t p = 0; p < parts.size(); ++p) greyed[p] = !part_carries(parts[p], sculpt);
  return greyed;
}

PartMask new_sculpt_parts(const std::vector<Part>& parts, const VertexWeights& selection) {
  PartMask under(parts.size(), false);
  for (size_t p = 0; p < parts.size(); ++p)
    under[p] = (selection.segment(parts[p].first_vertex, parts[p].vertex_count).array() > 0).any();
  if (std::none_of(under.begin(), under.end(), [](bool b) { return b; })) return PartMask(parts.size(), true);
  return whole_meshes(parts, std::move(under));
}

std::string parts_carrying_text(const std::vector<Part>& parts, const std::string& sculpt) {
  std::string text;
  for (const Part& part : parts)
    if (part_carries(part, sculpt)) text += (text.empty() ? "" : ", ") + part.node;
  return text;
}

}  // namespace sk::ui
