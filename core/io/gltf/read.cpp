#include "core/io/gltf/gltf.h"
#include "core/io/gltf/source.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/base/error.h"
#include "core/io/gltf/accessor.h"
#include "core/io/gltf/draco.h"
#include "core/io/gltf/json_keep.h"
#include "core/io/gltf/meshopt.h"
#include "core/io/gltf/quads.h"
#include "core/io/gltf/scene.h"
#include "core/io/gltf/weld.h"
#include "core/io/io.h"
#include "core/numerics/parallel.h"

namespace sk {
namespace {

namespace fs = std::filesystem;

// ---- file access: external files must stay inside the glTF file's folder ----

struct FolderGuard {
  fs::path folder;  // canonical
  std::string refused;
};

// tinygltf hands the callbacks paths it has already joined to the glTF file's folder as given, so a
// relative path is relative to the working directory, not to `folder`.
bool inside(const fs::path& folder, const fs::path& path) {
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  auto f = folder.begin(), c = resolved.begin();
  for (; f != folder.end(); ++f, ++c)
    if (c == resolved.end() || *f != *c) return false;
  return true;
}

// Files outside the folder are reported as missing and never read: a buffer there makes the load
// fail (reported as refused), an image there only stays unread (images are never decoded).
bool guarded_exists(const std::string& path, void* user) {
  auto* guard = static_cast<FolderGuard*>(user);
  if (!inside(guard->folder, path)) {
    guard->refused = path;
    return false;
  }
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::string unexpanded(const std::string& path, void*) { return path; }

bool guarded_read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                  void* user) {
  auto* guard = static_cast<FolderGuard*>(user);
  if (!inside(guard->folder, path)) {
    guard->refused = path;
    if (err) *err += "refused '" + path + "' outside the file's folder\n";
    return false;
  }
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || size > (uintmax_t{1} << 31)) {
    if (err) *err += "cannot read '" + path + "'\n";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  out->resize(size);
  in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
  return static_cast<bool>(in);
}

bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing through tinygltf is disabled\n";
  return false;
}

std::string base64(const unsigned char* data, size_t size) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (size_t i = 0; i < size; i += 3) {
    const size_t n = std::min<size_t>(3, size - i);
    uint32_t chunk = uint32_t{data[i]} << 16;
    if (n > 1) chunk |= uint32_t{data[i + 1]} << 8;
    if (n > 2) chunk |= data[i + 2];
    out += alphabet[(chunk >> 18) & 63];
    out += alphabet[(chunk >> 12) & 63];
    out += n > 1 ? alphabet[(chunk >> 6) & 63] : '=';
    out += n > 2 ? alphabet[chunk & 63] : '=';
  }
  return out;
}

// Images are not decoded: an embedded (data URI) image is kept as a data URI, external ones
// keep their URI, images in buffer views keep the view.
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (image->uri.empty() && image->bufferView < 0 && bytes && size > 0) {
    std::string mime = image->mimeType;
    if (mime.empty()) mime = size > 3 && bytes[0] == 0x89 && bytes[1] == 'P' ? "image/png" : "image/jpeg";
    image->uri = "data:" + mime + ";base64," + base64(bytes, static_cast<size_t>(size));
  }
  return true;
}

std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

bool model_is_binary(const std::string& path) { return lower_extension(path) == ".glb"; }

// Deepest bracket nesting of JSON text (outside strings). tinygltf converts JSON to its Value
// type recursively, so very deep nesting would overflow the stack before any check of ours runs.
int json_nesting_depth(std::string_view json) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char c : json) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

// Required extensions whose data sculptkit reads, or keeps as it is without reading it.
bool readable_extension(const std::string& name) {
  return name == "KHR_mesh_quantization" || name == kDracoExtension || name == kMeshoptExtension ||
         name == "KHR_texture_transform" || name == "KHR_texture_basisu" ||
         name == "EXT_texture_webp" || name == "KHR_lights_punctual" || name == "FB_ngon_encoding" ||
         name.rfind("KHR_materials_", 0) == 0;
}

// Refuses a file that requires an extension sculptkit cannot read, naming it.
void check_required_extensions(const std::string& path, const std::string& json_text) {
  const auto json = nlohmann::json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (!json.is_object() || !json.contains("extensionsRequired") || !json["extensionsRequired"].is_array()) return;
  for (const auto& name : json["extensionsRequired"])
    if (name.is_string() && !readable_extension(name.get<std::string>()))
      throw Error(path, "requires the glTF extension " + name.get<std::string>() + ", which sculptkit cannot read");
}

