// --pose NAME@SECONDS and --as NAME of the shape-editing subcommands: the tool edits the skinned
// character in that pose, and the edit is stored as a rest-space corrective (core/tools/corrective).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/shape_output.h"
#include "app/common/args.h"
#include "core/mesh/document.h"
#include "core/rig/pose.h"
#include "core/rig/skin.h"
#include "core/tools/corrective/corrective.h"

// The usage lines of --pose, --as and --shape-weight, shared by every command that takes them.
#define SK_CLI_POSE_USAGE                                                                       \
  "  --pose NAME@T     edit the skinned character posed by animation NAME at T seconds (or\n" \
  "                    bind); a .gltf/.glb OUT gets the edit as the rest-space corrective\n"  \
  "                    --as NAME (a morph target appended to the skinned mesh), OUT.obj the\n" \
  "                    edited posed mesh\n"                                                   \
  "  --shape-weight NAME=W  with --pose: morph weight of sculpt NAME instead of the file's\n"

namespace sk::cli {

class PoseEdit {
 public:
  // Reads --pose, --as and --shape-weight (call before args.finish()).
  explicit PoseEdit(Args& args);

  // The shape to edit (a copy): chosen_shape(doc, sculpt_name, path) without --pose, else the
  // document posed (morph targets at their weights, then skinned). Throws sk::Error for a bad pose
  // or a document without a skin, UsageError for --pose with --sculpt.
  Positions& shape(const Document& doc, const std::optional<std::string>& sculpt_name, const std::string& path);

  // Without --pose: puts the edited shape back into the document. With --pose and a glTF output:
  // turns the edited posed mesh into corrective --as appended to the document and prints the
  // inversion's report (an .obj output just gets the posed mesh).
  void store(Document& doc, const std::string& out_path);

 private:
  std::optional<PoseSpec> spec_;
  std::optional<std::string> name_;
  std::vector<std::pair<std::string, double>> weights_;
  Rig rig_;
  Pose pose_;
  ChosenShape chosen_;  // without --pose
  Positions posed_;
};

// --shape-weight NAME=W (repeatable): morph weights given instead of the file's at the pose.
std::vector<std::pair<std::string, double>> read_shape_weights(Args& args);

// The pose `spec` of `doc` with those weights applied.
Pose evaluate_pose_with_weights(const Document& doc, const Rig& rig, const PoseSpec& spec,
                                const std::vector<std::pair<std::string, double>>& weights);

// Prints the corrective report line of `stats` (stdout) for corrective `name` at `pose`.
void print_corrective_report(const std::string& name, const PoseSpec& pose, const CorrectiveStats& stats,
                             double diagonal);

}  // namespace sk::cli
