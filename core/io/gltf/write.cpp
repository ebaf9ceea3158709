#include "core/io/gltf/gltf.h"
#include "core/io/gltf/source.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "core/base/error.h"
#include "core/io/gltf/accessor.h"
#include "core/io/gltf/compact.h"
#include "core/io/gltf/json_keep.h"
#include "core/io/gltf/meshopt.h"
#include "core/io/gltf/quads.h"
#include "core/io/obj.h"

namespace sk {
namespace {

namespace fs = std::filesystem;

// Bounds of VEC3 values (zeros when empty), as min/max of an accessor.
void set_vec3_bounds(tinygltf::Accessor& accessor, const std::vector<float>& xyz) {
  accessor.minValues.assign(3, 0.0);
  accessor.maxValues.assign(3, 0.0);
  for (int c = 0; c < 3; ++c) {
    accessor.minValues[c] = accessor.maxValues[c] = xyz.empty() ? 0.0 : xyz[c];
    for (size_t i = c; i < xyz.size(); i += 3) {
      accessor.minValues[c] = std::min<double>(accessor.minValues[c], xyz[i]);
      accessor.maxValues[c] = std::max<double>(accessor.maxValues[c], xyz[i]);
    }
  }
}

// Vertices a VEC3 target moves.
std::vector<uint32_t> moved_vertices(const std::vector<float>& xyz) {
  std::vector<uint32_t> moved;
  for (size_t i = 0; 3 * i < xyz.size(); ++i)
    if (xyz[3 * i] != 0.0f || xyz[3 * i + 1] != 0.0f || xyz[3 * i + 2] != 0.0f) moved.push_back(static_cast<uint32_t>(i));
  return moved;
}

bool sparse_is_smaller(const std::vector<uint32_t>& moved, size_t count) { return moved.size() * 16 < count * 12 / 2; }

// How a VEC3 accessor stores its values.
enum class Form { dense, sparse_if_smaller, sparse };

// Adds views and accessors to one buffer of the model, and writes over accessors: views that a
// replaced accessor alone used are reused before new ones are appended.
class BufferBuilder {
 public:
  BufferBuilder(tinygltf::Model& model, int buffer) : model_(model), buffer_(buffer) {}

