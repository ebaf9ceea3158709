// sculptkit-cli refit: move every sculpt of a character onto its edited neutral.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/shape_output.h"
#include "app/cli/tool_options.h"
#include "core/base/error.h"
#include "core/io/io.h"
#include "core/io/usd_bridge.h"
#include "core/tools/transfer/transfer.h"

namespace sk::cli {

const char* const kRefitUsage =
    "usage:\n"
    "  sculptkit-cli refit --document CHAR.gltf --new-rest EDITED.obj -o OUT.gltf\n"
    "                      [--method pixar|sp04] [--anchor-static]\n"
    "\n"
    "Refits every sculpt of CHAR onto the edited neutral EDITED (same connectivity): a Sculpt\n"
    "Transfer from CHAR's rest onto EDITED. OUT is CHAR with EDITED as its rest and the refitted\n"
    "sculpts, keeping CHAR's scene, names and layout. Vertices a sculpt leaves in place stay at\n"
    "the new rest. Files: CHAR and OUT .gltf/.glb, EDITED any mesh file.\n"
    "\n"
    "Transfer settings (see transfer --help):\n";

int run_refit(Args& args) {
  const std::string document_path = args.required("--document");
  const std::string new_rest_path = args.required("--new-rest");
  const std::string output = args.required("-o");
  TransferOptions options;
  options.method = choice_option(args, transfer_settings::method, parse_transfer_method);
  options.hold_static_vertices = setting_option(args, transfer_settings::hold_static_vertices) != 0;
  args.finish();
  const std::string ext = lower_extension(output);
  if (ext != ".gltf" && ext != ".glb" && !is_usd_path(output))
    throw UsageError("-o must name a .gltf, .glb or USD file");
  refuse_to_overwrite(output, {document_path, new_rest_path});

  Document doc = load_document(document_path);
  const Document edited = load_document(new_rest_path);
  check_same_connectivity(*edited.topology, new_rest_path, *doc.topology, document_path);
  if (doc.sculpts.empty()) throw Error(document_path, "has no sculpts (morph targets) to refit");
  const TransferTarget target = precompute_transfer_target(doc.topology, edited.rest, new_rest_path);
  const std::vector<Positions> shapes = sculpt_shapes(doc);
  std::vector<const Positions*> sculpts;
  for (const Positions& s : shapes) sculpts.push_back(&s);
  TransferResult result = transfer_sculpts(target, doc.rest, sculpts, options);
  doc.rest = edited.rest;
  for (size_t i = 0; i < doc.sculpts.size(); ++i) doc.set_sculpt_positions(static_cast<int>(i), result.sculpts[i]);
  save_and_warn(doc, output);
  std::printf("refitted %zu sculpts (%s) of %s onto %s\n", doc.sculpts.size(),
              transfer_method_name(options.method), document_path.c_str(), new_rest_path.c_str());
  std::printf("wrote %s\n", output.c_str());
  return 0;
}

}  // namespace sk::cli
