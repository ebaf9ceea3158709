#include "core/rig/skin.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include "core/base/error.h"
#include "core/io/gltf/accessor.h"
#include "core/io/gltf/source.h"
#include "core/numerics/parallel.h"

namespace sk {
namespace {

using Influences = std::vector<std::vector<std::pair<int, double>>>;  // per vertex

// The skin's inverse bind matrices (column-major floats, 16 per joint). read_accessor reads vertex
// data only, so this one MAT4 accessor is bounds-checked here.
std::vector<double> read_inverse_bind(const tinygltf::Model& model, int a, size_t joints, const std::string& where) {
  const std::string what = "inverse bind matrices (accessor " + std::to_string(a) + ") ";
  if (a >= static_cast<int>(model.accessors.size())) throw Error(where, what + "do not exist");
  const tinygltf::Accessor& accessor = model.accessors[a];
  if (accessor.type != TINYGLTF_TYPE_MAT4 || accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT ||
      accessor.count != joints || accessor.sparse.isSparse)
    throw Error(where, what + "are not one float MAT4 per joint");
  const int v = accessor.bufferView;
  if (v < 0 || v >= static_cast<int>(model.bufferViews.size())) throw Error(where, what + "have no buffer view");
  const tinygltf::BufferView& view = model.bufferViews[v];
  const size_t stride = view.byteStride ? view.byteStride : 64;
  const size_t start = view.byteOffset + accessor.byteOffset, span = joints ? stride * (joints - 1) + 64 : 0;
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size()) || stride < 64 ||
      accessor.byteOffset + span > view.byteLength || start + span > model.buffers[view.buffer].data.size())
    throw Error(where, what + "reach outside their buffer");
  std::vector<double> values(16 * joints);
  for (size_t j = 0; j < joints; ++j)
    for (size_t k = 0; k < 16; ++k) {
      float f;
      std::memcpy(&f, model.buffers[view.buffer].data.data() + start + j * stride + 4 * k, 4);
      values[16 * j + k] = f;
    }
  return values;
}

// First transform of each skin, adding its joints to the rig when first met.
int add_skin(Rig& rig, const tinygltf::Model& model, int s, const std::string& path) {
  const tinygltf::Skin& skin = model.skins[s];
  const std::string where = path + ": skin " + std::to_string(s);
  const int first = static_cast<int>(rig.transforms.size());
  std::vector<double> inverse_bind;
  if (skin.inverseBindMatrices >= 0)
    inverse_bind = read_inverse_bind(model, skin.inverseBindMatrices, skin.joints.size(), where);
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    const int node = skin.joints[j];
    if (node < 0 || node >= static_cast<int>(model.nodes.size()))
      throw Error(where, "joint " + std::to_string(j) + " is missing node " + std::to_string(node));
    Rig::Transform t{node, Eigen::Matrix4d::Identity()};
    if (!inverse_bind.empty())  // column-major, like every glTF matrix
      t.offset = Eigen::Map<const Eigen::Matrix4d>(inverse_bind.data() + 16 * j);
    rig.transforms.push_back(t);
    rig.joint_nodes.push_back(node);
  }
  return first;
}

// The influence sets JOINTS_k/WEIGHTS_k of one primitive, k = 0, 1, … while both exist.
void add_primitive_influences(const tinygltf::Model& model, const GltfPrimitiveLayout& layout, int first_joint,
                              int joint_count, Influences& out, std::vector<char>& seen, const std::string& path) {
  const tinygltf::Primitive& prim = model.meshes[layout.mesh].primitives[layout.primitive];
  const std::string where = path + ": mesh " + std::to_string(layout.mesh) + " primitive " + std::to_string(layout.primitive);
  const size_t count = layout.to_document.size();
  std::vector<std::vector<std::pair<int, double>>> local(count);
  for (int k = 0;; ++k) {
    const auto joints = prim.attributes.find("JOINTS_" + std::to_string(k));
    const auto weights = prim.attributes.find("WEIGHTS_" + std::to_string(k));
    if (joints == prim.attributes.end() || weights == prim.attributes.end()) break;
    const AccessorValues j = read_accessor(model, joints->second, where);
    const AccessorValues w = read_accessor(model, weights->second, where);
    if (j.count != static_cast<int>(count) || w.count != j.count || j.components != 4 || w.components != 4)
      throw Error(where, "JOINTS_" + std::to_string(k) + "/WEIGHTS_" + std::to_string(k) +
                             " are not one VEC4 per vertex");
    for (size_t i = 0; i < count; ++i)
      for (size_t c = 0; c < 4; ++c) {
        const double weight = w.values[4 * i + c];
        if (weight == 0) continue;
        const double joint = j.values[4 * i + c];
        if (!(joint >= 0 && joint < joint_count))
          throw Error(where, "vertex " + std::to_string(i) + " names joint " + std::to_string(joint) +
                                 " of a skin with " + std::to_string(joint_count));
        local[i].push_back({first_joint + static_cast<int>(joint), weight});
      }
  }
  for (size_t i = 0; i < count; ++i) {
    const int v = layout.to_document[i];
    if (v < 0 || seen[v]) continue;  // welded copies carry the same weights: the first one counts
    seen[v] = 1;
    out[v] = std::move(local[i]);
  }
}

}  // namespace

