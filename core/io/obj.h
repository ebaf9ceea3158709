// Wavefront OBJ reading and writing that keeps the file as it is: polygons exactly as written,
// vertex order kept, and every line except the `v` lines reproduced byte for byte on write.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/document.h"

namespace sk {

// What a writer needs to reproduce an OBJ file: its bytes and where each `v` line's coordinates
// sit in them.
struct ObjSource {
  std::string bytes;  // the whole input file
  // Vertex i's coordinates occupy bytes [coord_begin[i], coord_end[i]) (from the first digit of x
  // to the end of z); everything before and after, including `w`, colours and comments, is kept.
  std::vector<size_t> coord_begin, coord_end;
  Positions parsed;  // the positions as read, so unchanged vertices keep their original text

  // What a glTF writer keeps of the faces' side data, for the faces of `faces` (corners follow
  // its face_vertices()); a document whose connectivity changed since has none of it.
  TopologyPtr faces;
  std::vector<double> texcoords;                     // u v per `vt` line
  std::vector<double> normals;                       // x y z per `vn` line
  std::vector<int> corner_texcoord, corner_normal;   // per face corner: 0-based index, −1 if none
  std::vector<std::string> materials;                // `usemtl` names, first-use order
  std::vector<int> face_material;                    // per face: index into materials, −1 if none
};

// Inputs: OBJ text and the name used in messages (and to resolve mtllib). Output: document with
// format obj, the file's faces and vertex order, `obj` set. Throws sk::Error(path, "line N: ...")
// on malformed input; non-fatal problems go to Document::warnings. `same_as`: the topology the
// faces are expected to have (a sculpt file of that rest); when they do, the document shares it
// instead of building its own.
Document parse_obj(std::string bytes, const std::string& path, TopologyPtr same_as = nullptr);

// Reads the file at `path` and parses it.
Document read_obj(const std::string& path, TopologyPtr same_as = nullptr);

// Inputs: a shape OBJ and the rest it sculpts (its topology, and its name for messages). Output:
// the file's positions (rows = the rest's vertices), exactly as read_obj gives them. A file with
// the rest's faces and nothing the full reader would warn about is read positions-only; any other
// goes through read_obj and check_same_connectivity and throws what they throw.
Positions read_obj_shape(const std::string& path, const TopologyPtr& rest, const std::string& rest_name);

// Inputs: positions (rows = the source's vertex count). Output: the source's bytes with the `v`
// coordinates replaced; vertices equal to the parsed ones keep their original text. Numbers are
// printed in shortest round-trip form, so parsing the result gives `positions` exactly.
std::string format_obj_shape(const ObjSource& source, const Positions& positions);

// Plain OBJ (v + f lines, 1-based) of a topology and positions, for documents not read from OBJ.
std::string format_plain_obj(const Topology& topology, const Positions& positions);

}  // namespace sk
