#include "core/io/gltf.h"
#include "core/io/gltf/source.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/base/error.h"
#include "core/io/gltf/accessor.h"
#include "core/io/gltf/compact.h"
#include "core/io/gltf/quads.h"
#include "core/io/gltf.h"

namespace sk {
namespace {

namespace fs = std::filesystem;

// Appends tightly packed views and accessors to one buffer of the model.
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
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  // VEC3 float accessor with min/max; sparse when asked and when it saves space.
  int add_vec3(const std::vector<float>& xyz, const std::string& name, bool try_sparse) {
    tinygltf::Accessor accessor;
    accessor.name = name;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.type = TINYGLTF_TYPE_VEC3;
    accessor.count = xyz.size() / 3;
    accessor.minValues.assign(3, 0.0);
    accessor.maxValues.assign(3, 0.0);
    for (int c = 0; c < 3; ++c) {
      accessor.minValues[c] = accessor.maxValues[c] = xyz.empty() ? 0.0 : xyz[c];
      for (size_t i = c; i < xyz.size(); i += 3) {
        accessor.minValues[c] = std::min<double>(accessor.minValues[c], xyz[i]);
        accessor.maxValues[c] = std::max<double>(accessor.maxValues[c], xyz[i]);
      }
    }
    std::vector<uint32_t> moved;
    if (try_sparse)
      for (size_t i = 0; i < accessor.count; ++i)
        if (xyz[3 * i] != 0.0f || xyz[3 * i + 1] != 0.0f || xyz[3 * i + 2] != 0.0f)
          moved.push_back(static_cast<uint32_t>(i));
    if (try_sparse && moved.size() * 16 < accessor.count * 12 / 2) {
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
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int add_indices(const std::vector<uint32_t>& indices) {
    tinygltf::Accessor accessor;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.type = TINYGLTF_TYPE_SCALAR;
    accessor.count = indices.size();
    accessor.bufferView = add_view(indices.data(), indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
  int buffer_;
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

struct ShapeDeltas {
  std::vector<Positions> position;  // per sculpt: sculpt − rest, in float steps of the rest
  std::vector<Positions> normal;    // per sculpt, when normal deltas are asked for
  Positions rest_normals;           // when normal deltas are asked for
};

ShapeDeltas shape_deltas(const Document& doc, bool normals) {
  ShapeDeltas deltas;
  // Deltas between the float shapes the file stands for: a vertex a sculpt leaves alone gets
  // an exact zero (sparse-friendly), and float rest + delta reproduces the float sculpt.
  const Positions rest_f = doc.rest.cast<float>().cast<double>();
  if (normals) deltas.rest_normals = vertex_normals(*doc.topology, doc.rest);
  for (const Sculpt& sculpt : doc.sculpts) {
    deltas.position.push_back(sculpt.positions.cast<float>().cast<double>() - rest_f);
    if (normals)
      deltas.normal.push_back(vertex_normals(*doc.topology, sculpt.positions) - deltas.rest_normals);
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
    target["POSITION"] = builder.add_vec3(in_layout(deltas.position[s], to_document, nullptr),
                                          doc.sculpts[s].name, sparse);
    if (has_normals && !deltas.normal.empty())
      target["NORMAL"] = builder.add_vec3(in_layout(deltas.normal[s], to_document, nullptr),
                                          doc.sculpts[s].name + "_normal", sparse);
    targets.push_back(std::move(target));
  }
  return targets;
}

tinygltf::Model fresh_scene(const Document& doc, const SaveOptions& options) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "sculptkit";
  model.buffers.emplace_back();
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
  model.extensionsUsed.push_back("FB_ngon_encoding");

  tinygltf::Mesh mesh;
  const std::string stem = doc.path.empty() ? "sculptkit" : fs::path(doc.path).stem().string();
  mesh.name = stem;
  mesh.primitives.push_back(prim);
  mesh.weights.assign(doc.sculpts.size(), 0.0);
  tinygltf::Value::Object extras;
  extras["targetNames"] = names_value(doc);
  extras[kDocumentLayoutKey] = tinygltf::Value(true);
  if (!rotated.empty()) {
    tinygltf::Value::Array list;
    for (int f : rotated) list.emplace_back(f);
    extras[kRotatedFacesKey] = tinygltf::Value(list);
  }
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
  return model;
}

// Morph-weight animations of a mesh whose target list changed no longer fit: drop them.
void drop_weight_channels(tinygltf::Model& model, int mesh) {
  for (auto& animation : model.animations) {
    auto& channels = animation.channels;
    channels.erase(std::remove_if(channels.begin(), channels.end(),
                                  [&](const tinygltf::AnimationChannel& c) {
                                    return c.target_path == "weights" && c.target_node >= 0 &&
                                           c.target_node < static_cast<int>(model.nodes.size()) &&
                                           model.nodes[c.target_node].mesh == mesh;
                                  }),
                   channels.end());
  }
  model.animations.erase(std::remove_if(model.animations.begin(), model.animations.end(),
                                        [](const tinygltf::Animation& a) { return a.channels.empty(); }),
                         model.animations.end());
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

void add_zero_targets(BufferBuilder& builder, const tinygltf::Model& model, tinygltf::Primitive& prim,
                      const std::vector<std::string>& names) {
  prim.targets.clear();
  auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end() || position->second < 0 ||
      position->second >= static_cast<int>(model.accessors.size()) ||
      model.accessors[position->second].count > static_cast<size_t>(kMaxAccessorCount))
    return;
  const std::vector<float> zeros(3 * model.accessors[position->second].count, 0.0f);
  for (const std::string& name : names) prim.targets.push_back({{"POSITION", builder.add_vec3(zeros, name, true)}});
}

tinygltf::Model edited_scene(const Document& doc, const SaveOptions& options, const std::string& path) {
  const GltfSource& source = *doc.gltf;
  tinygltf::Model model = source.model;
  for (auto& buffer : model.buffers) buffer.uri.clear();  // every buffer is embedded
  if (model.buffers.empty()) model.buffers.emplace_back();
  BufferBuilder builder(model, 0);
  const ShapeDeltas deltas = shape_deltas(doc, options.normal_deltas);
  std::vector<std::string> names;
  for (const Sculpt& s : doc.sculpts) names.push_back(s.name);

  std::set<int> meshes;
  for (const GltfPrimitiveLayout& layout : source.primitives) {
    tinygltf::Primitive& prim = model.meshes[layout.mesh].primitives[layout.primitive];
    prim.attributes["POSITION"] = builder.add_vec3(
        in_layout(doc.rest, layout.to_document, &layout.file_positions), "", false);
    prim.targets = add_targets(builder, doc, deltas, layout.to_document, options.sparse,
                               prim.attributes.count("NORMAL") > 0);
    meshes.insert(layout.mesh);
  }
  for (int m : meshes) {
    tinygltf::Mesh& mesh = model.meshes[m];
    // glTF needs the same number of targets on every primitive of a mesh: the point and line
    // primitives the document skipped get zero targets (sparse, one zero entry each).
    for (auto& prim : mesh.primitives)
      if (prim.targets.size() != doc.sculpts.size()) add_zero_targets(builder, model, prim, names);
    mesh.weights.assign(doc.sculpts.size(), 0.0);
    tinygltf::Value::Object extras;
    if (mesh.extras.IsObject()) extras = mesh.extras.Get<tinygltf::Value::Object>();
    extras["targetNames"] = names_value(doc);
    mesh.extras = tinygltf::Value(extras);
    if (source.target_names[m] != names) drop_weight_channels(model, m);
  }
  for (auto& mesh : model.meshes)
    for (auto& prim : mesh.primitives)
      if (prim.mode < 0) prim.mode = TINYGLTF_MODE_TRIANGLES;
  rebase_image_uris(model, source.folder, path);
  drop_unused_data(model);  // the replaced POSITION and target data
  return model;
}

bool keep_image_uri(const std::string*, const std::string*, const tinygltf::Image*, bool,
                    std::string*, void*) {
  return false;  // images were never decoded: tinygltf keeps their URI or buffer view
}

}  // namespace

std::string format_gltf(const Document& doc, bool binary, const SaveOptions& options,
                        const std::string& path) {
  const bool keep_scene = doc.gltf && !doc.gltf->primitives.empty() && [&] {
    for (const auto& layout : doc.gltf->primitives)
      for (int v : layout.to_document)
        if (v >= doc.num_vertices()) return false;
    return true;
  }();
  const tinygltf::Model model = keep_scene ? edited_scene(doc, options, path) : fresh_scene(doc, options);
  tinygltf::TinyGLTF writer;
  writer.SetImageWriter(keep_image_uri, nullptr);
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary))
    throw Error(path, "could not serialise the glTF scene");
  return out.str();
}

}  // namespace sk
