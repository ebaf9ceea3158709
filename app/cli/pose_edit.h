// --pose NAME@SECONDS and --as NAME of the shape-editing subcommands: the tool edits the skinned
// character in that pose, and the edit is stored as a rest-space corrective (core/tools/corrective).
#pragma once
#include <optional>
#include <string>

#include "app/common/args.h"
#include "core/mesh/document.h"
#include "core/rig/pose.h"
#include "core/rig/skin.h"
#include "core/tools/corrective/corrective.h"

namespace sk::cli {

class PoseEdit {
 public:
  // Reads --pose and --as (call before args.finish()).
  explicit PoseEdit(Args& args);

  // The shape to edit: chosen_shape(doc, sculpt_name, path) without --pose, else the document
  // posed (morph targets at their weights, then skinned). Throws sk::Error for a bad pose or a
  // document without a skin, UsageError for --pose with --sculpt.
  Positions& shape(Document& doc, const std::optional<std::string>& sculpt_name, const std::string& path);

  // With --pose and a glTF output: turns the edited posed mesh into corrective --as appended to
  // the document and prints the inversion's report (an .obj output just gets the posed mesh).
  void store(Document& doc, const std::string& out_path);

 private:
  std::optional<PoseSpec> spec_;
  std::optional<std::string> name_;
  Rig rig_;
  Pose pose_;
  Positions posed_;
};

// Prints the corrective report line of `stats` (stdout) for corrective `name` at `pose`.
void print_corrective_report(const std::string& name, const PoseSpec& pose, const CorrectiveStats& stats,
                             double diagonal);

}  // namespace sk::cli