  int add_view(const void* data, size_t bytes, int target) {
    auto& out = model_.buffers[buffer_].data;
    out.resize((out.size() + 3) / 4 * 4, 0);  // 4-byte alignment for every view
    tinygltf::BufferView view;
    view.buffer = buffer_;
    view.byteOffset = out.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    out.insert(out.end(), p, p + bytes);
    if (!free_views_.empty()) {
      const int index = free_views_.back();
      free_views_.pop_back();
      model_.bufferViews[index] = view;
      return index;
    }
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  // VEC3 float accessor with min/max; sparse when asked and when it saves space.
  int add_vec3(const std::vector<float>& xyz, const std::string& name, bool try_sparse) {
    return push(vec3(xyz, name, try_sparse ? Form::sparse_if_smaller : Form::dense));
  }

  // Float attribute of `components` per vertex (SCALAR or VEC2), no min/max.
  int add_floats(const std::vector<float>& values, int components, const std::string& name) {
    return push(floats(values, components, name, TINYGLTF_TARGET_ARRAY_BUFFER));
  }

  int add_indices(const std::vector<uint32_t>& indices) {
    tinygltf::Accessor accessor;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.type = TINYGLTF_TYPE_SCALAR;
    accessor.count = indices.size();
    accessor.bufferView = add_view(indices.data(), indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    return push(accessor);
  }

  // VEC3 values where reference `ref` points (−1: none yet). An accessor only `ref` uses is
  // written over in its own bytes when it is dense float of that count (stride, interleaving and
  // neighbours kept), else replaced at its index (sparse stays sparse); a shared one, or none,
  // gives a new accessor named `name`. `try_sparse`: the user's sparse save option.
  void set_vec3(int& ref, const std::vector<float>& xyz, const std::string& name, bool try_sparse) {
    if (!only_use(ref)) {
      ref = add_vec3(xyz, name, try_sparse);
      return;
    }
    const tinygltf::Accessor& old = model_.accessors[ref];
    const bool to_sparse = try_sparse && sparse_is_smaller(moved_vertices(xyz), xyz.size() / 3);
    if (!old.sparse.isSparse && !to_sparse && overwrite_vec3(ref, xyz)) return;
    const Form form = old.sparse.isSparse ? Form::sparse : try_sparse ? Form::sparse_if_smaller : Form::dense;
    const std::string kept_name = old.name;
    release_views(ref);
    model_.accessors[ref] = vec3(xyz, kept_name, form);
  }

  // SCALAR float animation values where reference `ref` points: replaced at its index when only
  // `ref` uses the accessor, else a new accessor.
  void set_animation_floats(int& ref, const std::vector<float>& values) {
    if (!only_use(ref)) {
      ref = push(floats(values, 1, "", 0));
      return;
    }
    const std::string kept_name = model_.accessors[ref].name;
    release_views(ref);
    model_.accessors[ref] = floats(values, 1, kept_name, 0);
  }

 private:
  int push(const tinygltf::Accessor& accessor) {
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  bool only_use(int ref) const {
    return ref >= 0 && ref < static_cast<int>(model_.accessors.size()) && accessor_uses(model_)[ref] == 1;
  }

  tinygltf::Accessor vec3(const std::vector<float>& xyz, const std::string& name, Form form) {
    tinygltf::Accessor accessor;
    accessor.name = name;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.type = TINYGLTF_TYPE_VEC3;
    accessor.count = xyz.size() / 3;
    set_vec3_bounds(accessor, xyz);
    std::vector<uint32_t> moved = form == Form::dense ? std::vector<uint32_t>{} : moved_vertices(xyz);
    if (form == Form::sparse || (form == Form::sparse_if_smaller && sparse_is_smaller(moved, accessor.count))) {
      if (moved.empty()) moved.push_back(0);  // sparse needs at least one entry
      std::vector<float> values;
      for (uint32_t i : moved) values.insert(values.end(), &xyz[3 * i], &xyz[3 * i] + 3);
      accessor.sparse.isSparse = true;
      accessor.sparse.count = static_cast<int>(moved.size());
      accessor.sparse.indices.bufferView = add_view(moved.data(), moved.size() * 4, 0);
      accessor.sparse.indices.byteOffset = 0;  // tinygltf 2.7 leaves these uninitialised
      accessor.sparse.values.byteOffset = 0;
      accessor.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
      accessor.sparse.values.bufferView = add_view(values.data(), values.size() * 4, 0);
    } else {
      accessor.bufferView = add_view(xyz.data(), xyz.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    return accessor;
  }

  tinygltf::Accessor floats(const std::vector<float>& values, int components, const std::string& name, int target) {
    tinygltf::Accessor accessor;
    accessor.name = name;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.type = components == 1 ? TINYGLTF_TYPE_SCALAR : TINYGLTF_TYPE_VEC2;
    accessor.count = values.size() / static_cast<size_t>(components);
    accessor.bufferView = add_view(values.data(), values.size() * 4, target);
    return accessor;
  }

  // Writes the values into a dense float VEC3 accessor's own bytes; false when it is not one.
  bool overwrite_vec3(int ref, const std::vector<float>& xyz) {
    tinygltf::Accessor& accessor = model_.accessors[ref];
    if (accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || accessor.type != TINYGLTF_TYPE_VEC3 ||
        accessor.normalized || accessor.count != xyz.size() / 3 || accessor.bufferView < 0 ||
        accessor.bufferView >= static_cast<int>(model_.bufferViews.size()))
      return false;
    const tinygltf::BufferView& view = model_.bufferViews[accessor.bufferView];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model_.buffers.size())) return false;
    auto& data = model_.buffers[view.buffer].data;
    const size_t stride = view.byteStride > 0 ? view.byteStride : 12;
    const size_t start = view.byteOffset + accessor.byteOffset;
    if (accessor.count > 0 && (accessor.byteOffset + (accessor.count - 1) * stride + 12 > view.byteLength ||
                               view.byteOffset + view.byteLength > data.size()))
      return false;
    for (size_t i = 0; i < accessor.count; ++i) std::memcpy(&data[start + i * stride], &xyz[3 * i], 12);
    if (!accessor.minValues.empty() || !accessor.maxValues.empty()) set_vec3_bounds(accessor, xyz);
    return true;
  }

  // The views only accessor `ref` uses become free for the next views added.
  void release_views(int ref) {
    const tinygltf::Accessor& accessor = model_.accessors[ref];
    const std::vector<int> uses = view_uses(model_);
    for (int view : {accessor.bufferView, accessor.sparse.isSparse ? accessor.sparse.indices.bufferView : -1,
                     accessor.sparse.isSparse ? accessor.sparse.values.bufferView : -1})
      if (view >= 0 && view < static_cast<int>(uses.size()) && uses[view] == 1) free_views_.push_back(view);
  }

  tinygltf::Model& model_;
  int buffer_;
  std::vector<int> free_views_;  // views no accessor uses any more
};

// Per-vertex rows of a document matrix, in a primitive's file layout (fallback for unused rows).
std::vector<float> in_layout(const Positions& x, const std::vector<int>& to_document,
                             const Positions* fallback) {
  std::vector<float> out(3 * to_document.size(), 0.0f);
  for (size_t i = 0; i < to_document.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const int v = to_document[i];
      out[3 * i + c] = v >= 0 ? static_cast<float>(x(v, c))
                              : fallback ? static_cast<float>((*fallback)(static_cast<Eigen::Index>(i), c)) : 0.0f;
    }
  return out;
}

// The delta a file stores for a displacement `delta` over `rest` (before the cast to float).
// Over a float rest (a document read from glTF) it is the displacement itself, so a delta read
// from a file, or a float share of one, is written back bit for bit. Over a double rest it is the
// step between the float shapes the file stands for: float rest + delta gives the float sculpt,
// and a vertex a sculpt leaves alone gets an exact zero (sparse-friendly) either way.
double stored_delta(double rest, double delta) {
  const double rest_f = static_cast<float>(rest);
  if (rest_f == rest) return delta;
  return static_cast<float>(rest + delta) - rest_f;
}

// A target's float deltas as the file stores them (stored_delta of each value, cast to float), kept
// as the rows that are not (+0, +0, +0), so that the targets of a big rig wait for the write at
// the size of what they move.
struct StoredDeltas {
  int rows = 0;
  std::vector<int> moved;  // rows with a bit set, ascending
  std::vector<float> xyz;  // their deltas, 3 per row
};

StoredDeltas stored_deltas(const Positions& rest, const Positions& delta) {
  StoredDeltas out{static_cast<int>(delta.rows()), {}, {}};
  for (int i = 0; i < out.rows; ++i) {
    std::array<float, 3> row{};
    for (int c = 0; c < 3; ++c) row[c] = static_cast<float>(stored_delta(rest(i, c), delta(i, c)));
    if (std::all_of(row.begin(), row.end(), [](float d) { return std::bit_cast<uint32_t>(d) == 0; })) continue;
    out.moved.push_back(i);
    out.xyz.insert(out.xyz.end(), row.begin(), row.end());
  }
  return out;
}

// The deltas per row.
Positions dense(const StoredDeltas& deltas) {
  Positions out = Positions::Zero(deltas.rows, 3);
  for (size_t k = 0; k < deltas.moved.size(); ++k)
    for (int c = 0; c < 3; ++c) out(deltas.moved[k], c) = deltas.xyz[3 * k + c];
  return out;
}

struct ShapeDeltas {
  std::vector<StoredDeltas> position;  // per sculpt: of sculpt − rest
  std::vector<Positions> normal;       // per sculpt, when normal deltas are asked for
  Positions rest_normals;              // when normal deltas are asked for
};

ShapeDeltas shape_deltas(const Document& doc, bool normals) {
  ShapeDeltas deltas;
  if (normals) deltas.rest_normals = vertex_normals(*doc.topology, doc.rest);
  for (size_t s = 0; s < doc.sculpts.size(); ++s) {
    const Positions sculpt = doc.sculpt_positions(static_cast<int>(s));
    deltas.position.push_back(stored_deltas(doc.rest, sculpt - doc.rest));
    if (normals) deltas.normal.push_back(vertex_normals(*doc.topology, sculpt) - deltas.rest_normals);
  }
  return deltas;
}

tinygltf::Value names_value(const Document& doc) {
  tinygltf::Value::Array names;
  for (const Sculpt& s : doc.sculpts) names.emplace_back(s.name);
  return tinygltf::Value(names);
}

// NORMAL deltas only where the primitive has a NORMAL attribute (the spec requires the base).
std::vector<std::map<std::string, int>> add_targets(BufferBuilder& builder, const Document& doc,
                                                    const ShapeDeltas& deltas,
                                                    const std::vector<int>& to_document, bool sparse,
                                                    bool has_normals) {
  std::vector<std::map<std::string, int>> targets;
  for (size_t s = 0; s < doc.sculpts.size(); ++s) {
    std::map<std::string, int> target;
    target["POSITION"] = builder.add_vec3(in_layout(dense(deltas.position[s]), to_document, nullptr),
                                          doc.sculpts[s].name, sparse);
    if (has_normals && !deltas.normal.empty())
      target["NORMAL"] = builder.add_vec3(in_layout(deltas.normal[s], to_document, nullptr),
                                          doc.sculpts[s].name + "_normal", sparse);
    targets.push_back(std::move(target));
  }
  return targets;
}

tinygltf::Model empty_model() {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "sculptkit";
  model.buffers.emplace_back();
  model.extensionsUsed.push_back("FB_ngon_encoding");
  return model;
}

tinygltf::Value int_list(const std::vector<int>& values) {
  tinygltf::Value::Array list;
  for (int v : values) list.emplace_back(v);
  return tinygltf::Value(list);
}

// The one mesh of a fresh scene, its node and the scene.
void add_document_mesh(tinygltf::Model& model, const Document& doc, std::vector<tinygltf::Primitive> primitives,
                       tinygltf::Value::Object extras) {
  tinygltf::Mesh mesh;
  const std::string stem = doc.path.empty() ? "sculptkit" : fs::path(doc.path).stem().string();
  mesh.name = stem;
  mesh.primitives = std::move(primitives);
  mesh.weights.assign(doc.sculpts.size(), 0.0);
  extras["targetNames"] = names_value(doc);
  extras[kDocumentLayoutKey] = tinygltf::Value(true);
  mesh.extras = tinygltf::Value(extras);
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.name = stem;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
}

// ---- a document read from OBJ: its UVs, normals and material groups kept ----

bool has_obj_side_data(const Document& doc) {
  if (!doc.obj || !doc.obj->faces) return false;
  const ObjSource& obj = *doc.obj;
  const bool same_faces = obj.faces == doc.topology || obj.faces->same_connectivity(*doc.topology);
  return same_faces && (!obj.texcoords.empty() || !obj.normals.empty() || !obj.materials.empty());
}

// One glTF primitive per `usemtl` group; its vertices are the distinct (vertex, vt, vn) corners
// of its faces, so a vertex on a UV seam or a hard normal has one copy per side.
struct ObjPrimitive {
  int material = -1;            // index into ObjSource::materials
  std::vector<int> faces;       // document faces, document order
  std::vector<int> to_document;  // per glTF vertex
  std::vector<int> texcoord, normal;  // per glTF vertex: OBJ index, −1 when none
  std::vector<uint32_t> indices;

  int vertex(int v, int t, int n, std::map<std::array<int, 3>, int>& index) {
    auto [it, added] = index.try_emplace({v, t, n}, static_cast<int>(to_document.size()));
    if (added) {
      to_document.push_back(v);
      texcoord.push_back(t);
      normal.push_back(n);
    }
    return it->second;
  }
};

struct ObjLayout {
  std::vector<ObjPrimitive> primitives;
  std::vector<int> rotated;     // written face positions whose fan starts at the second vertex
  std::vector<int> face_order;  // per written face: its document face
};

ObjLayout obj_layout(const Document& doc) {
  const ObjSource& obj = *doc.obj;
  const Topology& topology = *doc.topology;
  ObjLayout layout;
  std::map<int, size_t> primitive_of_material;
  for (int f = 0; f < topology.num_faces(); ++f) {
    auto [it, added] = primitive_of_material.try_emplace(obj.face_material[f], layout.primitives.size());
    if (added) layout.primitives.push_back({obj.face_material[f], {}, {}, {}, {}, {}});
    layout.primitives[it->second].faces.push_back(f);
  }
  std::vector<char> used(static_cast<size_t>(doc.num_vertices()), 0);
  for (ObjPrimitive& prim : layout.primitives) {
    std::map<std::array<int, 3>, int> index;
    std::vector<int> rotated;
    for (const Triangle& t : encode_ngon_fan_corners(topology, prim.faces, &rotated))
      for (int c : t) {
        const int v = topology.face_vertices()[c];
        used[v] = 1;
        const int vertex = prim.vertex(v, obj.corner_texcoord[c], obj.corner_normal[c], index);
        prim.indices.push_back(static_cast<uint32_t>(vertex));
      }
    for (int k : rotated) layout.rotated.push_back(static_cast<int>(layout.face_order.size()) + k);
    layout.face_order.insert(layout.face_order.end(), prim.faces.begin(), prim.faces.end());
  }
  std::map<std::array<int, 3>, int> isolated;  // vertices no face uses stay in the document
  for (int v = 0; v < doc.num_vertices(); ++v)
    if (!used[v]) layout.primitives[0].vertex(v, -1, -1, isolated);
  return layout;
}

// NORMAL per glTF vertex: the OBJ's `vn` where the corner has one, else the document's vertex
// normal (+z for a vertex no face uses). TEXCOORD_0 from `vt`, v flipped (glTF's origin is the top left).
std::vector<float> obj_normals(const ObjSource& obj, const ObjPrimitive& prim, const Positions& vertex_normal) {
  std::vector<float> out;
  for (size_t i = 0; i < prim.to_document.size(); ++i) {
    Eigen::Vector3d n = vertex_normal.row(prim.to_document[i]).transpose();
    if (const int k = prim.normal[i]; k >= 0)
      n = Eigen::Vector3d(obj.normals[3 * k], obj.normals[3 * k + 1], obj.normals[3 * k + 2]);
    n = n.norm() > 0 ? n.normalized() : Eigen::Vector3d::UnitZ();  // glTF needs unit normals
    for (int c = 0; c < 3; ++c) out.push_back(static_cast<float>(n[c]));
  }
  return out;
}

std::vector<float> obj_texcoords(const ObjSource& obj, const ObjPrimitive& prim) {
  std::vector<float> out;
  for (int k : prim.texcoord) {
    out.push_back(k >= 0 ? static_cast<float>(obj.texcoords[2 * k]) : 0.0f);
    out.push_back(k >= 0 ? static_cast<float>(1.0 - obj.texcoords[2 * k + 1]) : 1.0f);
  }
  return out;
}

tinygltf::Model obj_scene(const Document& doc, const SaveOptions& options) {
  const ObjSource& obj = *doc.obj;
  tinygltf::Model model = empty_model();
  BufferBuilder builder(model, 0);
  for (const std::string& name : obj.materials) {
    tinygltf::Material material;
    material.name = name;
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    model.materials.push_back(material);
  }
  const ObjLayout layout = obj_layout(doc);
  const ShapeDeltas deltas = shape_deltas(doc, options.normal_deltas);
  const Positions vertex_normal = vertex_normals(*doc.topology, doc.rest);
  std::vector<tinygltf::Primitive> primitives;
  for (const ObjPrimitive& p : layout.primitives) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = p.material;
    prim.attributes["POSITION"] = builder.add_vec3(in_layout(doc.rest, p.to_document, nullptr), "rest", false);
    prim.attributes["NORMAL"] = builder.add_vec3(obj_normals(obj, p, vertex_normal), "", false);
    if (!obj.texcoords.empty()) prim.attributes["TEXCOORD_0"] = builder.add_floats(obj_texcoords(obj, p), 2, "");
    prim.attributes[kDocumentVertexAttribute] =
        builder.add_floats(std::vector<float>(p.to_document.begin(), p.to_document.end()), 1, "");
    prim.indices = builder.add_indices(p.indices);
    prim.targets = add_targets(builder, doc, deltas, p.to_document, options.sparse, true);
    prim.extensions["FB_ngon_encoding"] = tinygltf::Value(tinygltf::Value::Object());
    primitives.push_back(std::move(prim));
  }
  tinygltf::Value::Object extras;
  if (!layout.rotated.empty()) extras[kRotatedFacesKey] = int_list(layout.rotated);
  if (!std::is_sorted(layout.face_order.begin(), layout.face_order.end()))
    extras[kFaceOrderKey] = int_list(layout.face_order);
  add_document_mesh(model, doc, std::move(primitives), extras);
  return model;
}

tinygltf::Model fresh_scene(const Document& doc, const SaveOptions& options) {
  if (has_obj_side_data(doc)) return obj_scene(doc, options);
  tinygltf::Model model = empty_model();
  BufferBuilder builder(model, 0);
  std::vector<int> identity(static_cast<size_t>(doc.num_vertices()));
  for (size_t i = 0; i < identity.size(); ++i) identity[i] = static_cast<int>(i);

  std::vector<int> rotated;
  std::vector<uint32_t> indices;
  for (const Triangle& t : encode_ngon_fans(*doc.topology, &rotated))
    for (int v : t) indices.push_back(static_cast<uint32_t>(v));

  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = builder.add_vec3(in_layout(doc.rest, identity, nullptr), "rest", false);
  prim.indices = builder.add_indices(indices);
  const ShapeDeltas deltas = shape_deltas(doc, options.normal_deltas);
  prim.targets = add_targets(builder, doc, deltas, identity, options.sparse, options.normal_deltas);
  if (options.normal_deltas)
    prim.attributes["NORMAL"] =
        builder.add_vec3(in_layout(deltas.rest_normals, identity, nullptr), "", false);
  prim.extensions["FB_ngon_encoding"] = tinygltf::Value(tinygltf::Value::Object());
  tinygltf::Value::Object extras;
  if (!rotated.empty()) extras[kRotatedFacesKey] = int_list(rotated);
  add_document_mesh(model, doc, {prim}, extras);
  return model;
}

void rebase_image_uris(tinygltf::Model& model, const std::string& from_folder, const std::string& to_path) {
  const fs::path to_folder = fs::absolute(to_path).parent_path();
  for (auto& image : model.images) {
    if (image.uri.empty() || image.uri.rfind("data:", 0) == 0) continue;
    std::error_code ec;
    const fs::path relative = fs::relative(fs::path(from_folder) / image.uri, to_folder, ec);
    if (!ec && !relative.empty()) image.uri = relative.generic_string();
  }
}

// A zero target for a primitive the document skipped (points, lines): sparse, one zero entry.
std::map<std::string, int> zero_target(BufferBuilder& builder, const tinygltf::Model& model,
                                       const tinygltf::Primitive& prim, const std::string& name) {
  auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end() || position->second < 0 ||
      position->second >= static_cast<int>(model.accessors.size()) ||
      model.accessors[position->second].count > static_cast<size_t>(kMaxAccessorCount))
    return {};
  const std::vector<float> zeros(3 * model.accessors[position->second].count, 0.0f);
  return {{"POSITION", builder.add_vec3(zeros, name, true)}};
}

// ---- from world space back to each mesh: one shape per mesh, whatever its instance count ----

// A document rows block of one instance, in its mesh's space: points through the inverse world
// matrix, vectors (deltas) through the inverse of its linear part.
Positions points_to_mesh(const Positions& world_rows, const Eigen::Matrix4d& world) {
  const Eigen::Matrix3d inverse = world.topLeftCorner<3, 3>().inverse();
  return (world_rows.rowwise() - world.topRightCorner<3, 1>().transpose()) * inverse.transpose();
}

Positions vectors_to_mesh(const Positions& world_rows, const Eigen::Matrix4d& world) {
  return world_rows * world.topLeftCorner<3, 3>().inverse().transpose();
}

// One shape of one mesh as it will be written, in mesh space, per welded vertex.
struct MeshShape {
  Positions values;
  bool changed = false;  // differs from the file (else `values` are the file's own)
  int part = -1;         // the instance it comes from
};

// Shapes of one shared mesh whose instances were edited differently: the first edited instance's
// edit is written, and the write warns once per mesh.
struct InstanceConflict {
  int winner = -1, other = -1;     // parts
  std::vector<std::string> shapes;  // in document order
  double gap = 0;                   // the largest difference between two edits, mesh space
};

// The instances' candidates for one shape of a mesh: the file's values when no instance changed
// them, else the changed instance's. Instances edited differently cannot both be written to the
// one mesh they share: the first of them in scene order wins, and the conflict is recorded.
MeshShape choose_instance_shape(const std::vector<Positions>& candidates, const std::vector<int>& parts,
                                const Positions& original, const std::string& shape, InstanceConflict& conflict) {
  // Below the file's float32 resolution a change cannot be stored: it is no edit.
  const double tolerance = 8 * std::numeric_limits<float>::epsilon() * std::max(1.0, original.cwiseAbs().maxCoeff());
  std::vector<size_t> changed;
  for (size_t k = 0; k < candidates.size(); ++k)
    if ((candidates[k] - original).cwiseAbs().maxCoeff() > tolerance) changed.push_back(k);
  if (changed.empty()) return {original, false, parts[0]};
  double gap = 0;
  size_t other = 0;
  for (size_t k : changed)
    if (const double d = (candidates[k] - candidates[changed[0]]).cwiseAbs().maxCoeff(); d > gap) gap = d, other = k;
  if (gap > tolerance) {
    if (conflict.shapes.empty()) conflict = {parts[changed[0]], parts[other], {}, 0};
    conflict.shapes.push_back(shape);
    conflict.gap = std::max(conflict.gap, gap);
  }
  return {candidates[changed[0]], true, parts[changed[0]]};
}

std::string node_label(const GltfSource& source, int part) {
  const int node = source.parts[part].node;
  const std::string& name = source.model.nodes[node].name;
  return name.empty() ? "node " + std::to_string(node) : "'" + name + "'";
}

std::string conflict_warning(const GltfSource& source, int mesh, const InstanceConflict& conflict,
                             const std::string& path) {
  std::string shapes;
  for (const std::string& shape : conflict.shapes) shapes += (shapes.empty() ? "'" : ", '") + shape + "'";
  return path + ": mesh '" + source.model.meshes[mesh].name + "' is shared by " + node_label(source, conflict.winner) +
         " and " + node_label(source, conflict.other) + ", edited differently in " + shapes + " (by up to " +
         std::to_string(conflict.gap) + " in mesh space)" +
         "; wrote the first instance's edit (" + node_label(source, conflict.winner) +
         "), the other instances follow it";
}

// One target of one mesh as the file will store it: its deltas over the written rest.
struct TargetWrite {
  StoredDeltas deltas;
  bool changed = false;  // differs from the file
  int part = -1;         // the instance it comes from
};

// What one mesh gets written: its rest and, per target, the document sculpt and its delta.
struct MeshWrite {
  MeshShape rest;
  std::vector<int> sculpts;         // document sculpt indices: the file's targets first, in its order
  std::vector<TargetWrite> deltas;  // parallel to `sculpts`
  std::vector<int> from;            // parallel to `sculpts`: the target's index in the file, −1 if new
};

// Never reorder: the targets the mesh had keep their index, new ones follow in document order.
void file_order(MeshWrite& write) {
  std::vector<size_t> order(write.sculpts.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  const auto key = [&](size_t k) {
    return write.from[k] >= 0 ? std::pair{0, write.from[k]} : std::pair{1, write.sculpts[k]};
  };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
  MeshWrite sorted{write.rest, {}, {}, {}};
  for (size_t k : order) {
    sorted.sculpts.push_back(write.sculpts[k]);
    sorted.deltas.push_back(std::move(write.deltas[k]));
    sorted.from.push_back(write.from[k]);
  }
  write = std::move(sorted);
}

Positions part_rows(const Positions& x, const GltfPart& part) {
  return x.middleRows(part.first_vertex, part.vertex_count);
}

// Instances of each mesh, in part order.
std::map<int, std::vector<int>> parts_by_mesh(const GltfSource& source) {
  std::map<int, std::vector<int>> parts;
  for (size_t p = 0; p < source.parts.size(); ++p) parts[source.parts[p].mesh].push_back(static_cast<int>(p));
  return parts;
}

// Inputs: source mesh, the instances (parts) written to it. Output: what it gets written, and in
// `conflict` the shapes the instances disagree on.
MeshWrite mesh_write(const Document& doc, int mesh, const std::vector<int>& parts, InstanceConflict& conflict) {
  const GltfSource& source = *doc.gltf;
  const Positions original_rest = file_welded_rest(source, mesh);
  const std::vector<std::string>& had = source.target_names[mesh];
  MeshWrite out;
  std::vector<Positions> candidates;
  for (int p : parts) candidates.push_back(points_to_mesh(part_rows(doc.rest, source.parts[p]), source.parts[p].world));
  out.rest = choose_instance_shape(candidates, parts, original_rest, "basis", conflict);
  for (size_t s = 0; s < doc.sculpts.size(); ++s) {
    const auto it = std::find(had.begin(), had.end(), doc.sculpts[s].name);
    const bool carried = it != had.end();
    const int target = static_cast<int>(it - had.begin());
    const Positions before = carried ? Positions(file_welded_deltas(source, mesh, target, doc.path).cast<double>())
                                     : Positions::Zero(original_rest.rows(), 3);
    const Positions moved = doc.sculpt_positions(static_cast<int>(s)) - doc.rest;
    candidates.clear();
    for (int p : parts) {
      const GltfPart& part = source.parts[p];
      candidates.push_back(vectors_to_mesh(part_rows(moved, part), part.world));
    }
    MeshShape delta = choose_instance_shape(candidates, parts, before, doc.sculpts[s].name, conflict);
    if (!carried && !delta.changed) continue;  // a sculpt that leaves this mesh alone
    out.sculpts.push_back(static_cast<int>(s));
    out.deltas.push_back({stored_deltas(out.rest.values, delta.values), delta.changed, delta.part});
    out.from.push_back(carried ? static_cast<int>(it - had.begin()) : -1);
  }
  return out;
}

std::string conflict_refusal(const GltfSource& source, int mesh, const InstanceConflict& conflict) {
  return "mesh '" + source.model.meshes[mesh].name + "' is shared by " + node_label(source, conflict.winner) + " and " +
         node_label(source, conflict.other) + ", which the selection edits differently in '" + conflict.shapes[0] +
         "'; --instances split writes " + node_label(source, conflict.other) + " as its own mesh";
}

// One mesh of the written file: the source mesh it comes from, its index in the written model
// (a new one for an instance split off), what it gets written.
struct PlannedMesh {
  int source_mesh = -1, model_mesh = -1;
  MeshWrite write;
};

// Every source mesh once, its instances' edits reconciled by options.instances: `first` writes
// the first instance's edit with one warning, `refuse` throws naming mesh, nodes and shape,
// `split` gives each instance edited differently from the first a mesh of its own.
std::vector<PlannedMesh> plan_meshes(const Document& doc, const SaveOptions& options, const std::string& path,
                                     std::vector<std::string>& warnings) {
  const GltfSource& source = *doc.gltf;
  std::vector<PlannedMesh> planned;
  std::vector<std::pair<int, int>> split_off;  // (source mesh, part)
  for (const auto& [m, all_parts] : parts_by_mesh(source)) {
    std::vector<int> parts = all_parts;
    for (;;) {
      InstanceConflict conflict;
      MeshWrite write = mesh_write(doc, m, parts, conflict);
      if (!conflict.shapes.empty() && options.instances == GltfInstances::refuse)
        throw InstanceConflictError(path, conflict_refusal(source, m, conflict), source.model.meshes[m].name,
                                    {node_label(source, conflict.winner), node_label(source, conflict.other)},
                                    conflict.shapes[0]);
      if (!conflict.shapes.empty() && options.instances == GltfInstances::split) {
        parts.erase(std::find(parts.begin(), parts.end(), conflict.other));
        split_off.emplace_back(m, conflict.other);
        continue;
      }
      if (!conflict.shapes.empty()) warnings.push_back(conflict_warning(source, m, conflict, path));
      planned.push_back({m, m, std::move(write)});
      break;
    }
  }
  int next = static_cast<int>(source.model.meshes.size());
  for (const auto& [m, part] : split_off) {
    InstanceConflict none;
    planned.push_back({m, next++, mesh_write(doc, m, {part}, none)});
  }
  return planned;
}

// The meshes split off get a copy of their source mesh (sharing its accessors until written)
// named after their node, and their node shows it.
void add_split_meshes(tinygltf::Model& model, const GltfSource& source, const std::vector<PlannedMesh>& planned) {
  for (const PlannedMesh& p : planned) {
    if (p.model_mesh == p.source_mesh) continue;
    tinygltf::Mesh mesh = source.model.meshes[p.source_mesh];
    const int node = source.parts[p.write.rest.part].node;
    mesh.name += "." + (model.nodes[node].name.empty() ? std::to_string(node) : model.nodes[node].name);
    model.meshes.push_back(std::move(mesh));
    model.nodes[node].mesh = p.model_mesh;
  }
}

// NORMAL deltas of one mesh, from the document's world-space vertex normals taken to mesh space
// (normals map by the transpose of the world matrix's linear part).
struct WorldNormals {
  Positions rest;
  std::vector<Positions> sculpts;
};

WorldNormals world_normals(const Document& doc) {
  WorldNormals normals;
  normals.rest = vertex_normals(*doc.topology, doc.rest);
  for (size_t s = 0; s < doc.sculpts.size(); ++s)
    normals.sculpts.push_back(vertex_normals(*doc.topology, doc.sculpt_positions(static_cast<int>(s))));
  return normals;
}

Positions normals_to_mesh(const Positions& world_rows, const Eigen::Matrix4d& world) {
  Positions local = world_rows * world.topLeftCorner<3, 3>();
  local.rowwise().normalize();
  return local;
}

Positions normal_delta(const WorldNormals& normals, int sculpt, const GltfPart& part) {
  return normals_to_mesh(part_rows(normals.sculpts[sculpt], part), part.world) -
         normals_to_mesh(part_rows(normals.rest, part), part.world);
}

// Per welded vertex values of one instance, in a primitive's file layout.
std::vector<float> welded_in_layout(const Positions& welded, const GltfPrimitiveLayout& layout,
                                    int first_vertex, const Positions* fallback) {
  std::vector<int> to_welded(layout.to_document);
  for (int& v : to_welded)
    if (v >= 0) v -= first_vertex;
  return in_layout(welded, to_welded, fallback);
}

bool keep_image_uri(const std::string*, const std::string*, const tinygltf::Image*, bool,
                    std::string*, void*) {
  return false;  // images were never decoded: tinygltf keeps their URI or buffer view
}

// Per written target, the value the file had for its source target (0 for a new one). Weights
// the file did not give stay absent, unless the mesh had no targets at all.
std::vector<double> remapped(const std::vector<double>& values, const std::vector<int>& from, size_t had) {
  if (values.empty() && had > 0) return values;
  std::vector<double> out;
  for (int k : from) out.push_back(k >= 0 && k < static_cast<int>(values.size()) ? values[k] : 0.0);
  return out;
}

bool same_targets(const std::vector<int>& from, size_t had) {
  if (from.size() != had) return false;
  for (size_t k = 0; k < from.size(); ++k)
    if (from[k] != static_cast<int>(k)) return false;
  return true;
}

// Every `weights` channel of a node showing mesh `m` follows the mesh's new target list: each
// block of `had` values (one per keyframe; three per keyframe for CUBICSPLINE: in-tangent,
// value, out-tangent) becomes one value per written target, 0 for a new one.
void remap_weight_channels(tinygltf::Model& model, BufferBuilder& builder, int m, const std::vector<int>& from,
                           size_t had, const std::string& where) {
  if (had == 0) return;
  for (auto& animation : model.animations) {
    std::set<int> done;
    for (const auto& channel : animation.channels) {
      const bool on_mesh = channel.target_path == "weights" && channel.target_node >= 0 &&
                           channel.target_node < static_cast<int>(model.nodes.size()) &&
                           model.nodes[channel.target_node].mesh == m;
      if (!on_mesh || channel.sampler < 0 || channel.sampler >= static_cast<int>(animation.samplers.size()) ||
          !done.insert(channel.sampler).second)
        continue;
      int& output = animation.samplers[channel.sampler].output;
      const AccessorValues old = read_accessor(model, output, where);
      if (old.values.size() % had != 0) continue;  // not one value per target: left as it is
      std::vector<float> values;
      for (size_t block = 0; block < old.values.size() / had; ++block)
        for (int k : from) values.push_back(k >= 0 ? static_cast<float>(old.values[block * had + k]) : 0.0f);
      builder.set_animation_floats(output, values);
    }
  }
}

// extras.targetNames when the mesh had them or had no targets, or when the names of the first
// primitive's target POSITION accessors (the readers' fallback) would not give the written names.
void set_target_names(const tinygltf::Model& model, tinygltf::Mesh& mesh, const std::vector<std::string>& names,
                      size_t had) {
  bool named_by_accessors = had > 0 && !mesh.primitives.empty() && mesh.primitives[0].targets.size() == names.size();
  for (size_t k = 0; named_by_accessors && k < names.size(); ++k) {
    const auto it = mesh.primitives[0].targets[k].find("POSITION");
    named_by_accessors = it != mesh.primitives[0].targets[k].end() && it->second >= 0 &&
                         it->second < static_cast<int>(model.accessors.size()) &&
                         model.accessors[it->second].name == names[k];
  }
  if (named_by_accessors && !mesh.extras.Has("targetNames")) return;  // nothing added that was not there
  tinygltf::Value::Object extras;
  if (mesh.extras.IsObject()) extras = mesh.extras.Get<tinygltf::Value::Object>();
  tinygltf::Value::Array listed(names.begin(), names.end());
  extras["targetNames"] = tinygltf::Value(listed);
  mesh.extras = tinygltf::Value(extras);
}

// Whether a target's POSITION accessor is sparse (the user's sparse option rewrites dense ones).
bool sparse_target(const tinygltf::Model& model, const std::map<std::string, int>& target) {
  const auto it = target.find("POSITION");
  return it != target.end() && it->second >= 0 && it->second < static_cast<int>(model.accessors.size()) &&
         model.accessors[it->second].sparse.isSparse;
}

// The accessor slot of attribute `name` in a target, −1 when the target has none yet.
int& slot(std::map<std::string, int>& target, const std::string& name) {
  return target.try_emplace(name, -1).first->second;
}

// One mesh written back: an unedited shape keeps its accessor (and its encoding), an edited one
// is written over it, a new target is appended; every target keeps its index.
void write_mesh(tinygltf::Model& model, BufferBuilder& builder, const Document& doc, int m, int out_mesh,
                const MeshWrite& write, const WorldNormals* normals, const SaveOptions& options,
                const std::string& path) {
  const GltfSource& source = *doc.gltf;
  const GltfPart& rest_part = source.parts[write.rest.part];
  const tinygltf::Mesh& before = source.model.meshes[m];
  tinygltf::Mesh& mesh = model.meshes[out_mesh];
  std::vector<std::string> names;
  for (int s : write.sculpts) names.push_back(doc.sculpts[s].name);
  const auto kept_target = [&](size_t p, size_t k) {
    const auto& had = before.primitives[p].targets;
    const int from = write.from[k];
    return from >= 0 && from < static_cast<int>(had.size()) ? had[from] : std::map<std::string, int>{};
  };
  std::vector<char> written(mesh.primitives.size(), 0);
  for (const GltfPrimitiveLayout& layout : source.primitives) {
    if (layout.part != write.rest.part) continue;  // one instance's layout stands for all
    written[layout.primitive] = 1;
    tinygltf::Primitive& prim = mesh.primitives[layout.primitive];
    if (write.rest.changed)
      builder.set_vec3(prim.attributes["POSITION"],
                       welded_in_layout(write.rest.values, layout, rest_part.first_vertex, &layout.file_positions), "",
                       false);
    const bool with_normals = normals && prim.attributes.count("NORMAL");
    std::vector<std::map<std::string, int>> targets;
    for (size_t k = 0; k < write.sculpts.size(); ++k) {
      std::map<std::string, int> target = kept_target(layout.primitive, k);
      if (write.from[k] < 0 || write.deltas[k].changed || (options.sparse && !sparse_target(model, target))) {
        const Positions delta = dense(write.deltas[k].deltas);
        builder.set_vec3(slot(target, "POSITION"), welded_in_layout(delta, layout, rest_part.first_vertex, nullptr),
                         names[k], options.sparse);
        if (with_normals) {
          const GltfPart& from = source.parts[write.deltas[k].part];
          builder.set_vec3(slot(target, "NORMAL"),
                           welded_in_layout(normal_delta(*normals, write.sculpts[k], from), layout,
                                            rest_part.first_vertex, nullptr),
                           names[k] + "_normal", options.sparse);
        }
      }
      targets.push_back(std::move(target));
    }
    prim.targets = std::move(targets);
  }
  // glTF needs the same targets on every primitive of a mesh: the point and line primitives the
  // document skipped keep theirs and get zero targets for new ones.
  for (size_t p = 0; p < mesh.primitives.size(); ++p) {
    if (written[p]) continue;
    std::vector<std::map<std::string, int>> targets;
    for (size_t k = 0; k < write.sculpts.size(); ++k)
      if (auto kept = kept_target(p, k); !kept.empty()) targets.push_back(std::move(kept));
      else targets.push_back(zero_target(builder, model, mesh.primitives[p], names[k]));
    mesh.primitives[p].targets = std::move(targets);
  }
  const size_t had = source.target_names[m].size();
  if (same_targets(write.from, had)) return;
  mesh.weights = remapped(before.weights, write.from, had);
  for (size_t n = 0; n < model.nodes.size(); ++n)
    if (model.nodes[n].mesh == out_mesh && !model.nodes[n].weights.empty())
      model.nodes[n].weights = remapped(source.model.nodes[n].weights, write.from, had);
  set_target_names(model, mesh, names, had);
  remap_weight_channels(model, builder, out_mesh, write.from, had, path);
}

// A sculpt no mesh carries (created in sculptkit and still zero) would vanish from the file:
// it goes on the first mesh of the scene, so its name survives.
void keep_every_sculpt(const Document& doc, std::vector<PlannedMesh>& planned) {
  const auto first_mesh = std::find_if(planned.begin(), planned.end(),
                                       [&](const PlannedMesh& p) { return p.model_mesh == doc.gltf->parts[0].mesh; });
  if (first_mesh == planned.end()) return;
  MeshWrite& first = first_mesh->write;
  for (size_t s = 0; s < doc.sculpts.size(); ++s) {
    bool carried = false;
    for (const PlannedMesh& p : planned)
      carried = carried || std::count(p.write.sculpts.begin(), p.write.sculpts.end(), static_cast<int>(s));
    if (carried) continue;
    first.sculpts.push_back(static_cast<int>(s));
    first.deltas.push_back({{static_cast<int>(first.rest.values.rows()), {}, {}}, false, first.rest.part});
    first.from.push_back(-1);
  }
}

// Every primitive gets its mode written (glTF's default, TRIANGLES, when it had none).
void with_modes(tinygltf::Model& model) {
  for (auto& mesh : model.meshes)
    for (auto& prim : mesh.primitives)
      if (prim.mode < 0) prim.mode = TINYGLTF_MODE_TRIANGLES;
}

// A copy of `model` without its buffers' bytes (moved out for the copy and back, never copied).
tinygltf::Model without_buffer_data(tinygltf::Model& model) {
  std::vector<std::vector<unsigned char>> data(model.buffers.size());
  for (size_t b = 0; b < data.size(); ++b) data[b].swap(model.buffers[b].data);
  tinygltf::Model copy = model;
  for (size_t b = 0; b < data.size(); ++b) data[b].swap(model.buffers[b].data);
  return copy;
}

// The scene as written, and as tinygltf read the input (buffers left out: kept_json compares the
// JSON, whose buffers are always the written ones).
struct EditedScene {
  tinygltf::Model model, before;
};

EditedScene edited_scene(const Document& doc, const SaveOptions& options, const std::string& path,
                         std::vector<std::string>& warnings) {
  const GltfSource& source = *doc.gltf;
  std::vector<PlannedMesh> planned = plan_meshes(doc, options, path, warnings);
  keep_every_sculpt(doc, planned);
  EditedScene scene;
  tinygltf::Model& model = scene.model;
  model = source.model;
  scene.before = source.as_read ? *source.as_read : without_buffer_data(model);
  add_split_meshes(model, source, planned);
  for (auto& buffer : model.buffers) buffer.uri.clear();  // every buffer is embedded
  if (model.buffers.empty()) model.buffers.emplace_back();
  BufferBuilder builder(model, 0);
  const WorldNormals normals = options.normal_deltas ? world_normals(doc) : WorldNormals{};
  // Split-off meshes first: they take new accessors, and the mesh they share data with keeps its own.
  for (auto it = planned.rbegin(); it != planned.rend(); ++it) {
    PlannedMesh& p = *it;
    file_order(p.write);
    write_mesh(model, builder, doc, p.source_mesh, p.model_mesh, p.write, options.normal_deltas ? &normals : nullptr,
               options, path);
  }
  with_modes(model);
  rebase_image_uris(model, source.folder, path);
  drop_replaced_data(source.model, model, source.compressed_views);  // what the write replaced
  return scene;
}

// tinygltf's serialisation of a model (.glb or .gltf bytes).
std::string serialise(const tinygltf::Model& model, bool binary, const std::string& path) {
  tinygltf::TinyGLTF writer;
  writer.SetImageWriter(keep_image_uri, nullptr);
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary))
    throw Error(path, "could not serialise the glTF scene");
  return out.str();
}

nlohmann::json parse_json(std::string_view text, const std::string& path) {
  auto json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) throw Error(path, "could not serialise the glTF scene");
  return json;
}

// The JSON tinygltf writes for a .glb of `model` (parsed), and the binary chunk's data taken out
// of the model's first buffer rather than copied: tinygltf serialises the model without it, and
// the buffer's byteLength is put back.
struct GlbParts {
  nlohmann::json json;
  std::vector<unsigned char> binary;
};

GlbParts serialise_glb(tinygltf::Model& model, const std::string& path) {
  GlbParts parts;
  const bool has_binary_chunk = !model.buffers.empty() && model.buffers[0].uri.empty();
  if (has_binary_chunk) parts.binary.swap(model.buffers[0].data);
  const std::string glb = serialise(model, true, path);
  parts.json = parse_json(split_gltf(glb, path).json, path);
  if (has_binary_chunk) parts.json["buffers"][0]["byteLength"] = parts.binary.size();
  return parts;
}

// The written scene's JSON (`written`) with everything the write did not change as the input
// file had it.
std::string kept_json(const GltfSource& source, tinygltf::Model before, const nlohmann::json& written, bool binary,
                      const std::string& path) {
  with_modes(before);
  auto input = nlohmann::json::parse(source.json, nullptr, false);
  if (input.is_discarded()) return binary ? written.dump() : written.dump(2);
  forget_view_compression(input);  // the written views hold the decoded data
  const std::string before_glb = serialise(before, binary, path);
  const auto out = keep_input_json(input, parse_json(split_gltf(before_glb, path).json, path), written);
  return binary ? out.dump() : out.dump(2);
}

bool keeps_scene(const Document& doc) {
  if (!doc.gltf || doc.gltf->primitives.empty()) return false;
  for (const auto& layout : doc.gltf->primitives)
    for (int v : layout.to_document)
      if (v >= doc.num_vertices()) return false;
  for (const auto& part : doc.gltf->parts)
    if (part.first_vertex + part.vertex_count > doc.num_vertices()) return false;
  return true;
}

}  // namespace

