// Linear blend skinning of a document read from glTF: its skins (joints, inverse bind matrices,
// any number of JOINTS_n/WEIGHTS_n sets) mapped to the welded document vertices.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/mesh/document.h"

namespace sk {

// Per vertex, the blend that poses it: posed = Σ weight · skinning[transform] · [x; 1].
struct Rig {
  struct Transform {
    int node = -1;  // a skin joint, or the node of a rigid mesh instance; −1: never moves
    // Inverse bind matrix (document → joint), or the inverse of the rigid instance's read world.
    Eigen::Matrix4d offset = Eigen::Matrix4d::Identity();
  };
  std::vector<Transform> transforms;
  std::vector<int> first;  // per vertex, its influences [first[v], first[v + 1]); n + 1 entries
  std::vector<int> transform;
  std::vector<double> weight;
  std::vector<int> joint_nodes;  // every joint node of the skins used, ascending
};

// A vertex's blended skinning matrix: posed = linear · x + shift.
struct BlendedMatrix {
  Eigen::Matrix3d linear;
  Eigen::Vector3d shift;
};

// The posed position of x under blend b (what skin_positions computes).
inline Eigen::Vector3d apply_blend(const BlendedMatrix& b, const Eigen::Vector3d& x) { return b.linear * x + b.shift; }

// Inputs: document read from glTF. Output: its rig; the vertices of skinned mesh instances take
// their skin's joints, the others follow their node rigidly. Throws sk::Error(doc.path, …) when
// no mesh instance has a skin, or on malformed skins or weights.
Rig read_rig(const Document& doc);

// Inputs: rig, per rig transform its matrix (world(node) · offset; identity at the bind pose),
// shape (n×3, document space). Output: the skinned positions (n×3), Σ weight · (matrix · [x; 1]).
// Parallel over vertices.
Positions skin_positions(const Rig& rig, const std::vector<Eigen::Matrix4d>& skinning, const Positions& shape);

// The same blend as one matrix per vertex (what the corrective inversion inverts).
std::vector<BlendedMatrix> blended_matrices(const Rig& rig, const std::vector<Eigen::Matrix4d>& skinning);

}  // namespace sk
