// make-sample: generates the bundled sample characters in assets/ (committed output).
#include <filesystem>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/shape_output.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "core/samples/procedural_arm.h"

namespace sk::cli {

const char* const kMakeSampleUsage =
    "usage: sculptkit-cli make-sample [--out-dir DIR] [--rings N] [--segments N]\n"
    "\n"
    "Writes two characters with the same connectivity (quad-dominant arm + shoulder):\n"
    "  DIR/sample_arm.glb         source: arm along +X with LBS sculpts elbow_bend_90,\n"
    "                             elbow_bend_135, shoulder_raise_60, elbow_bend_90_shoulder_45\n"
    "                             (linear blend skinning: they show the elbow/shoulder collapse)\n"
    "  DIR/sample_arm_target.glb  target: thicker, shorter arm lying along +Z, rest only\n"
    "Defaults: --out-dir assets --rings 200 --segments 64 (13,314 vertices).\n";

int run_make_sample(Args& args) {
  const std::string out_dir = args.value("--out-dir").value_or("assets");
  ArmParams params;
  params.rings = args.integer("--rings", params.rings);
  params.segments = args.integer("--segments", params.segments);
  args.finish();
  if (params.rings < 2 || params.segments < 3)
    throw UsageError("--rings must be ≥ 2 and --segments ≥ 3");
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw Error(out_dir, "cannot create folder: " + ec.message());

  const Document source = make_sample_document(params);
  const Document target = make_sample_target_document(params);

  const std::string source_path = out_dir + "/sample_arm.glb";
  const std::string target_path = out_dir + "/sample_arm_target.glb";
  save_and_warn(source, source_path);
  save_and_warn(target, target_path);
  std::cout << "wrote " << source_path << " (" << source.num_vertices() << " vertices, "
            << source.sculpts.size() << " sculpts) and " << target_path << '\n';
  return 0;
}

}  // namespace sk::cli
