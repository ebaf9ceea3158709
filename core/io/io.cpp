#include "core/io/io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <malloc.h>

#include "core/base/atomic_file.h"
#include "core/base/error.h"
#include "core/io/gltf/gltf.h"
#include "core/io/obj.h"
#include "core/io/usd_bridge.h"

namespace sk {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

namespace {

FileFormat format_from_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return FileFormat::obj;
  if (ext == ".gltf") return FileFormat::gltf;
  if (ext == ".glb") return FileFormat::glb;
  if (is_usd_path(path)) return FileFormat::usd;
  throw Error(path, "unknown file type '" + ext + "' (expected .obj, .gltf, .glb or .usd*)");
}

void refuse_input_overwrite(const Document& doc, const std::string& path, bool allowed) {
  if (!allowed && !doc.path.empty() && same_file(doc.path, path))
    throw Error(path, "refusing to overwrite the input file (write to another path)");
}

void check_rows(const Document& doc, const Positions& positions, const std::string& path) {
  if (positions.rows() != doc.num_vertices())
    throw Error(path, "shape has " + std::to_string(positions.rows()) +
                          " vertices but the document has " + std::to_string(doc.num_vertices()));
}

std::string format_obj(const Document& doc, const Positions& positions) {
  if (doc.obj && static_cast<Eigen::Index>(doc.obj->coord_begin.size()) == positions.rows())
    return format_obj_shape(*doc.obj, positions);
  return format_plain_obj(*doc.topology, positions);
}

Document read_document(const std::string& path) {
  const FileFormat format = format_from_extension(path);
  if (format == FileFormat::obj) return read_obj(path);
  if (format == FileFormat::usd) return read_usd(path);
  return read_gltf(path);
}

}  // namespace

Document load_document(const std::string& path) {
  Document doc = read_document(path);
  // A reader frees transients several times the document's size (decoded accessors, welding
  // keys); glibc keeps freed heap resident, which would leave an app with a big rig holding
  // twice its memory.
  malloc_trim(0);
  return doc;
}

namespace {

// The positions of a sculpt file of `rest` (its connectivity checked against the rest's).
Positions sculpt_positions(const std::string& path, const Document& rest, const std::string& rest_path) {
  if (format_from_extension(path) == FileFormat::obj) return read_obj_shape(path, rest.topology, rest_path);
  const Document shape = load_document(path);
  check_same_connectivity(*shape.topology, path, *rest.topology, rest_path);
  return shape.rest;
}

}  // namespace

Document load_sculpt_set(const std::string& rest_path, const std::vector<std::string>& sculpt_paths) {
  Document doc = load_document(rest_path);
  for (const std::string& path : sculpt_paths) {
    Positions shape = sculpt_positions(path, doc, rest_path);
    const std::string name = std::filesystem::path(path).stem().string();
    if (doc.find_sculpt(name) >= 0)
      throw Error(path, "another sculpt file has the same name '" + name + "'");
    doc.add_sculpt(name, shape);
  }
  return doc;
}

std::vector<std::string> save_document(const Document& doc, const std::string& path, const SaveOptions& options) {
  const FileFormat format = format_from_extension(path);
  refuse_input_overwrite(doc, path, options.allow_overwrite_input);
  if (!doc.topology) throw Error(path, "document has no mesh");
  check_rows(doc, doc.rest, path);
  for (const Sculpt& sculpt : doc.sculpts)
    if (sculpt.shape.vertex_count() != doc.rest.rows())
      throw Error(path, "sculpt '" + sculpt.name + "' has " +
                            std::to_string(sculpt.shape.vertex_count()) + " vertices, the rest has " +
                            std::to_string(doc.rest.rows()));
  std::vector<std::string> warnings;
  if (format == FileFormat::obj) {
    write_file_atomic(path, format_obj(doc, doc.rest));
    return warnings;
  }
  if (format == FileFormat::usd) {
    write_usd(doc, path, options.usd_layer);
    return warnings;
  }
  const GltfFileBytes bytes = format_gltf(doc, format == FileFormat::glb, options, path, warnings);
  write_file_atomic(path, bytes.pieces());
  return warnings;
}

void write_obj_shape(const Document& doc, const Positions& positions, const std::string& path) {
  refuse_input_overwrite(doc, path, false);
  if (!doc.topology) throw Error(path, "document has no mesh");
  check_rows(doc, positions, path);
  write_file_atomic(path, format_obj(doc, positions));
}

}  // namespace sk
