// What the document-editing subcommands share: choosing the shape to edit in a document,
// refusing to overwrite inputs, and writing the edited document back.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/common/args.h"
#include "core/io/io.h"
#include "core/mesh/document.h"

namespace sk::cli {

// The base mesh of `doc`, or its sculpt `sculpt_name`. Throws sk::Error(path, …) if there is none.
Positions& chosen_shape(Document& doc, const std::optional<std::string>& sculpt_name,
                        const std::string& path);

// Throws sk::Error(out_path, …) if out_path names one of the inputs.
void refuse_to_overwrite(const std::string& out_path, const std::vector<std::string>& inputs);

// Writes the document (save_document) and prints each of the write's warnings on stderr, one line
// naming the file.
void save_and_warn(const Document& doc, const std::string& path, const SaveOptions& options = {});

// .obj: writes only `shape`, in the document's own layout; .gltf/.glb: the whole document (whose
// chosen shape the caller has already replaced).
void write_edited_shape(const Document& doc, const Positions& shape, const std::string& out_path,
                        const SaveOptions& options = {});

// Save options of an edit through selection `spec` (`--instances split` read from args): when it
// is painted (not "all"), a glTF mesh shared by instances the edit moves differently is refused,
// or with split each such instance is written as its own mesh; "all" writes the first instance's.
SaveOptions painted_selection_options(Args& args, const std::string& spec);

}  // namespace sk::cli