// The file's bytes, memory-mapped read-only (POSIX), so that the checks and tinygltf read one
// copy of them, the page cache's.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
    struct stat status {};
    void* data = nullptr;
    if (::fstat(fd, &status) == 0 && status.st_size > 0)
      data = ::mmap(nullptr, static_cast<size_t>(status.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    const int error = errno;
    ::close(fd);
    if (data == MAP_FAILED) throw Error(path, std::string("cannot read: ") + std::strerror(error));
    if (data) bytes_ = std::string_view(static_cast<const char*>(data), static_cast<size_t>(status.st_size));
  }
  ~MappedFile() {
    if (!bytes_.empty()) ::munmap(const_cast<char*>(bytes_.data()), bytes_.size());
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view bytes() const { return bytes_; }  // empty for an empty file

 private:
  std::string_view bytes_;
};

// Refuses inputs tinygltf cannot parse safely (empty files, JSON nested too deeply) and files
// requiring an extension sculptkit cannot read. Inputs: the file's bytes. Output: its JSON.
std::string checked_json(std::string_view bytes, const std::string& path) {
  if (bytes.empty()) throw Error(path, "file is empty");
  const std::string json(split_gltf(bytes, path).json);
  constexpr int kMaxDepth = 256;
  if (json_nesting_depth(json) > kMaxDepth)
    throw Error(path, "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
  check_required_extensions(path, json);
  return json;
}

// tinygltf refuses index accessors without a buffer view, as Draco primitives have them: each such
// accessor pointed at its primitive's compressed stream (decode_draco fills it in after loading);
// true when one was.
bool point_draco_indices_at_streams(nlohmann::json& json) {
  if (!json.contains("meshes") || !json["meshes"].is_array() || !json.contains("accessors") ||
      !json["accessors"].is_array())
    return false;
  // The member `key` of `j` when both are what they should be, else null.
  const auto member = [](const nlohmann::json& j, const char* key) {
    return j.is_object() && j.contains(key) ? j[key] : nlohmann::json();
  };
  bool patched = false;
  for (const auto& mesh : json["meshes"])
    for (const auto& prim : member(mesh, "primitives")) {
      const auto draco = member(member(prim, "extensions"), kDracoExtension);
      const auto indices = member(prim, "indices");
      if (!draco.is_object() || !draco.contains("bufferView") || !indices.is_number_unsigned() ||
          indices.get<size_t>() >= json["accessors"].size())
        continue;
      auto& accessor = json["accessors"][indices.get<size_t>()];
      if (!accessor.is_object() || accessor.contains("bufferView")) continue;
      accessor["bufferView"] = draco["bufferView"];
      patched = true;
    }
  return patched;
}

// True for GLB bytes laid out as the spec asks: the header's total length is the file's, a JSON
// chunk and then a binary chunk, each padded to 4 bytes and within the file. Only such a file's
// binary chunk is stood in for, so that tinygltf still judges every other header itself.
bool plain_glb_layout(std::string_view bytes) {
  const auto u32 = [&](size_t at) {
    uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return uint64_t{v};
  };
  if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0 || u32(8) != bytes.size()) return false;
  const uint64_t json_end = 20 + u32(12);
  if (u32(12) == 0 || u32(12) % 4 != 0 || u32(16) != 0x4E4F534Au || json_end + 12 > bytes.size()) return false;
  const uint64_t binary_length = u32(json_end);
  return binary_length >= 4 && binary_length % 4 == 0 && json_end + 8 + binary_length == bytes.size() &&
         u32(json_end + 4) == 0x004E4942u;
}

// What the parse is given in place of a .glb's binary chunk (see stand_in_binary_chunk).
constexpr std::string_view kStandInChunk("\0\0\0\0", 4);

// The byte length of a .glb's first buffer when the parse can be given a stand-in for the binary
// chunk (`json` then declares the stand-in's length), else 0. tinygltf zero-fills the buffer and
// copies the chunk into it, faulting every page in twice over; put_binary_chunk copies it once.
// That is only safe when nothing the parse reads lies in the chunk: the first buffer is the only
// one without a URI, and no image lies in a buffer view.
size_t stand_in_binary_chunk(nlohmann::json& json, size_t binary_size) {
  if (binary_size == 0 || !json.contains("buffers") || !json["buffers"].is_array() || json["buffers"].empty())
    return 0;
  const auto& buffers = json["buffers"];
  const auto embedded = [](const nlohmann::json& buffer) { return buffer.is_object() && !buffer.contains("uri"); };
  if (!embedded(buffers[0]) || std::any_of(buffers.begin() + 1, buffers.end(), embedded)) return 0;
  const auto length = buffers[0].value("byteLength", nlohmann::json());
  if (!length.is_number_unsigned() || length.get<size_t>() == 0 || length.get<size_t>() > binary_size) return 0;
  if (json.contains("images") && json["images"].is_array())
    for (const auto& image : json["images"])
      if (image.is_object() && image.contains("bufferView")) return 0;
  json["buffers"][0]["byteLength"] = kStandInChunk.size();
  return length.get<size_t>();
}

// Fills a buffer with `bytes` in one copy, on transparent huge pages where the system offers them
// (one page fault per 2 MiB instead of per 4 KiB).
void put_binary_chunk(std::vector<unsigned char>& data, std::string_view bytes) {
  data = std::vector<unsigned char>();
  data.reserve(bytes.size());  // allocated, not yet touched
#ifdef MADV_HUGEPAGE
  constexpr uintptr_t kHugePage = uintptr_t{2} << 20;
  const uintptr_t first = (reinterpret_cast<uintptr_t>(data.data()) + kHugePage - 1) / kHugePage * kHugePage;
  const uintptr_t last = (reinterpret_cast<uintptr_t>(data.data()) + bytes.size()) / kHugePage * kHugePage;
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // advice only
#endif
  data.assign(bytes.begin(), bytes.end());
}

// The JSON as tinygltf can load it: compressed data made loadable (Draco index accessors, meshopt
// fallback buffers) and a .glb's binary chunk stood in for (stand_in_binary_chunk, its length in
// `deferred`); empty when it needs no change.
std::string loadable_json(const std::string& json_text, size_t binary_size, size_t& deferred) {
  auto json = nlohmann::json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (!json.is_object()) return {};
  const bool draco = point_draco_indices_at_streams(json);
  const bool meshopt = stand_in_fallback_buffers(json);
  deferred = stand_in_binary_chunk(json, binary_size);
  return draco || meshopt || deferred ? json.dump() : std::string();
}

// Inputs: path. Outputs: the parsed model, the file's JSON (`json`), tinygltf's warnings.
tinygltf::Model read_model(const std::string& path, std::string& json, std::vector<std::string>& warnings) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(path, "cannot open file");
  const MappedFile file(path);
  json = checked_json(file.bytes(), path);
  FolderGuard guard{fs::weakly_canonical(fs::absolute(path).parent_path(), ec), {}};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({guarded_exists, unexpanded, guarded_read, refuse_write, &guard});
  loader.SetImageLoader(keep_image_bytes, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  const bool binary = model_is_binary(path);
  const std::string_view binary_chunk = binary ? split_gltf(file.bytes(), path).binary : std::string_view();
  size_t deferred = 0;
  const std::string patched = loadable_json(json, plain_glb_layout(file.bytes()) ? binary_chunk.size() : 0, deferred);
  // The patched JSON (with the file's binary chunk or its stand-in) when there is one, else the
  // file as it is; the folder as tinygltf's own file loaders would take it.
  const std::string joined = binary && !patched.empty() ? join_glb(patched, deferred ? kStandInChunk : binary_chunk) : "";
  const std::string_view bytes = patched.empty() ? file.bytes() : binary ? std::string_view(joined) : std::string_view(patched);
  const std::string folder = patched.empty() ? fs::path(path).parent_path().string() : fs::absolute(path).parent_path().string();
  try {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, static_cast<unsigned>(bytes.size()), folder)
                : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), folder);
  } catch (const std::exception& e) {  // tinygltf's own bounds checks throw std::out_of_range
    throw Error(path, std::string("not a valid glTF file (") + e.what() + ")");
  }
  if (!ok && !guard.refused.empty())
    throw Error(path, "refers to '" + guard.refused + "' outside the file's folder");
  if (!ok) throw Error(path, err.empty() ? "not a valid glTF file" : first_line(err));
  if (deferred) put_binary_chunk(model.buffers[0].data, binary_chunk.substr(0, deferred));
  if (!guard.refused.empty())
    warnings.push_back("did not read '" + guard.refused + "' (outside the file's folder)");
  for (std::stringstream lines(warn); std::getline(lines, warn);)
    if (!warn.empty()) warnings.push_back(warn);
  return model;
}

