// sculptkit-cli pack: a rest OBJ and sculpt OBJs (the usual Maya/ZBrush sculpt set) as one glTF
// file with the sculpts as named morph targets.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/shape_output.h"
#include "core/io/io.h"
#include "core/io/usd_bridge.h"

namespace sk::cli {

const char* const kPackUsage =
    "usage:\n"
    "  sculptkit-cli pack --rest REST.obj --sculpt A.obj [--sculpt B.obj ...] -o OUT.glb|OUT.gltf|OUT.usd*\n"
    "\n"
    "Writes REST's mesh with one morph target per sculpt file, named after the file (A.obj → A),\n"
    "in the order given. Every sculpt must have REST's connectivity (same vertices and faces, as\n"
    "`transfer` checks). REST's UVs (split at seams), normals and usemtl groups (one primitive\n"
    "and material each) are kept; REST's vertices and polygons come back exactly when sculptkit\n"
    "reads OUT.\n";

int run_pack(Args& args) {
  const std::string rest_path = args.required("--rest");
  const std::vector<std::string> sculpt_paths = args.values("--sculpt");
  const std::string out_path = args.required("-o");
  args.finish();
  if (sculpt_paths.empty()) throw UsageError("give at least one --sculpt FILE");
  const std::string ext = lower_extension(out_path);
  if (ext != ".glb" && ext != ".gltf" && !is_usd_path(out_path))
    throw UsageError("-o must name a .glb, .gltf or USD (.usd/.usda/.usdc) file");
  std::vector<std::string> inputs = sculpt_paths;
  inputs.push_back(rest_path);
  refuse_to_overwrite(out_path, inputs);
  const Document doc = load_sculpt_set(rest_path, sculpt_paths);
  save_and_warn(doc, out_path);
  std::printf("packed %zu sculpts on %d vertices into %s\n", doc.sculpts.size(), doc.num_vertices(),
              out_path.c_str());
  return 0;
}

}  // namespace sk::cli
