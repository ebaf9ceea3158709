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

// Inputs: a document without its scene (restored from a recovery file), the parts recorded with
// it. Output: those parts, each carrying the sculpts recorded for it that the document still
// has and those that move a vertex of its mesh (of any instance), in document order.
std::vector<Part> recorded_parts(const Document& doc, const std::vector<Part>& recorded);

}  // namespace sk