// ---- which meshes, which names ----

// Blender's order: extras.targetNames[i], else the first primitive's target POSITION accessor
// name, else "target_<i>"; made unique within the mesh.
std::vector<std::string> target_names(const tinygltf::Model& model, const tinygltf::Mesh& mesh,
                                      size_t count, std::vector<std::string>& warnings) {
  std::vector<std::string> names(count);
  if (mesh.extras.Has("targetNames")) {  // Has() is false for non-object extras
    const tinygltf::Value& listed = mesh.extras.Get("targetNames");
    if (!listed.IsArray() || listed.ArrayLen() != count)
      warnings.push_back("mesh '" + mesh.name + "': extras.targetNames does not list one name per target");
    for (size_t i = 0; listed.IsArray() && i < std::min(count, listed.ArrayLen()); ++i)
      if (listed.Get(static_cast<int>(i)).IsString()) names[i] = listed.Get(static_cast<int>(i)).Get<std::string>();
  }
  std::set<std::string> used;
  for (size_t i = 0; i < count; ++i) {
    if (names[i].empty() && !mesh.primitives.empty() && i < mesh.primitives[0].targets.size()) {
      auto it = mesh.primitives[0].targets[i].find("POSITION");
      if (it != mesh.primitives[0].targets[i].end() && it->second >= 0 &&
          it->second < static_cast<int>(model.accessors.size()))
        names[i] = model.accessors[it->second].name;
    }
    if (names[i].empty()) names[i] = "target_" + std::to_string(i);
    std::string unique = names[i];
    for (int k = 2; used.count(unique); ++k) unique = names[i] + "_" + std::to_string(k);
    names[i] = unique;
    used.insert(unique);
  }
  return names;
}

// ---- primitives ----

// glTF requires float POSITION (and target POSITION) unless KHR_mesh_quantization is used.
void check_position_type(const tinygltf::Model& model, int accessor, const std::string& path,
                         const std::string& what) {
  const bool quantized = std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(),
                                   "KHR_mesh_quantization") != model.extensionsUsed.end();
  if (!quantized && model.accessors[accessor].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw Error(path, what + " is not float (componentType " +
                          std::to_string(model.accessors[accessor].componentType) +
                          ") and the file does not use KHR_mesh_quantization");
}

Positions as_positions(const AccessorValues& values, const std::string& path, const std::string& what) {
  if (values.components != 3) throw Error(path, what + " is not VEC3");
  Positions p(values.count, 3);
  std::copy(values.values.begin(), values.values.end(), p.data());
  return p;
}

std::vector<Triangle> primitive_triangles(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                                          int vertex_count, const std::string& path,
                                          const std::string& what) {
  std::vector<uint32_t> idx;
  if (prim.indices >= 0) {
    idx = read_indices(model, prim.indices, vertex_count, path);
  } else {
    idx.resize(static_cast<size_t>(vertex_count));
    for (int i = 0; i < vertex_count; ++i) idx[i] = static_cast<uint32_t>(i);
  }
  std::vector<Triangle> tris;
  const size_t n = idx.size();
  auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
    tris.push_back({static_cast<int>(a), static_cast<int>(b), static_cast<int>(c)});
  };
  if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
    if (n % 3 != 0) throw Error(path, what + "index count " + std::to_string(n) + " is not a multiple of 3");
    for (size_t i = 0; i + 2 < n; i += 3) add(idx[i], idx[i + 1], idx[i + 2]);
  } else if (prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (size_t i = 0; i + 2 < n; ++i)
      i % 2 ? add(idx[i + 1], idx[i], idx[i + 2]) : add(idx[i], idx[i + 1], idx[i + 2]);
  } else {
    for (size_t i = 1; i + 1 < n; ++i) add(idx[0], idx[i], idx[i + 1]);
  }
  return tris;
}

bool uses_ngon_encoding(const tinygltf::Model& model, const tinygltf::Primitive& prim) {
  return prim.extensions.count("FB_ngon_encoding") ||
         std::count(model.extensionsUsed.begin(), model.extensionsUsed.end(), "FB_ngon_encoding");
}

// Our own writer lists the faces whose fan had to start at their second vertex.
void undo_fan_rotations(const tinygltf::Mesh& mesh, std::vector<std::vector<int>>& polygons) {
  const tinygltf::Value& rotated = mesh.extras.Get(kRotatedFacesKey);
  if (!rotated.IsArray()) return;
  for (size_t k = 0; k < rotated.ArrayLen(); ++k) {
    const tinygltf::Value& f = rotated.Get(static_cast<int>(k));
    if (!f.IsInt() || f.Get<int>() < 0 || f.Get<int>() >= static_cast<int>(polygons.size())) continue;
    auto& polygon = polygons[f.Get<int>()];
    std::rotate(polygon.begin(), polygon.end() - 1, polygon.end());
  }
}

