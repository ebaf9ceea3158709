// The parts of a loaded document: a glTF document's mesh nodes, or one part for any other.
#pragma once
#include <vector>

#include "core/mesh/document.h"
#include "core/mesh/parts.h"

namespace sk {

// Inputs: a document. Output: its parts in scene order, each with the sculpts its mesh carries
// (had in the file, or moved by the sculpt). A document not read from glTF is one part named
// after its file's stem that carries every sculpt.
std::vector<Part> document_parts(const Document& doc);

}  // namespace sk
