#include "core/mesh/document.h"

namespace sk {

int Document::find_sculpt(const std::string& name) const {
  for (size_t i = 0; i < sculpts.size(); ++i)
    if (sculpts[i].name == name) return static_cast<int>(i);
  return -1;
}

Positions Document::sculpt_positions(int index) const {
  return sculpts[static_cast<size_t>(index)].shape.positions(rest);
}

void Document::set_sculpt_positions(int index, const Positions& full) {
  sculpts[static_cast<size_t>(index)].shape.set(rest, full);
}

void Document::add_sculpt(std::string name, const Positions& full) {
  sculpts.push_back({std::move(name), SculptShape(rest, full)});
}

std::vector<Positions> sculpt_shapes(const Document& doc) {
  std::vector<Positions> shapes;
  shapes.reserve(doc.sculpts.size());
  for (size_t s = 0; s < doc.sculpts.size(); ++s) shapes.push_back(doc.sculpt_positions(static_cast<int>(s)));
  return shapes;
}

void Document::set_rest(const Positions& new_rest) {
  for (Sculpt& sculpt : sculpts) sculpt.shape.rebase(rest, new_rest);
  rest = new_rest;
}

}  // namespace sk
