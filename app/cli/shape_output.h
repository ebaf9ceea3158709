// What the document-editing subcommands share: choosing the shape to edit in a document,
// refusing to overwrite inputs, and writing the edited document back.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/common/args.h"
#include "core/io/io.h"
#include "core/mesh/document.h"
#include "core/mesh/selection.h"

namespace sk::cli {

// A copy of the base mesh of a document (sculpt −1) or of one of its sculpts.
struct ChosenShape {
  int sculpt = -1;
  Positions positions;
};

// The base mesh of `doc`, or its sculpt `sculpt_name`. Throws sk::Error(path, …) if there is none.
ChosenShape chosen_shape(const Document& doc, const std::optional<std::string>& sculpt_name,
                         const std::string& path);
// Puts an edited chosen shape back: the sculpt's shape, or the rest (the sculpts keep theirs).
void put_back(Document& doc, const ChosenShape& chosen);

// Usage lines of --parts, shared by the tools that take it (a literal, to join their usage text).
#define SK_CLI_PARTS_USAGE                                                                      \
  "  --parts LIST      the parts the tool may change: node names and mesh:NAME meshes,\n"     \
  "                    comma-separated, or all (default: the parts whose mesh carries the\n"  \
  "                    sculpt; every part for the base mesh). A bare name is a node's; a mesh\n" \
  "                    counts whole, since an edit of it reaches every instance. Only a mesh\n" \
  "                    listed here that lacks the sculpt gets it as a new target\n"

// The selection a tool applies: restricted to the parts whose mesh carries the edited sculpt (every
// part for the base mesh), or to the parts `parts_spec` names (parse_parts_spec). Prints on stdout
// how many selected vertices it left out and on which parts.
VertexWeights scoped_selection(const Document& doc, const std::optional<std::string>& sculpt_name,
                               const std::optional<std::string>& parts_spec, VertexWeights selection,
                               const std::string& path);

// Throws sk::Error(out_path, …) if out_path names one of the inputs.
void refuse_to_overwrite(const std::string& out_path, const std::vector<std::string>& inputs);

// Writes the document (save_document) and prints each of the write's warnings on stderr, one line
// naming the file.
void save_and_warn(const Document& doc, const std::string& path, const SaveOptions& options = {});

// `--layer OUT` (any editing command): takes it out of argv as `-o OUT` and makes later USD
// writes sparse override layers that sublayer the input (SaveOptions::usd_layer).
void take_layer_option(std::vector<std::string>& argv);

// .obj: writes only `shape`, in the document's own layout; .gltf/.glb: the whole document (whose
// chosen shape the caller has already replaced).
void write_edited_shape(const Document& doc, const Positions& shape, const std::string& out_path,
                        const SaveOptions& options = {});

// Save options of an edit through selection `spec` (`--instances split` read from args): when it
// is painted (not "all"), a glTF mesh shared by instances the edit moves differently is refused,
// or with split each such instance is written as its own mesh; "all" writes the first instance's.
SaveOptions painted_selection_options(Args& args, const std::string& spec);

}  // namespace sk::cli