Rig read_rig(const Document& doc) {
  if (!doc.gltf) throw Error(doc.path, "has no skin (not a glTF file)");
  const GltfSource& source = *doc.gltf;
  const tinygltf::Model& model = source.model;
  Rig rig;
  Influences influences(static_cast<size_t>(doc.num_vertices()));
  std::vector<char> seen(influences.size(), 0);
  std::vector<int> skin_first(model.skins.size(), -1);
  bool skinned = false;
  for (size_t p = 0; p < source.parts.size(); ++p) {
    const GltfPart& part = source.parts[p];
    const int s = part.node >= 0 ? model.nodes[part.node].skin : -1;
    if (s >= static_cast<int>(model.skins.size()))
      throw Error(doc.path, "node " + std::to_string(part.node) + " refers to missing skin " + std::to_string(s));
    if (s < 0) {  // a rigid mesh instance: its node's current world over the one it was read with
      rig.transforms.push_back({part.node, part.world.inverse()});
      for (int v = part.first_vertex; v < part.first_vertex + part.vertex_count; ++v)
        influences[v] = {{static_cast<int>(rig.transforms.size()) - 1, 1.0}};
      continue;
    }
    skinned = true;
    if (skin_first[s] < 0) skin_first[s] = add_skin(rig, model, s, doc.path);
    for (const GltfPrimitiveLayout& layout : source.primitives)
      if (layout.part == static_cast<int>(p))
        add_primitive_influences(model, layout, skin_first[s], static_cast<int>(model.skins[s].joints.size()),
                                 influences, seen, doc.path);
  }
  if (!skinned) throw Error(doc.path, "has no skinned mesh (no node with a skin shows a mesh)");
  std::sort(rig.joint_nodes.begin(), rig.joint_nodes.end());
  rig.joint_nodes.erase(std::unique(rig.joint_nodes.begin(), rig.joint_nodes.end()), rig.joint_nodes.end());
  rig.first.push_back(0);
  for (const auto& list : influences) {
    for (const auto& [t, w] : list) {
      rig.transform.push_back(t);
      rig.weight.push_back(w);
    }
    rig.first.push_back(static_cast<int>(rig.transform.size()));
  }
  return rig;
}

namespace {

// The top three rows of a skinning matrix: the affine part a blend accumulates. Row-major and
// fixed-size, so the weighted sum of a vertex's influences runs in SIMD packets.
using Affine = Eigen::Matrix<double, 3, 4, Eigen::RowMajor>;

std::vector<Affine> affine_parts(const std::vector<Eigen::Matrix4d>& skinning) {
  std::vector<Affine> parts(skinning.size());
  for (size_t t = 0; t < skinning.size(); ++t) parts[t] = skinning[t].topRows<3>();
  return parts;
}

// Calls visit(v, blend) for every vertex v < n in parallel, blend = Σ weight · affine part: the
// one rule behind both skin_positions and blended_matrices (a template, so the blend stays in
// registers inside each caller's loop).
template <class Visit>
void for_each_blend(const Rig& rig, const std::vector<Eigen::Matrix4d>& skinning, int n, const Visit& visit) {
  const std::vector<Affine> parts = affine_parts(skinning);
  parallel_for(n, 0, 4096, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      Affine m = Affine::Zero();
      for (int k = rig.first[v]; k < rig.first[v + 1]; ++k) m.noalias() += rig.weight[k] * parts[rig.transform[k]];
      visit(v, m);
    }
  });
}

}  // namespace

std::vector<BlendedMatrix> blended_matrices(const Rig& rig, const std::vector<Eigen::Matrix4d>& skinning) {
  const int n = static_cast<int>(rig.first.size()) - 1;
  std::vector<BlendedMatrix> blended(static_cast<size_t>(n));
  for_each_blend(rig, skinning, n, [&](int v, const Affine& m) { blended[v] = {m.leftCols<3>(), m.col(3)}; });
  return blended;
}

Positions skin_positions(const Rig& rig, const std::vector<Eigen::Matrix4d>& skinning, const Positions& shape) {
  Positions posed(shape.rows(), 3);
  for_each_blend(rig, skinning, static_cast<int>(shape.rows()), [&](int v, const Affine& m) {
    const Eigen::Vector3d x = shape.row(v).transpose();
    posed.row(v) = (m.leftCols<3>() * x + m.col(3)).transpose();
  });
  return posed;
}

}  // namespace sk
