#include "app/cli/pose_edit.h"

#include <cstdio>
#include <cstdlib>

#include "core/io/io.h"

namespace sk::cli {

std::vector<std::pair<std::string, double>> read_shape_weights(Args& args) {
  std::vector<std::pair<std::string, double>> weights;
  for (const std::string& item : args.values("--shape-weight")) {
    const size_t eq = item.rfind('=');
    char* end = nullptr;
    const double w = eq == std::string::npos ? 0 : std::strtod(item.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || end == item.c_str() + eq + 1 || *end != '\0')
      throw UsageError("--shape-weight wants NAME=WEIGHT, got '" + item + "'");
    weights.emplace_back(item.substr(0, eq), w);
  }
  return weights;
}

Pose evaluate_pose_with_weights(const Document& doc, const Rig& rig, const PoseSpec& spec,
                                const std::vector<std::pair<std::string, double>>& weights) {
  Pose pose = evaluate_pose(doc, rig, spec);
  for (const auto& [name, w] : weights) set_shape_weight(doc, pose, name, w);
  return pose;
}

PoseEdit::PoseEdit(Args& args) : name_(args.value("--as")), weights_(read_shape_weights(args)) {
  if (const auto text = args.value("--pose")) spec_ = parse_pose_spec(*text);
  if ((name_ || !weights_.empty()) && !spec_) throw UsageError("--as and --shape-weight need --pose");
}

Positions& PoseEdit::shape(const Document& doc, const std::optional<std::string>& sculpt_name,
                           const std::string& path) {
  if (!spec_) {
    chosen_ = chosen_shape(doc, sculpt_name, path);
    return chosen_.positions;
  }
  if (sculpt_name) throw UsageError("--pose edits the posed character: it takes no --sculpt");
  rig_ = read_rig(doc);
  pose_ = evaluate_pose_with_weights(doc, rig_, *spec_, weights_);
  posed_ = posed_positions(doc, rig_, pose_);
  return posed_;
}

void PoseEdit::store(Document& doc, const std::string& out_path) {
  if (!spec_) return put_back(doc, chosen_);
  if (lower_extension(out_path) == ".obj") return;
  if (!name_) throw UsageError("--pose with a .gltf/.glb output needs --as NAME (the corrective's name)");
  CorrectiveStats stats;
  const Positions sculpt = corrective_sculpt(doc, rig_, pose_, posed_, {}, &stats);
  if (stats.moved == 0) {  // an edit that moved nothing (an empty selection) adds no empty target
    std::printf("corrective '%s' at %s: the edit moved no vertex, so no corrective is added\n", name_->c_str(),
                pose_label(*spec_).c_str());
    return;
  }
  add_corrective(doc, *name_, sculpt, rig_, pose_);
  print_corrective_report(*name_, *spec_, stats, bounding_box_diagonal(posed_));
}

void print_corrective_report(const std::string& name, const PoseSpec& pose, const CorrectiveStats& stats,
                             double diagonal) {
  std::printf("corrective '%s' at %s: %d vertices moved, %d near-singular (regularised least squares); "
              "largest residual %.3g (%.3g of the bounding-box diagonal), %.3g where inverted\n",
              name.c_str(), pose_label(pose).c_str(), stats.moved, stats.regularised, stats.max_residual,
              diagonal > 0 ? stats.max_residual / diagonal : 0.0, stats.max_inverted_residual);
}

}  // namespace sk::cli