std::vector<std::string_view> GltfFileBytes::pieces() const {
  return {head, {reinterpret_cast<const char*>(binary.data()), binary.size()}, tail};
}

GltfFileBytes format_gltf(const Document& doc, bool binary, const SaveOptions& options, const std::string& path,
                          std::vector<std::string>& warnings) {
  if (!keeps_scene(doc)) {
    tinygltf::Model model = fresh_scene(doc, options);
    if (!binary) return {serialise(model, false, path), {}, {}};
    GlbParts glb = serialise_glb(model, path);
    GlbFrame frame = glb_frame(glb.json.dump(), glb.binary.size());
    return {std::move(frame.head), std::move(glb.binary), std::move(frame.tail)};
  }
  EditedScene scene = edited_scene(doc, options, path, warnings);
  if (!binary) {
    const std::string text = serialise(scene.model, false, path);
    return {kept_json(*doc.gltf, std::move(scene.before), parse_json(text, path), false, path), {}, {}};
  }
  GlbParts glb = serialise_glb(scene.model, path);
  GlbFrame frame = glb_frame(kept_json(*doc.gltf, std::move(scene.before), glb.json, true, path), glb.binary.size());
  return {std::move(frame.head), std::move(glb.binary), std::move(frame.tail)};
}

}  // namespace sk
