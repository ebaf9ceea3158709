#include "core/tools/corrective/corrective.h"

#include <Eigen/SVD>
#include <Eigen/SparseCore>
#include <algorithm>
#include <memory>

#include "core/base/error.h"
#include "core/io/gltf/source.h"
#include "core/numerics/sparse_cholesky.h"

namespace sk {
namespace {

// The regularised least squares over the near-singular moved vertices `singular`:
// Σ |L_i d_i − r_i|² + λ Σ_edges |d_i − d_j|² + μ Σ |d_i|², the other vertices' deltas held.
void solve_regularised(const Topology& topology, const std::vector<BlendedMatrix>& blended,
                       const Positions& residual, const std::vector<int>& singular, double lambda,
                       Positions& delta) {
  const int n = static_cast<int>(delta.rows()), m = static_cast<int>(singular.size());
  std::vector<int> slot(static_cast<size_t>(n), -1);
  for (int k = 0; k < m; ++k) slot[singular[k]] = k;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(3 * m, 1);
  std::vector<double> diagonal(static_cast<size_t>(m), 1e-8 * lambda);
  for (const auto& [a, b] : topology.edges())
    for (const auto& [i, j] : {std::pair{a, b}, std::pair{b, a}}) {
      if (slot[i] < 0) continue;
      diagonal[slot[i]] += lambda;
      if (slot[j] < 0)
        rhs.middleRows(3 * slot[i], 3) += lambda * delta.row(j).transpose();
      else if (j < i)
        for (int c = 0; c < 3; ++c) triplets.emplace_back(3 * slot[i] + c, 3 * slot[j] + c, -lambda);
    }
  for (int k = 0; k < m; ++k) {
    const Eigen::Matrix3d& L = blended[singular[k]].linear;
    const Eigen::Matrix3d block = L.transpose() * L + diagonal[k] * Eigen::Matrix3d::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c <= r; ++c) triplets.emplace_back(3 * k + r, 3 * k + c, block(r, c));
    rhs.middleRows(3 * k, 3) += L.transpose() * residual.row(singular[k]).transpose();
  }
  Eigen::SparseMatrix<double> A(3 * m, 3 * m);
  A.setFromTriplets(triplets.begin(), triplets.end());
  SparseCholesky cholesky;
  if (!cholesky.factor(A)) throw Error("corrective", "regularised least squares failed: " + cholesky.failure());
  const Eigen::MatrixXd x = cholesky.solve(rhs);
  for (int k = 0; k < m; ++k) delta.row(singular[k]) = x.middleRows(3 * k, 3).transpose();
}

}  // namespace

Positions invert_skinning(const Topology& topology, const std::vector<BlendedMatrix>& blended,
                          const Positions& base, const Positions& posed, const Positions& fixed,
                          const CorrectiveOptions& options, CorrectiveStats* stats) {
  const int n = static_cast<int>(base.rows());
  const double tolerance = options.static_tolerance * bounding_box_diagonal(fixed);
  Positions residual(n, 3);  // fixed − posed
  std::vector<int> moved;
  for (int v = 0; v < n; ++v) {
    residual.row(v) = fixed.row(v) - posed.row(v);
    const bool same = tolerance > 0 ? residual.row(v).norm() <= tolerance : fixed.row(v) == posed.row(v);
    if (!same) moved.push_back(v);
  }
  std::vector<Eigen::JacobiSVD<Eigen::Matrix3d>> svd;
  double reference = 0;
  for (int v : moved) {
    svd.emplace_back(blended[v].linear, Eigen::ComputeFullU | Eigen::ComputeFullV);
    reference = std::max(reference, svd.back().singularValues()[0]);
  }
  if (!(reference > 0)) reference = 1;  // every moved vertex has a zero blend: all regularised
  Positions delta = Positions::Zero(n, 3);
  std::vector<int> singular;
  std::vector<char> is_singular(static_cast<size_t>(n), 0);
  for (size_t k = 0; k < moved.size(); ++k) {
    const int v = moved[k];
    if (!(svd[k].singularValues()[2] > options.singular_ratio * reference)) {
      singular.push_back(v);
      is_singular[v] = 1;
    } else {
      delta.row(v) = svd[k].solve(Eigen::Vector3d(residual.row(v).transpose())).transpose();
    }
  }
  if (!singular.empty())
    solve_regularised(topology, blended, residual, singular, options.smoothness * reference * reference, delta);
  if (stats) {
    *stats = {static_cast<int>(moved.size()), static_cast<int>(singular.size()), 0, 0};
    for (int v : moved) {
      const double r = (apply_blend(blended[v], (base.row(v) + delta.row(v)).transpose()) - fixed.row(v).transpose()).norm();
      stats->max_residual = std::max(stats->max_residual, r);
      if (!is_singular[v]) stats->max_inverted_residual = std::max(stats->max_inverted_residual, r);
    }
  }
  return delta;
}

