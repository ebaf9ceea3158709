// sculptkit-cli corrective: a posed mesh sculpted in another tool → a rest-space corrective.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/pose_edit.h"
#include "app/cli/shape_output.h"
#include "core/io/io.h"
#include "core/rig/pose.h"
#include "core/tools/corrective/corrective.h"

namespace sk::cli {

const char* const kCorrectiveUsage =
    "usage:\n"
    "  sculptkit-cli corrective --mesh CHAR.glb --pose NAME@T --posed FIXED.obj --as NAME -o OUT.glb\n"
    "                           [--shape-weight NAME=W ...] [--static-tolerance E]\n"
    "\n"
    "Turns FIXED, the character posed by animation NAME at T seconds (or 'bind') and sculpted,\n"
    "into the rest-space corrective NAME: per vertex the delta d with skin(rest + active shapes\n"
    "+ d) = FIXED, by inverting the vertex's blended skinning matrix; where that matrix is near\n"
    "singular (a 180-degree twist, tiny weights) by a least squares that keeps the corrective\n"
    "smooth. Vertices FIXED leaves at their posed position get a zero delta. OUT receives CHAR\n"
    "with the corrective appended as a morph target of the skinned mesh, its pose in the mesh\n"
    "extras (sculptkit_corrective_poses).\n"
    "\n"
    "  --shape-weight NAME=W  morph weight of sculpt NAME at the pose instead of the file's\n"
    "                        (repeatable)\n"
    "  --static-tolerance E  a vertex within E x bounding-box diagonal of its posed position counts\n"
    "                        as unmoved (default 0: only identical positions)\n";

int run_corrective(Args& args) {
  const std::string mesh_path = args.required("--mesh");
  const PoseSpec spec = parse_pose_spec(args.required("--pose"));
  const std::string posed_path = args.required("--posed");
  const std::string name = args.required("--as");
  const std::string out_path = args.required("-o");
  const auto weights = read_shape_weights(args);
  CorrectiveOptions options;
  options.static_tolerance = args.number("--static-tolerance", 0);
  if (!(options.static_tolerance >= 0)) throw UsageError("--static-tolerance must be >= 0");
  args.finish();
  refuse_to_overwrite(out_path, {mesh_path, posed_path});

  Document doc = load_document(mesh_path);
  const Rig rig = read_rig(doc);
  const Pose pose = evaluate_pose_with_weights(doc, rig, spec, weights);
  const Document fixed = load_document(posed_path);
  check_same_connectivity(*doc.topology, mesh_path, *fixed.topology, posed_path);
  CorrectiveStats stats;
  const Positions sculpt = corrective_sculpt(doc, rig, pose, fixed.rest, options, &stats);
  add_corrective(doc, name, sculpt, rig, pose);
  save_and_warn(doc, out_path);
  print_corrective_report(name, spec, stats, bounding_box_diagonal(fixed.rest));
  std::printf("wrote %s\n", out_path.c_str());
  return 0;
}

}  // namespace sk::cli