// Our own writer lists, per written face, its document face when material groups reordered them.
void restore_face_order(const tinygltf::Mesh& mesh, std::vector<std::vector<int>>& polygons) {
  const tinygltf::Value& order = mesh.extras.Get(kFaceOrderKey);
  if (!order.IsArray() || order.ArrayLen() != polygons.size()) return;
  std::vector<std::vector<int>> placed(polygons.size());
  for (size_t k = 0; k < polygons.size(); ++k) {
    const tinygltf::Value& f = order.Get(static_cast<int>(k));
    if (!f.IsInt() || f.Get<int>() < 0 || f.Get<int>() >= static_cast<int>(polygons.size()) ||
        !placed[f.Get<int>()].empty())
      return;
    placed[f.Get<int>()] = polygons[k];
  }
  polygons = std::move(placed);
}

// A primitive's morph target deltas, validated: the accessor's float rows, or none (all zero) when
// the target leaves positions alone.
class TargetDeltas {
 public:
  TargetDeltas() = default;
  explicit TargetDeltas(FloatElements rows) : rows_(std::move(rows)) {}
  // Row i's delta (zero for a target without POSITION, which has no rows).
  Eigen::Vector3f row(int i) const {
    Eigen::Vector3f d = Eigen::Vector3f::Zero();
    if (rows_.count() > 0) rows_.get(i, d.data());
    return d;
  }

 private:
  FloatElements rows_;
};

struct ReadPrimitive {
  GltfPrimitiveLayout layout;
  std::vector<Triangle> triangles;  // file vertex indices
  std::vector<TargetDeltas> deltas;  // per mesh target; read in place, a decoded one freed once placed
  std::vector<double> document_vertex;  // kDocumentVertexAttribute per file vertex, when present
  bool ngon = false;
};

// The triangle primitives of one mesh, validated and read.
struct MeshPrimitives {
  std::vector<ReadPrimitive> prims;
  size_t target_count = 0;
  int skipped = 0;  // point and line primitives
};

// Runs body(k) for every k in [0, count), spread over the cores (parallel_for). Of the errors
// thrown, the one of the smallest k is rethrown here, the one a serial loop would have thrown.
template <class Body>
void for_each_index(int count, const Body& body) {
  std::vector<std::exception_ptr> errors(static_cast<size_t>(count));
  parallel_for(count, 0, 1, [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      try {
        body(k);
      } catch (...) {
        errors[k] = std::current_exception();
        return;
      }
    }
  });
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
}

// Target k's POSITION deltas of a primitive with `count` vertices.
TargetDeltas target_deltas(const tinygltf::Model& model, const tinygltf::Primitive& prim, int k, Eigen::Index count,
                           const std::string& path, const std::string& what) {
  auto t = prim.targets[k].find("POSITION");
  if (t == prim.targets[k].end()) return TargetDeltas();
  FloatElements rows = read_float_accessor(model, t->second, path);
  if (rows.components() != 3) throw Error(path, what + "target POSITION is not VEC3");
  check_position_type(model, t->second, path, what + "target POSITION");
  if (rows.count() != count)
    throw Error(path, what + "a morph target has " + std::to_string(rows.count()) + " vertices, POSITION has " +
                          std::to_string(count));
  return TargetDeltas(std::move(rows));
}

ReadPrimitive read_primitive(const tinygltf::Model& model, int m, int p, const std::string& path) {
  const tinygltf::Primitive& prim = model.meshes[m].primitives[p];
  const std::string what = "mesh " + std::to_string(m) + " primitive " + std::to_string(p) + ": ";
  if (prim.mode < TINYGLTF_MODE_TRIANGLES || prim.mode > TINYGLTF_MODE_TRIANGLE_FAN)
    throw Error(path, what + "invalid mode " + std::to_string(prim.mode));
  auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) throw Error(path, what + "has no POSITION attribute");
  ReadPrimitive read;
  read.layout.mesh = m;
  read.layout.primitive = p;
  read.layout.file_positions =
      as_positions(read_accessor(model, position->second, path), path, what + "POSITION");
  check_position_type(model, position->second, path, what + "POSITION");
  const Eigen::Index count = read.layout.file_positions.rows();
  read.deltas.resize(prim.targets.size());
  for_each_index(static_cast<int>(prim.targets.size()),
                 [&](int k) { read.deltas[k] = target_deltas(model, prim, k, count, path, what); });
  if (auto id = prim.attributes.find(kDocumentVertexAttribute); id != prim.attributes.end()) {
    AccessorValues values = read_accessor(model, id->second, path);
    if (values.components == 1 && values.count == count) read.document_vertex = std::move(values.values);
  }
  read.triangles = primitive_triangles(model, prim, static_cast<int>(count), path, what);
  read.ngon = uses_ngon_encoding(model, prim);
  return read;
}

MeshPrimitives read_mesh(const tinygltf::Model& model, int m, const std::string& path) {
  MeshPrimitives out;
  const auto& primitives = model.meshes[m].primitives;
  for (size_t p = 0; p < primitives.size(); ++p) {
    if (primitives[p].mode >= TINYGLTF_MODE_POINTS && primitives[p].mode < TINYGLTF_MODE_TRIANGLES) {
      ++out.skipped;
      continue;
    }
    ReadPrimitive read = read_primitive(model, m, static_cast<int>(p), path);
    if (out.prims.empty()) out.target_count = read.deltas.size();
    if (read.deltas.size() != out.target_count)
      throw Error(path, "mesh " + std::to_string(m) + " primitive " + std::to_string(p) + ": has " +
                            std::to_string(read.deltas.size()) + " morph targets, its first primitive " +
                            std::to_string(out.target_count));
    out.prims.push_back(std::move(read));
  }
  return out;
}