Positions corrective_sculpt(const Document& doc, const Rig& rig, const Pose& pose, const Positions& fixed,
                            const CorrectiveOptions& options, CorrectiveStats* stats) {
  if (fixed.rows() != doc.rest.rows())
    throw Error(doc.path, "the posed mesh has " + std::to_string(fixed.rows()) + " vertices, the character " +
                              std::to_string(doc.rest.rows()));
  const Positions base = morphed_shape(doc, pose);
  return doc.rest + invert_skinning(*doc.topology, pose_blends(rig, pose), base, posed_positions(doc, rig, pose),
                                    fixed, options, stats);
}

namespace {

tinygltf::Value numbers(std::initializer_list<double> values) {
  tinygltf::Value::Array list;
  for (double v : values) list.emplace_back(v);
  return tinygltf::Value(list);
}

tinygltf::Value pose_value(const tinygltf::Model& model, const Rig& rig, const Pose& pose) {
  tinygltf::Value::Object joints;
  for (int node : rig.joint_nodes) {
    const NodeTransform& t = pose.scene.nodes[node];
    const std::string& name = model.nodes[node].name;
    const Eigen::Quaterniond q = t.rotation;
    joints[name.empty() ? "node " + std::to_string(node) : name] = tinygltf::Value(tinygltf::Value::Object{
        {"rotation", numbers({q.x(), q.y(), q.z(), q.w()})},
        {"translation", numbers({t.translation.x(), t.translation.y(), t.translation.z()})}});
  }
  tinygltf::Value::Object value;
  value["animation"] = tinygltf::Value(pose.spec.animation.empty() ? std::string("bind") : pose.spec.animation);
  value["time"] = tinygltf::Value(pose.spec.time);
  value["joints"] = tinygltf::Value(joints);
  return tinygltf::Value(value);
}

}  // namespace

void add_corrective(Document& doc, const std::string& name, const Positions& sculpt, const Rig& rig,
                    const Pose& pose) {
  if (doc.find_sculpt(name) >= 0) throw Error(doc.path, "already has a sculpt named '" + name + "'");
  auto source = std::make_shared<GltfSource>(*doc.gltf);
  keep_model_as_read(*source);  // the recorded pose is a change the write must see
  const tinygltf::Value recorded = pose_value(source->model, rig, pose);
  for (const GltfPart& part : source->parts) {
    const auto rows = [&](const Positions& x) { return x.middleRows(part.first_vertex, part.vertex_count); };
    if (part.vertex_count == 0 || (rows(sculpt) - rows(doc.rest)).cwiseAbs().maxCoeff() == 0) continue;
    tinygltf::Value& extras = source->model.meshes[part.mesh].extras;
    tinygltf::Value::Object object = extras.IsObject() ? extras.Get<tinygltf::Value::Object>() : tinygltf::Value::Object{};
    tinygltf::Value::Object poses = object.count(kCorrectivePosesKey) && object[kCorrectivePosesKey].IsObject()
                                        ? object[kCorrectivePosesKey].Get<tinygltf::Value::Object>()
                                        : tinygltf::Value::Object{};
    poses[name] = recorded;
    object[kCorrectivePosesKey] = tinygltf::Value(poses);
    extras = tinygltf::Value(object);
  }
  doc.gltf = std::move(source);
  doc.add_sculpt(name, sculpt);
}

}  // namespace sk
