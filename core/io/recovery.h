// Crash-recovery file for the app's autosave: everything needed to restore the user's work (the
// document's source path, polygons, rest shape, every sculpt, the selection and the active sculpt)
// in one compact binary file, written atomically so a crash mid-save leaves the previous one.
//
// Format (version 1, little-endian): the 8 bytes "SKRECOV\n", u32 version, then chunks, each a
// 4-character tag, a u64 payload size and the payload, in this order:
//   PATH  source path bytes              FRMT  u8 FileFormat
//   TOPO  u32 vertices, u32 faces, u32 size per face, u32 vertex indices
//   REST  f64 xyz per vertex
//   SCLP  (one per sculpt) u32 name length, name bytes, u32 k, k ascending u32 indices of the
//         vertices that differ from rest (bit for bit), f64 xyz of those vertices
//   SELW  u32 k, k ascending u32 indices of weights ≠ 0, f64 weights
//   ACTV  i32 active sculpt (−1 = rest)
//   PART  (one per part, optional: files without them hold no parts) u32 length + bytes of the
//         node name, of the mesh name, u32 first vertex, u32 vertex count, u8 flags (1 hidden,
//         2 locked), u32 sculpt count, each u32 length + bytes of a sculpt its mesh carries
//   END   u64 FNV-1a hash of every byte before this chunk
// Sparse sculpts keep the file small (a sculpt usually moves a region); values round-trip exactly.
#pragma once
#include <string>

#include "core/mesh/document.h"
#include "core/mesh/parts.h"
#include "core/mesh/selection.h"

namespace sk {

// The parts the app showed (a recovered document has no glTF scene to find them in) and which
// were hidden and locked; empty when not stored.
struct RecoveryParts {
  std::vector<Part> parts;
  std::vector<bool> hidden, locked;  // one per part
};

struct RecoveryState {
  // path, format, topology, rest and sculpts; the per-format writer state (OBJ side lines, glTF
  // scene) is not stored, so saving back to the source re-reads it from there.
  Document document;
  VertexWeights selection;  // one weight per vertex
  int active_sculpt = -1;   // index into document.sculpts, −1 = rest
  RecoveryParts parts;
};

// Inputs: destination, the document, its selection (one weight in [0, 1] per vertex, or empty
// for none), the active sculpt (−1 = rest), its parts (vertex ranges inside the mesh). Throws sk::Error naming `path` when the inputs are
// inconsistent (row counts, non-finite values, index out of range) or the file cannot be written;
// the previous file at `path` is then left as it was.
void write_recovery(const std::string& path, const Document& doc, const VertexWeights& selection,
                    int active_sculpt, const RecoveryParts& parts = {});

// Reads and validates a recovery file (every count is checked against the bytes present before
// anything is allocated). Throws sk::Error(path, ...) on a missing, truncated or corrupt file.
RecoveryState read_recovery(const std::string& path);

// The same encoding in memory (`where` names the data in errors).
std::string encode_recovery(const Document& doc, const VertexWeights& selection, int active_sculpt,
                            const std::string& where, const RecoveryParts& parts = {});
RecoveryState decode_recovery(const std::string& bytes, const std::string& where);

}  // namespace sk
