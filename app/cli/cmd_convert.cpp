// sculptkit-cli convert IN OUT: a character between glTF/OBJ and USD, morph targets ↔ UsdSkel
// blend shapes, names and order kept.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/shape_output.h"
#include "core/io/io.h"
#include "core/io/usd_bridge.h"

namespace sk::cli {

const char* const kConvertUsage =
    "usage: sculptkit-cli convert IN OUT\n"
    "\n"
    "Writes the character IN (.gltf, .glb, .obj, .usd, .usda, .usdc, .usdz) as OUT, the format\n"
    "following OUT's extension. glTF → USD: one UsdGeomMesh per glTF node under a SkelRoot /Root,\n"
    "each morph target a UsdSkelBlendShape of the same name bound to the meshes it moves\n"
    "(skel:blendShapes, skel:blendShapeTargets), sparse pointIndices where that is smaller.\n"
    "USD → glTF: blend shapes become morph targets of the same name and order; inbetween shapes\n"
    "have no glTF equivalent and are dropped, one warning each. USD → USD writes the stage\n"
    "itself in OUT's format (.usda text, .usdc/.usd binary).\n";

int run_convert(Args& args) {
  const std::vector<std::string> files = args.positionals();
  args.finish();
  if (files.size() != 2) throw UsageError("expected IN and OUT");
  refuse_to_overwrite(files[1], {files[0]});
  const Document doc = load_document(files[0]);
  if (!is_usd_path(files[1]))
    for (const std::string& note : usd_notes(doc))
      std::fprintf(stderr, "sculptkit-cli: warning: %s: dropped (glTF has no inbetweens)\n", note.c_str());
  save_and_warn(doc, files[1]);
  std::printf("converted %d vertices and %zu sculpts into %s\n", doc.num_vertices(), doc.sculpts.size(),
              files[1].c_str());
  return 0;
}

}  // namespace sk::cli
