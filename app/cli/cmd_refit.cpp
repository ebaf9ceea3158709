// sculptkit-cli refit: move every sculpt of a character onto its edited neutral.
#include <cstdio>
#include <utility>

#include "app/cli/commands.h"
#include "app/cli/shape_output.h"
#include "app/cli/transfer_blocks.h"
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

namespace {

// Makes `new_rest` the rest of `doc` and transfers every sculpt onto it (`target`, its precompute),
// one solve block at a time (transfer_in_blocks), each result stored at once against the new rest.
void refit_sculpts(Document& doc, const Positions& new_rest, const TransferTarget& target,
                   const TransferOptions& options) {
  const Positions source_rest = std::exchange(doc.rest, new_rest);
  double seconds = 0;
  transfer_in_blocks(target, source_rest, static_cast<int>(doc.sculpts.size()), options,
                     [&](int s) { return doc.sculpts[s].shape.positions(source_rest); },
                     [&](int s, Positions refitted) { doc.set_sculpt_positions(s, refitted); }, seconds);
}

}  // namespace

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
  refit_sculpts(doc, edited.rest, precompute_transfer_target(doc.topology, edited.rest, new_rest_path), options);
  save_and_warn(doc, output);
  std::printf("refitted %zu sculpts (%s) of %s onto %s\n", doc.sculpts.size(),
              transfer_method_name(options.method), document_path.c_str(), new_rest_path.c_str());
  std::printf("wrote %s\n", output.c_str());
  return 0;
}

}  // namespace sk::cli