bool has_document_vertices(const MeshPrimitives& mesh) {
  return std::all_of(mesh.prims.begin(), mesh.prims.end(),
                     [](const ReadPrimitive& p) { return !p.document_vertex.empty(); });
}

// Our own split layout welds back into the document's vertices in the document's order: the
// welded vertices are renumbered by their kDocumentVertexAttribute when those number them 0…n−1.
void number_by_document_vertex(WeldMap& weld, const MeshPrimitives& mesh) {
  std::vector<int> id_of(static_cast<size_t>(weld.num_welded), -1);
  size_t base = 0;
  for (const ReadPrimitive& read : mesh.prims) {
    for (size_t i = 0; i < read.document_vertex.size(); ++i)
      if (const int w = weld.welded[base + i]; w >= 0) {
        const double id = read.document_vertex[i];
        if (id < 0 || id >= weld.num_welded || id != std::floor(id)) return;
        id_of[w] = static_cast<int>(id);
      }
    base += read.document_vertex.size();
  }
  std::vector<char> taken(id_of.size(), 0);
  for (int id : id_of) {
    if (id < 0 || taken[id]) return;
    taken[id] = 1;
  }
  for (int& w : weld.welded)
    if (w >= 0) w = id_of[w];
}

// The weld on positions split where any morph target moves the welded copies differently, one
// target at a time (the primitives' rows concatenated in the weld's order).
void split_welds_by_target_deltas(WeldMap& weld, const MeshPrimitives& mesh) {
  const auto used = std::count_if(weld.welded.begin(), weld.welded.end(), [](int w) { return w >= 0; });
  if (used == weld.num_welded) return;  // nothing welded on positions, nothing to split
  std::vector<float> rows;
  for (size_t t = 0; t < mesh.target_count; ++t) {
    rows.clear();
    for (const ReadPrimitive& read : mesh.prims)
      for (int i = 0; i < read.layout.file_positions.rows(); ++i) {
        const Eigen::Vector3f d = read.deltas[t].row(i);
        rows.insert(rows.end(), d.data(), d.data() + 3);
      }
    split_welds_by_rows(weld, rows);
  }
}

// Welds a mesh's vertices on position + every target delta, except where that would make the
// mesh non-manifold (coincident vertices of separate parts). A mesh marked as being in document
// layout (our own fresh scenes) keeps every vertex, used or not, and welds only the copies its
// kDocumentVertexAttribute names as one document vertex (UV seams, hard normals).
WeldMap weld_mesh(const MeshPrimitives& mesh, bool document_layout, int& file_vertex_count,
                  int& undone_welds) {
  const bool by_document_vertex = document_layout && has_document_vertices(mesh);
  const int key_size = 3 + (document_layout ? 1 : 0);
  size_t total = 0;
  for (const ReadPrimitive& read : mesh.prims) total += static_cast<size_t>(read.layout.file_positions.rows());
  std::vector<double> keys(total * static_cast<size_t>(key_size));
  std::vector<char> use;
  use.reserve(total);
  for (const ReadPrimitive& read : mesh.prims) {
    const auto& x = read.layout.file_positions;
    std::vector<char> used(static_cast<size_t>(x.rows()), document_layout ? 1 : 0);
    for (const Triangle& t : read.triangles)
      for (int v : t) used[v] = 1;
    const size_t base = use.size();
    const auto key = [&](Eigen::Index i) { return keys.data() + (base + static_cast<size_t>(i)) * key_size; };
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      for (int c = 0; c < 3; ++c) key(i)[c] = x(i, c);
      if (document_layout)
        key(i)[key_size - 1] = by_document_vertex ? read.document_vertex[static_cast<size_t>(i)]
                                                  : static_cast<double>(base + static_cast<size_t>(i));
    }
    use.insert(use.end(), used.begin(), used.end());
    file_vertex_count += static_cast<int>(std::count(used.begin(), used.end(), 1));
  }
  WeldMap weld = weld_equal_keys(keys, key_size, use);
  split_welds_by_target_deltas(weld, mesh);
  if (by_document_vertex) {
    number_by_document_vertex(weld, mesh);
    return weld;
  }
  std::vector<Triangle> triangles;  // over the concatenated input vertices
  int base = 0;
  for (const ReadPrimitive& read : mesh.prims) {
    for (const Triangle& t : read.triangles) triangles.push_back({base + t[0], base + t[1], base + t[2]});
    base += static_cast<int>(read.layout.file_positions.rows());
  }
  undone_welds += undo_nonmanifold_welds(weld, triangles);
  return weld;
}

// One mesh read once and welded in its own space; every instance of it copies this.
struct LocalMesh {
  MeshPrimitives read;                     // layouts, triangles and the targets' deltas per file vertex
  WeldMap weld;                            // over the primitives' vertices, concatenated
  Positions rest;                          // per welded vertex, mesh space
  std::vector<std::vector<int>> polygons;  // over welded vertices
  std::vector<std::string> target_names;
};

struct ReadCounts {
  int file_vertices = 0, undone_welds = 0, degenerate = 0, skipped_primitives = 0;

  ReadCounts& operator+=(const ReadCounts& other) {
    file_vertices += other.file_vertices;
    undone_welds += other.undone_welds;
    degenerate += other.degenerate;
    skipped_primitives += other.skipped_primitives;
    return *this;
  }
};

