#include "app/ui/document_session.h"

#include "core/io/document_parts.h"

#include <algorithm>
#include <memory>

#include "core/base/error.h"
#include "core/tools/corrective/corrective.h"

namespace sk::ui {

namespace {

// Changed entries of a selection edit, so a stroke on a 100k mesh stores only what it touched.
struct WeightDiff {
  std::vector<int> index;
  std::vector<double> before, after;
};

WeightDiff diff_weights(const VertexWeights& before, const VertexWeights& after) {
  WeightDiff d;
  for (int i = 0; i < before.size(); ++i) {
    if (before[i] != after[i]) {
      d.index.push_back(i);
      d.before.push_back(before[i]);
      d.after.push_back(after[i]);
    }
  }
  return d;
}

// Changed rows of a shape edit: their indices and the values the sculpt does not hold now (from
// before the edit while it is applied, from after it once undone). Undo and redo both swap them
// with the sculpt's, so an edit keeps one copy of its rows, not two.
struct RowSwap {
  std::vector<int> row;
  Positions other;
};

RowSwap diff_rows(const Positions& before, const Positions& after) {
  RowSwap d;
  for (int i = 0; i < before.rows(); ++i)
    if (before.row(i) != after.row(i)) d.row.push_back(i);
  d.other.resize(static_cast<int>(d.row.size()), 3);
  for (int k = 0; k < static_cast<int>(d.row.size()); ++k) d.other.row(k) = before.row(d.row[k]);
  return d;
}

std::size_t shape_bytes(const Positions& p) { return static_cast<std::size_t>(p.size()) * 8; }

std::size_t sculpts_bytes(const std::vector<Sculpt>& sculpts) {
  std::size_t bytes = 0;
  for (const Sculpt& s : sculpts) bytes += s.shape.bytes();
  return bytes;
}

// base_k (built by appending: GCC 12 misreports "lit" + std::string&& under -Wrestrict).
std::string suffixed(const std::string& base, int k) {
  std::string s = base;
  s += '_';
  s += std::to_string(k);
  return s;
}

}  // namespace

DocumentSession::DocumentSession(Document doc) : doc_(std::move(doc)) {
  selection_ = VertexWeights::Zero(doc_.num_vertices());
  active_ = doc_.sculpts.empty() ? -1 : 0;
  saved_state_ = history_.state_id();
  parts_state_ = initial_parts_state(parts());
}

const std::vector<Part>& DocumentSession::parts() const {
  if (parts_version_ != sculpts_version_) {
    parts_ = recorded_parts_.empty() ? document_parts(doc_) : recorded_parts(doc_, recorded_parts_);
    for (Part& part : parts_) {
      for (const auto& [sculpt, meshes] : declared_meshes_)
        if (meshes.count(part.mesh) && doc_.find_sculpt(sculpt) >= 0 && !part_carries(part, sculpt))
          part.sculpts.push_back(sculpt);
      std::sort(part.sculpts.begin(), part.sculpts.end(), [this](const std::string& a, const std::string& b) {
        return doc_.find_sculpt(a) < doc_.find_sculpt(b);
      });
    }
    parts_version_ = sculpts_version_;
  }
  return parts_;
}

void DocumentSession::set_parts_state(PartsState state) {
  if (state.hidden != parts_state_.hidden) touch_shape();
  if (state != parts_state_) ++parts_changes_;
  parts_state_ = std::move(state);
  keep_selection_editable();
}

RecoveryParts DocumentSession::recovery_parts() const {
  return {parts(), parts_state_.hidden, parts_state_.locked};
}

void DocumentSession::restore_parts(RecoveryParts recovered) {
  if (recovered.parts.empty()) return;
  recorded_parts_ = std::move(recovered.parts);
  ++sculpts_version_;
  set_parts_state({std::move(recovered.hidden), std::move(recovered.locked)});
}

const Positions& DocumentSession::shown_positions(const Positions* preview, Positions& scratch) const {
  const Positions& shape = preview ? *preview : display_positions(scratch);
  if (!any_hidden(parts_state_)) return shape;
  if (&shape != &scratch) scratch = shape;
  collapse_hidden(parts(), parts_state_, scratch);
  return scratch;
}

void DocumentSession::keep_selection_editable() {
  const std::vector<Part>& all = parts();
  PartMask shown_unlocked(all.size());
  for (size_t p = 0; p < all.size(); ++p) shown_unlocked[p] = !parts_state_.hidden[p] && !parts_state_.locked[p];
  if (restrict_selection(all, shown_unlocked, selection_).total() > 0) ++selection_version_;
}

std::string DocumentSession::active_name() const {
  return active_ < 0 ? std::string() : doc_.sculpts[static_cast<size_t>(active_)].name;
}

VertexWeights DocumentSession::tool_selection() const {
  VertexWeights weights = selection_;
  restrict_selection(parts(), editable_parts(parts(), parts_state_, active_name()), weights);
  return weights;
}

void DocumentSession::set_active_sculpt(int index) {
  int clamped = std::clamp(index, -1, static_cast<int>(doc_.sculpts.size()) - 1);
  if (clamped == active_) return;
  active_ = clamped;
  touch_shape();
}

const Positions& DocumentSession::active_positions() const {
  if (active_ < 0) return doc_.rest;
  if (active_shape_.sculpt != active_ || active_shape_.version != shape_version_) {
    active_shape_.positions = doc_.sculpt_positions(active_);
    active_shape_.sculpt = active_;
    active_shape_.version = shape_version_;
  }
  return active_shape_.positions;
}

Positions DocumentSession::display_positions() const {
  if (active_ < 0 || preview_weight_ == 1.0) return active_positions();
  return doc_.rest + preview_weight_ * (active_positions() - doc_.rest);
}

const Positions& DocumentSession::display_positions(Positions& scratch) const {
  if (active_ < 0 || preview_weight_ == 1.0) return active_positions();
  scratch = display_positions();
  return scratch;
}

void DocumentSession::set_preview_weight(double w) {
  w = std::clamp(w, 0.0, 1.0);
  if (w == preview_weight_) return;
  preview_weight_ = w;
  touch_shape();
}

void DocumentSession::begin_stroke() {
  stroke_start_ = selection_;
  in_stroke_ = true;
}

VertexWeights& DocumentSession::selection_for_stroke() {
  ++selection_version_;
  return selection_;
}

void DocumentSession::end_stroke(const std::string& label) {
  if (!in_stroke_) return;
  in_stroke_ = false;
  keep_selection_editable();
  auto d = std::make_shared<WeightDiff>(diff_weights(stroke_start_, selection_));
  stroke_start_.resize(0);
  if (d->index.empty()) return;
  auto apply = [this, d](const std::vector<double>& values) {
    for (std::size_t k = 0; k < d->index.size(); ++k) selection_[d->index[k]] = values[k];
    ++selection_version_;
  };
  history_.push({label, [apply, d] { apply(d->before); }, [apply, d] { apply(d->after); },
                 d->index.size() * 24});
}

void DocumentSession::set_selection(VertexWeights weights, const std::string& label) {
  if (weights.size() != selection_.size()) return;
  begin_stroke();
  selection_ = std::move(weights);
  ++selection_version_;
  end_stroke(label);
}

std::string DocumentSession::set_sculpt_positions(int index, const Positions& positions,
                                                  const std::string& label) {
  if (index < 0 || index >= static_cast<int>(doc_.sculpts.size())) return "no sculpt is active";
  if (positions.rows() != doc_.rest.rows()) return "shape has the wrong number of vertices";
  auto d = std::make_shared<RowSwap>(diff_rows(doc_.sculpt_positions(index), positions));
  if (d->row.empty()) return "";
  doc_.sculpts[index].shape.set_rows(doc_.rest, d->row, positions(d->row, Eigen::all));
  touch_sculpts();
  auto swap = [this, d, index] {
    const Positions now = doc_.sculpt_positions(index)(d->row, Eigen::all);
    doc_.sculpts[index].shape.set_rows(doc_.rest, d->row, d->other);
    d->other = now;
    touch_sculpts();
  };
  history_.push({label, swap, swap, shape_bytes(d->other) + d->row.size() * 4});
  return "";
}

std::string DocumentSession::reset_sculpt_to_rest(int index) {
  if (index < 0 || index >= static_cast<int>(doc_.sculpts.size())) return "no sculpt is active";
  return set_sculpt_positions(index, doc_.rest, "Reset " + doc_.sculpts[index].name + " to rest");
}

void DocumentSession::insert_sculpt_at(int index, Sculpt sculpt) {
  doc_.sculpts.insert(doc_.sculpts.begin() + index, std::move(sculpt));
  touch_sculpts();
}

void DocumentSession::erase_sculpt_at(int index) {
  doc_.sculpts.erase(doc_.sculpts.begin() + index);
  if (active_ >= static_cast<int>(doc_.sculpts.size())) active_ = static_cast<int>(doc_.sculpts.size()) - 1;
  touch_sculpts();
}

std::string DocumentSession::add_sculpt(Sculpt sculpt, const std::string& label) {
  std::vector<Sculpt> one;
  one.push_back(std::move(sculpt));
  return add_sculpts(std::move(one), label);
}

std::string DocumentSession::add_sculpts(std::vector<Sculpt> sculpts, const std::string& label) {
  if (sculpts.empty()) return "nothing to add";
  for (Sculpt& s : sculpts) {
    if (s.shape.vertex_count() != doc_.rest.rows())
      return "sculpt \"" + s.name + "\" has " + std::to_string(s.shape.vertex_count()) +
             " vertices, the document has " + std::to_string(doc_.rest.rows());
  }
  // Names must stay unique: rename clashes in order (the later ones see the earlier additions).
  auto added = std::make_shared<std::vector<Sculpt>>();
  auto taken = [&](const std::string& n) {
    return doc_.find_sculpt(n) >= 0 ||
           std::any_of(added->begin(), added->end(), [&](const Sculpt& a) { return a.name == n; });
  };
  for (Sculpt& s : sculpts) {
    std::string name = s.name.empty() ? "sculpt" : s.name;
    if (taken(name)) {
      int k = 2;
      while (taken(suffixed(name, k))) ++k;
      name = suffixed(name, k);
    }
    s.name = name;
    declared_meshes_.erase(name);  // an earlier sculpt of that name no longer exists
    added->push_back(std::move(s));
  }
  const int first = static_cast<int>(doc_.sculpts.size());
  auto redo = [this, added, first] {
    for (std::size_t k = 0; k < added->size(); ++k) insert_sculpt_at(first + static_cast<int>(k), (*added)[k]);
    active_ = first;
  };
  auto undo = [this, added, first] {
    for (std::size_t k = added->size(); k-- > 0;) erase_sculpt_at(first + static_cast<int>(k));
  };
  redo();
  history_.push({label, undo, redo, sculpts_bytes(*added)});
  return "";
}

std::string DocumentSession::add_corrective(const std::string& name, const Positions& sculpt, const Rig& rig,
                                            const Pose& pose) {
  const auto before = doc_.gltf;
  try {
    sk::add_corrective(doc_, name, sculpt, rig, pose);
  } catch (const Error& e) {
    return e.what();
  }
  auto added = std::make_shared<Sculpt>(doc_.sculpts.back());
  const auto after = doc_.gltf;
  const int index = static_cast<int>(doc_.sculpts.size()) - 1;
  auto redo = [this, added, after, index] {
    doc_.gltf = after;
    insert_sculpt_at(index, *added);
    active_ = index;
  };
  auto undo = [this, before, index] {
    doc_.gltf = before;
    erase_sculpt_at(index);
  };
  doc_.gltf = before;
  doc_.sculpts.pop_back();
  redo();
  history_.push({"Corrective " + name, undo, redo, added->shape.bytes()});
  return "";
}

std::string DocumentSession::copy_sculpt(int index) {
  if (index < 0 || index >= static_cast<int>(doc_.sculpts.size())) return "no sculpt is active";
  Sculpt copy = doc_.sculpts[index];
  copy.name = unique_name(copy.name + "_copy");
  return add_sculpt(std::move(copy), "Copy " + doc_.sculpts[index].name);
}

std::string DocumentSession::delete_sculpt(int index) {
  if (index < 0 || index >= static_cast<int>(doc_.sculpts.size())) return "no sculpt is active";
  auto removed = std::make_shared<Sculpt>(doc_.sculpts[index]);
  const int previous_active = active_;
  auto redo = [this, index] { erase_sculpt_at(index); };
  auto undo = [this, removed, index, previous_active] {
    insert_sculpt_at(index, *removed);
    active_ = previous_active;
  };
  redo();
  history_.push({"Delete " + removed->name, undo, redo, removed->shape.bytes()});
  return "";
}

std::string DocumentSession::rename_sculpt(int index, const std::string& name) {
  if (index < 0 || index >= static_cast<int>(doc_.sculpts.size())) return "no sculpt is active";
  if (name.empty()) return "a sculpt name cannot be empty";
  const std::string old_name = doc_.sculpts[index].name;
  if (name == old_name) return "";
  if (doc_.find_sculpt(name) >= 0) return "a sculpt named \"" + name + "\" already exists";
  auto set = [this, index](const std::string& n) {
    // A sculpt made for some meshes stays theirs under its new name.
    if (auto declared = declared_meshes_.extract(doc_.sculpts[index].name)) {
      declared.key() = n;
      declared_meshes_.insert(std::move(declared));
    }
    doc_.sculpts[index].name = n;
    ++sculpts_version_;
  };
  set(name);
  history_.push({"Rename " + old_name + " to " + name, [set, old_name] { set(old_name); },
                 [set, name] { set(name); }, name.size() + old_name.size()});
  return "";
}

std::string DocumentSession::add_sculpt_from_rest(const PartMask& scope) {
  std::set<std::string> meshes;
  for (size_t p = 0; p < parts().size() && p < scope.size(); ++p)
    if (scope[p]) meshes.insert(parts()[p].mesh);
  if (meshes.empty()) return "choose at least one part for the new sculpt";
  const std::string name = unique_name("sculpt");
  if (std::string m = add_sculpt({name, SculptShape(doc_.rest, doc_.rest)}, "New sculpt"); !m.empty()) return m;
  declared_meshes_[name] = std::move(meshes);
  ++sculpts_version_;
  return "";
}

std::string DocumentSession::unique_name(const std::string& base) const {
  if (doc_.find_sculpt(base) < 0) return base;
  int k = 2;
  while (doc_.find_sculpt(suffixed(base, k)) >= 0) ++k;
  return suffixed(base, k);
}

void DocumentSession::undo() {
  if (in_stroke_) end_stroke();
  history_.undo();
  keep_selection_editable();
}

void DocumentSession::redo() {
  if (in_stroke_) end_stroke();
  history_.redo();
  keep_selection_editable();
}

void DocumentSession::mark_saved(const std::string& path) {
  doc_.path = path;
  saved_state_ = history_.state_id();
}

}  // namespace sk::ui
