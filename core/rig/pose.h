// A pose of a skinned glTF document: an animation at a time, or the bind pose; its skinning
// matrices, morph weights and the posed mesh (morph targets applied before skinning).
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/document.h"
#include "core/rig/animation.h"
#include "core/rig/skin.h"

namespace sk {

// An animation and a time in seconds; an empty animation is the bind pose.
struct PoseSpec {
  std::string animation;
  double time = 0;
};

// Inputs: "NAME@SECONDS" or "bind". Output: the spec. Throws sk::Error("--pose", …) otherwise.
PoseSpec parse_pose_spec(const std::string& text);

// "NAME@SECONDS" or "bind", as parse_pose_spec reads it back.
std::string pose_label(const PoseSpec& spec);

struct AnimationInfo {
  std::string name;
  double first = 0, last = 0;  // key times, seconds
};

// The animations of a document read from glTF, in file order (none for other documents).
std::vector<AnimationInfo> document_animations(const Document& doc);

struct Pose {
  PoseSpec spec;
  ScenePose scene;                           // every node's transform and weights at that time
  std::vector<Eigen::Matrix4d> skinning;     // per rig transform
  std::vector<std::vector<double>> weights;  // per document sculpt and part: its morph weight
};

// Inputs: document read from glTF, its rig, the spec. Output: the pose. Throws sk::Error(doc.path,
// …) for an animation the file does not have or a time outside its keys.
Pose evaluate_pose(const Document& doc, const Rig& rig, const PoseSpec& spec);

// Sets the morph weight of sculpt `name` to `weight` on every part (a weight "as given" instead of
// the file's at that time). Throws sk::Error(doc.path, …) if the document has no such sculpt.
void set_shape_weight(const Document& doc, Pose& pose, const std::string& name, double weight);

// The shape the pose skins: rest + Σ weight · (sculpt − rest), per part with that part's weights.
Positions morphed_shape(const Document& doc, const Pose& pose);

// Per vertex, the blend the pose skins it with; the identity at the bind pose (there the posed
// mesh is the shape itself, whatever the rounding of the weights' sum).
std::vector<BlendedMatrix> pose_blends(const Rig& rig, const Pose& pose);

// The posed mesh: the morphed shape skinned (skin_positions; the shape itself at the bind pose).
Positions posed_positions(const Document& doc, const Rig& rig, const Pose& pose);

}  // namespace sk