// Polygons of one primitive over welded vertices: triangles whose corners weld together dropped,
// FB_ngon fans decoded or consecutive flat triangles paired into quads (in mesh space).
void add_primitive_faces(LocalMesh& local, const ReadPrimitive& prim, const std::vector<int>& map,
                         ReadCounts& counts) {
  std::vector<Triangle> welded;
  for (const Triangle& t : prim.triangles) {
    const Triangle w{map[t[0]], map[t[1]], map[t[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) {
      ++counts.degenerate;
      continue;
    }
    welded.push_back(w);
  }
  auto polygons = prim.ngon ? decode_ngon_fans(welded) : pair_consecutive_triangles(welded, local.rest);
  local.polygons.insert(local.polygons.end(), std::make_move_iterator(polygons.begin()),
                        std::make_move_iterator(polygons.end()));
}

// Inputs: weld map, the first file vertex of a primitive in it, the primitive's rows (file
// vertices × 3). Output: `to` (welded vertices × 3) holds each welded file vertex's row.
template <class From, class To>
void gather_rows(const std::vector<int>& welded, size_t base, const From& from, To& to) {
  for (Eigen::Index i = 0; i < from.rows(); ++i)
    if (const int w = welded[base + static_cast<size_t>(i)]; w >= 0) to.row(w) = from.row(i);
}

// The welded rest of a mesh.
void gather_welded_rest(LocalMesh& local) {
  local.rest = Positions::Zero(local.weld.num_welded, 3);
  size_t base = 0;
  for (const ReadPrimitive& prim : local.read.prims) {
    gather_rows(local.weld.welded, base, prim.layout.file_positions, local.rest);
    base += static_cast<size_t>(prim.layout.file_positions.rows());
  }
}

LocalMesh read_local_mesh(const tinygltf::Model& model, int m, const std::string& path,
                          std::vector<std::string>& warnings, ReadCounts& counts) {
  LocalMesh local;
  const tinygltf::Mesh& mesh = model.meshes[m];
  local.read = read_mesh(model, m, path);
  counts.skipped_primitives += local.read.skipped;
  if (local.read.prims.empty()) return local;
  local.target_names = target_names(model, mesh, local.read.target_count, warnings);
  const bool document_layout = mesh.extras.IsObject() && mesh.extras.Has(kDocumentLayoutKey);
  local.weld = weld_mesh(local.read, document_layout, counts.file_vertices, counts.undone_welds);
  gather_welded_rest(local);
  size_t base = 0;
  for (const ReadPrimitive& prim : local.read.prims) {
    const auto first = local.weld.welded.begin() + static_cast<std::ptrdiff_t>(base);
    add_primitive_faces(local, prim, std::vector<int>(first, first + prim.layout.file_positions.rows()), counts);
    base += static_cast<size_t>(prim.layout.file_positions.rows());
  }
  if (document_layout) {
    undo_fan_rotations(mesh, local.polygons);
    restore_face_order(mesh, local.polygons);
  }
  return local;
}

// Each mesh an instance shows, read once whatever its instance count, the meshes in parallel.
// Warnings and errors come in the order of the meshes' first instances, as a serial read gives them.
std::map<int, LocalMesh> read_meshes(const tinygltf::Model& model, const std::vector<MeshInstance>& instances,
                                     const std::string& path, std::vector<std::string>& warnings, ReadCounts& counts) {
  std::vector<int> order;
  for (const MeshInstance& instance : instances)
    if (std::find(order.begin(), order.end(), instance.mesh) == order.end()) order.push_back(instance.mesh);
  std::vector<LocalMesh> read(order.size());
  std::vector<std::vector<std::string>> mesh_warnings(order.size());
  std::vector<ReadCounts> mesh_counts(order.size());
  for_each_index(static_cast<int>(order.size()), [&](int k) {
    read[k] = read_local_mesh(model, order[k], path, mesh_warnings[k], mesh_counts[k]);
  });
  std::map<int, LocalMesh> meshes;
  for (size_t k = 0; k < order.size(); ++k) {
    meshes.emplace(order[k], std::move(read[k]));
    warnings.insert(warnings.end(), mesh_warnings[k].begin(), mesh_warnings[k].end());
    counts += mesh_counts[k];
  }
  return meshes;
}

// One mesh instance placed in the document: its mesh as read and welded, its first document
// vertex, and per document sculpt the mesh's target (−1: none).
struct Placement {
  const MeshInstance* instance = nullptr;
  LocalMesh* local = nullptr;
  int first_vertex = 0;
  std::vector<int> target_of_sculpt;
};

// Document sculpt names in order (same name → same sculpt across meshes) and each instance's
// placement. Output: the document's vertex count.
int place_instances(std::vector<Placement>& placements, std::vector<std::string>& sculpt_names) {
  int vertices = 0;
  std::vector<std::vector<int>> sculpt_of_target(placements.size());
  for (size_t k = 0; k < placements.size(); ++k) {
    placements[k].first_vertex = vertices;
    vertices += static_cast<int>(placements[k].local->rest.rows());
    for (const std::string& name : placements[k].local->target_names) {
      auto it = std::find(sculpt_names.begin(), sculpt_names.end(), name);
      if (it == sculpt_names.end()) it = sculpt_names.insert(sculpt_names.end(), name);
      sculpt_of_target[k].push_back(static_cast<int>(it - sculpt_names.begin()));
    }
  }
  for (size_t k = 0; k < placements.size(); ++k) {
    placements[k].target_of_sculpt.assign(sculpt_names.size(), -1);
    for (size_t t = 0; t < sculpt_of_target[k].size(); ++t)
      placements[k].target_of_sculpt[sculpt_of_target[k][t]] = static_cast<int>(t);
  }
  return vertices;
}

// Writes one instance's rest rows into the document, by its world matrix.
void place_rest_rows(Document& doc, const Placement& p) {
  const Eigen::Matrix3d linear = p.instance->world.topLeftCorner<3, 3>();
  const Eigen::Vector3d shift = p.instance->world.topRightCorner<3, 1>();
  const Positions& rest = p.local->rest;
  for (Eigen::Index w = 0; w < rest.rows(); ++w)
    doc.rest.row(p.first_vertex + w) = (linear * rest.row(w).transpose() + shift).transpose();
}

// Writes one instance's rows of sculpt s into `x` (the document's rest where its mesh does not
// carry the sculpt), the target's deltas taken by the instance's linear part. A welded vertex takes
// the delta of its last file vertex (welded copies have equal deltas, up to the sign of zero).
void place_sculpt_rows(const Document& doc, const Placement& p, int s, Positions& x) {
  const Eigen::Matrix3d linear = p.instance->world.topLeftCorner<3, 3>();
  const int t = p.target_of_sculpt[s];
  if (t < 0) {
    const Eigen::Index count = p.local->rest.rows();
    x.middleRows(p.first_vertex, count) = doc.rest.middleRows(p.first_vertex, count);
    return;
  }
  const std::vector<int>& welded = p.local->weld.welded;
  size_t base = 0;
  for (const ReadPrimitive& prim : p.local->read.prims) {
    const int rows = static_cast<int>(prim.layout.file_positions.rows());
    for (int i = 0; i < rows; ++i)
      if (const int w = welded[base + static_cast<size_t>(i)]; w >= 0) {
        const Eigen::Vector3d d = linear * prim.deltas[t].row(i).cast<double>();
        x.row(p.first_vertex + w) = doc.rest.row(p.first_vertex + w) + d.transpose();
      }
    base += static_cast<size_t>(rows);
  }
}

// Each sculpt's rows from every instance, stored as what moves; each target's deltas are freed
// once its sculpt is placed (a target belongs to one sculpt).
void place_sculpts(Document& doc, const std::vector<Placement>& placements) {
  parallel_for(static_cast<int>(doc.sculpts.size()), 0, 1, [&](int begin, int end) {
    Positions x(doc.rest.rows(), 3);  // one scratch per thread, not a fresh page-faulting one per sculpt
    for (int s = begin; s < end; ++s) {
      for (const Placement& p : placements) place_sculpt_rows(doc, p, s, x);
      doc.sculpts[s].shape.set(doc.rest, x);
      for (const Placement& p : placements)
        if (const int t = p.target_of_sculpt[s]; t >= 0)
          for (ReadPrimitive& prim : p.local->read.prims) prim.deltas[t] = TargetDeltas();
    }
  });
}

// An instance's faces over document vertices (a mirroring world matrix, negative determinant,
// reverses them, so they face outwards in world space as well) and its primitives' layouts.
void place_faces(const Placement& p, int part, std::vector<std::vector<int>>& faces,
                 std::vector<GltfPrimitiveLayout>& layouts) {
  const bool mirrored = p.instance->world.topLeftCorner<3, 3>().determinant() < 0;
  for (std::vector<int> polygon : p.local->polygons) {
    for (int& v : polygon) v += p.first_vertex;
    if (mirrored) std::reverse(polygon.begin() + 1, polygon.end());
    faces.push_back(std::move(polygon));
  }
  size_t base = 0;
  for (const ReadPrimitive& prim : p.local->read.prims) {
    GltfPrimitiveLayout layout = prim.layout;
    layout.part = part;
    layout.to_document.assign(static_cast<size_t>(layout.file_positions.rows()), -1);
    for (size_t i = 0; i < layout.to_document.size(); ++i) {
      const int w = p.local->weld.welded[base + i];
      if (w >= 0) layout.to_document[i] = p.first_vertex + w;
    }
    base += layout.to_document.size();
    layouts.push_back(std::move(layout));
  }
}

// The document's vertices, sculpts and faces: the instances one after the other, in world space,
// written once into the document's own storage. Output: the faces.
std::vector<std::vector<int>> assemble(Document& doc, GltfSource& source, std::vector<Placement>& placements) {
  std::vector<std::string> names;
  const int n = place_instances(placements, names);
  doc.rest.resize(n, 3);
  for (const std::string& name : names) doc.sculpts.push_back({name, SculptShape()});
  std::vector<std::vector<int>> faces;
  for (const Placement& p : placements) {
    place_rest_rows(doc, p);
    const int part = static_cast<int>(source.parts.size());
    source.parts.push_back({p.instance->node, p.instance->mesh, p.instance->world, p.first_vertex,
                            static_cast<int>(p.local->rest.rows())});
    place_faces(p, part, faces, source.primitives);
  }
  place_sculpts(doc, placements);
  return faces;
}

std::vector<MeshInstance> instances_to_read(const tinygltf::Model& model, const std::string& path,
                                            std::vector<std::string>& warnings) {
  std::vector<MeshInstance> instances = scene_instances(model, path);
  if (instances.empty() && !model.meshes.empty()) {
    warnings.push_back("the scene shows no mesh; reading all " + std::to_string(model.meshes.size()) +
                       " meshes of the file at the origin");
    for (size_t m = 0; m < model.meshes.size(); ++m) instances.push_back({-1, static_cast<int>(m), Eigen::Matrix4d::Identity()});
  }
  if (instances.empty()) throw Error(path, "the file has no meshes");
  return instances;
}

// Compressed primitives decoded into plain accessors; the model as read is kept (without its
// buffers) so that a write can tell what the decoding changed.
void decode_compressed(GltfSource& source, const std::string& path) {
  const auto& used = source.model.extensionsUsed;
  const auto uses = [&](const char* name) { return std::find(used.begin(), used.end(), name) != used.end(); };
  const bool draco = uses(kDracoExtension), meshopt = uses(kMeshoptExtension);
  if (!draco && !meshopt) return;
  keep_model_as_read(source);
  if (meshopt) decode_meshopt(source.model, path);  // first: Draco streams may lie in meshopt buffers
  if (draco) source.compressed_views = decode_draco(source.model, path);
}

}  // namespace

Document read_gltf(const std::string& path) {
  Document doc;
  doc.path = path;
  auto source = std::make_shared<GltfSource>();
  source->model = read_model(path, source->json, doc.warnings);
  decode_compressed(*source, path);
  source->folder = fs::absolute(path).parent_path().string();
  const tinygltf::Model& model = source->model;
  source->target_names.resize(model.meshes.size());

  ReadCounts counts;
  const std::vector<MeshInstance> instances = instances_to_read(model, path, doc.warnings);
  std::map<int, LocalMesh> meshes = read_meshes(model, instances, path, doc.warnings, counts);
  std::vector<Placement> placements;
  for (const MeshInstance& instance : instances) {
    LocalMesh& local = meshes.at(instance.mesh);
    source->target_names[instance.mesh] = local.target_names;
    if (!local.read.prims.empty()) placements.push_back({&instance, &local, 0, {}});
  }
  source->file_vertex_count = counts.file_vertices;
  const std::vector<std::vector<int>> faces = assemble(doc, *source, placements);
  if (faces.empty())
    throw Error(path, counts.skipped_primitives ? "the scene's meshes hold only point/line primitives; sculptkit needs triangles"
                                                : "no triangle primitives in the scene's meshes");
  if (counts.skipped_primitives)
    doc.warnings.push_back("skipped " + std::to_string(counts.skipped_primitives) + " point/line primitive(s)");
  if (counts.undone_welds)
    doc.warnings.push_back("kept " + std::to_string(counts.undone_welds) +
                           " groups of coincident vertices apart: welding them would make the mesh non-manifold");
  if (counts.degenerate)
    doc.warnings.push_back("skipped " + std::to_string(counts.degenerate) +
                           " triangle(s) whose corners weld together");
  doc.topology = std::make_shared<Topology>(static_cast<int>(doc.rest.rows()), faces, path);
  doc.format = model_is_binary(path) ? FileFormat::glb : FileFormat::gltf;
  doc.gltf = std::move(source);
  return doc;
}

namespace {

std::string mesh_label(const tinygltf::Model& model, int mesh) {
  const std::string& name = model.meshes[mesh].name;
  return name.empty() ? "mesh " + std::to_string(mesh) : name;
}

}  // namespace

std::vector<GltfPartInfo> gltf_parts(const Document& doc) {
  std::vector<GltfPartInfo> parts;
  if (!doc.gltf) return parts;
  const tinygltf::Model& model = doc.gltf->model;
  for (const GltfPart& part : doc.gltf->parts) {
    GltfPartInfo info;
    info.node = part.node < 0 ? "(no node)"
                : model.nodes[part.node].name.empty() ? "node " + std::to_string(part.node)
                                                      : model.nodes[part.node].name;
    info.mesh = mesh_label(model, part.mesh);
    info.first_vertex = part.first_vertex;
    info.vertex_count = part.vertex_count;
    info.mirrored = part.world.topLeftCorner<3, 3>().determinant() < 0;
    parts.push_back(info);
  }
  return parts;
}

std::vector<std::string> gltf_meshes_with_sculpt(const Document& doc, int sculpt) {
  std::vector<std::string> meshes;
  if (!doc.gltf || sculpt < 0 || sculpt >= static_cast<int>(doc.sculpts.size())) return meshes;
  const GltfSource& source = *doc.gltf;
  const Sculpt& s = doc.sculpts[sculpt];
  const Positions positions = doc.sculpt_positions(sculpt);
  std::vector<int> listed;
  for (const GltfPart& part : source.parts) {
    if (std::count(listed.begin(), listed.end(), part.mesh)) continue;
    const auto& had = source.target_names[part.mesh];
    bool carries = std::count(had.begin(), had.end(), s.name) > 0;
    for (const GltfPart& instance : source.parts)
      carries = carries || (instance.mesh == part.mesh &&
                            (positions.middleRows(instance.first_vertex, instance.vertex_count) -
                             doc.rest.middleRows(instance.first_vertex, instance.vertex_count))
                                    .cwiseAbs().maxCoeff() > 0);
    if (!carries) continue;
    listed.push_back(part.mesh);
    meshes.push_back(mesh_label(source.model, part.mesh));
  }
  return meshes;
}

int gltf_file_vertex_count(const Document& doc) {
  return doc.gltf ? doc.gltf->file_vertex_count : 0;
}

namespace {

// The first instance (part) of a mesh: every instance of a mesh shares its welding.
const GltfPart& first_instance(const GltfSource& source, int mesh, int& part) {
  const auto it = std::find_if(source.parts.begin(), source.parts.end(), [&](const GltfPart& p) { return p.mesh == mesh; });
  if (it == source.parts.end()) throw Error("glTF write", "mesh " + std::to_string(mesh) + " has no instance");
  part = static_cast<int>(it - source.parts.begin());
  return *it;
}

// Rows per welded vertex of a mesh: each of its first instance's primitives gives rows_of(layout)
// per file vertex.
template <class Rows, class RowsOf>
Rows gather_welded(const GltfSource& source, int mesh, const RowsOf& rows_of) {
  int part = -1;
  const GltfPart& instance = first_instance(source, mesh, part);
  Rows out = Rows::Zero(instance.vertex_count, 3);
  for (const GltfPrimitiveLayout& layout : source.primitives) {
    if (layout.part != part) continue;
    std::vector<int> to_welded = layout.to_document;
    for (int& v : to_welded)
      if (v >= 0) v -= instance.first_vertex;
    gather_rows(to_welded, 0, rows_of(layout), out);
  }
  return out;
}

}  // namespace

Positions file_welded_rest(const GltfSource& source, int mesh) {
  return gather_welded<Positions>(source, mesh, [](const GltfPrimitiveLayout& layout) -> const Positions& {
    return layout.file_positions;
  });
}

FloatRows file_welded_deltas(const GltfSource& source, int mesh, int target, const std::string& path) {
  return gather_welded<FloatRows>(source, mesh, [&](const GltfPrimitiveLayout& layout) {
    const std::string what = "mesh " + std::to_string(mesh) + " primitive " + std::to_string(layout.primitive) + ": ";
    const TargetDeltas deltas = target_deltas(source.model, source.model.meshes[mesh].primitives[layout.primitive],
                                              target, layout.file_positions.rows(), path, what);
    FloatRows rows(layout.file_positions.rows(), 3);
    for (int i = 0; i < rows.rows(); ++i) rows.row(i) = deltas.row(i).transpose();
    return rows;
  });
}

}  // namespace sk
