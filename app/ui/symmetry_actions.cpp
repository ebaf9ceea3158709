#include "app/ui/symmetry_actions.h"

#include <cstdio>

#include "core/base/error.h"

namespace sk::ui {
namespace {

bool valid_sculpt(const DocumentSession& session, int index) {
  return index >= 0 && index < static_cast<int>(session.document().sculpts.size());
}

}  // namespace

const SymmetryOps* SymmetryActions::ops(const DocumentSession& session, std::string& error) {
  const Document& doc = session.document();
  const SymmetryMap& map = cache_.get(doc.topology, doc.rest, options_);
  if (!ops_ || ops_computation_ != cache_.num_computations()) {
    ops_.reset();
    try {
      ops_.emplace(*doc.topology, doc.rest, map, options_.plane, doc.path.empty() ? "mesh" : doc.path);
    } catch (const Error& e) {
      error = e.what();
      return nullptr;
    }
    ops_computation_ = cache_.num_computations();
  }
  return &*ops_;
}

std::string SymmetryActions::map_summary(const DocumentSession& session) {
  const Document& doc = session.document();
  const SymmetryMap& map = cache_.get(doc.topology, doc.rest, options_);
  char line[160];
  std::snprintf(line, sizeof line, "%.2f%% matched by %s, %d on the seam, %d unmatched",
                100 * map.matched_fraction(), symmetry_match_name(map.match), map.num_seam,
                map.num_unmatched);
  return line;
}

std::string SymmetryActions::flip(DocumentSession& session, int index) {
  if (!valid_sculpt(session, index)) return "no sculpt is active";
  std::string error;
  const SymmetryOps* o = ops(session, error);
  if (!o) return error;
  const Document& doc = session.document();
  const Sculpt& sculpt = doc.sculpts[index];
  const Positions flipped = o->flip(doc.sculpt_positions(index));
  const std::string swapped = flipped_sculpt_name(sculpt.name);
  const std::string label = "Flip " + sculpt.name;
  const int existing = swapped.empty() ? -1 : session.document().find_sculpt(swapped);
  if (existing >= 0) return session.set_sculpt_positions(existing, flipped, label);
  return session.add_sculpt({swapped.empty() ? sculpt.name + "_flipped" : swapped, SculptShape(doc.rest, flipped)}, label);
}

std::string SymmetryActions::mirror(DocumentSession& session, int index, MirrorSide keep) {
  if (!valid_sculpt(session, index)) return "no sculpt is active";
  std::string error;
  const SymmetryOps* o = ops(session, error);
  if (!o) return error;
  const Document& doc = session.document();
  return session.set_sculpt_positions(index, o->mirror(doc.sculpt_positions(index), keep), "Mirror " + doc.sculpts[index].name);
}

std::string SymmetryActions::split(DocumentSession& session, int index, double width) {
  if (!valid_sculpt(session, index)) return "no sculpt is active";
  if (!(width >= 0)) return "the falloff width must not be negative";
  std::string error;
  const SymmetryOps* o = ops(session, error);
  if (!o) return error;
  const Document& doc = session.document();
  const SplitSculpt halves = o->split(doc.sculpt_positions(index), width);
  const std::string name = doc.sculpts[index].name;
  const auto names = split_sculpt_names(name);
  std::vector<Sculpt> added;
  added.push_back({names[0], SculptShape(doc.rest, halves.left)});
  added.push_back({names[1], SculptShape(doc.rest, halves.right)});
  return session.add_sculpts(std::move(added), "Split " + name);
}

std::string SymmetryActions::combine(DocumentSession& session, const std::vector<int>& indices,
                                     const std::string& name) {
  if (indices.empty()) return "no sculpts to combine";
  const Document& doc = session.document();
  std::vector<Positions> shapes;
  for (int i : indices) {
    if (!valid_sculpt(session, i)) return "no sculpt " + std::to_string(i);
    shapes.push_back(doc.sculpt_positions(i));
  }
  std::vector<const Positions*> parts;
  for (const Positions& shape : shapes) parts.push_back(&shape);
  return session.add_sculpt({name, SculptShape(doc.rest, combine_sculpts(doc.rest, parts))}, "Combine into " + name);
}

}  // namespace sk::ui
