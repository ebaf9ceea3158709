// A procedural quad-dominant arm + shoulder posed by linear blend skinning (LBS): the sample
// character of the app and the ground truth of the transfer and bandage tests. LBS shows its
// classic collapse ("candy wrapper"/volume loss) at the elbow and shoulder when bent.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/mesh/document.h"
#include "core/mesh/mesh.h"

namespace sk {

struct ArmParams {
  double upper_length = 30.0;   // shoulder → elbow (cm)
  double fore_length = 28.0;    // elbow → wrist
  double radius = 4.5;          // arm radius at the elbow; shoulder is wider, wrist narrower
  double thickness = 1.0;       // radial scale factor (1.5 = a thicker character)
  int rings = 200;              // loops along the arm (excluding the end caps)
  int segments = 64;            // quads around the arm
  // World placement: the arm is modelled along +X from the origin, then rotated and moved.
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

struct Arm {
  Mesh rest;
  // LBS: three bones (shoulder/torso, upper arm, forearm); weights[v] sums to 1.
  std::vector<Eigen::Vector3d> weights;
  Eigen::Vector3d shoulder_joint, elbow_joint;  // world space, rest pose
  Eigen::Vector3d bend_axis;                    // world-space axis the joints bend about
  ArmParams params;
};

// Inputs: parameters. Output: closed quad mesh (rounded caps end in triangle fans at two poles)
// along +X in model space: torso stub, shoulder joint at x = 0, elbow at upper_length, wrist at
// upper_length + fore_length; then placed by orientation/origin. (rings + 8)·segments + 2 vertices.
Arm make_arm(const ArmParams& params);

// LBS pose: elbow bent by elbow_degrees, shoulder raised by shoulder_degrees, both about the arm's
// bend axis (rotating with the character's orientation). Same vertex order as arm.rest.
Positions pose_arm(const Arm& arm, double elbow_degrees, double shoulder_degrees);

// The sample document: rest arm + sculpts "elbow_bend_90", "elbow_bend_135", "shoulder_raise_60",
// "elbow_bend_90_shoulder_45" (all LBS, so they show the collapse riggers fix with Bandage).
Document make_sample_document(const ArmParams& params);

// The transfer demo's target character for a source made with `source`: same connectivity,
// other proportions (shorter, 1.35× thicker) and another world orientation (lying along +Z).
ArmParams sample_target_params(const ArmParams& source);
// Rest-only document of that target.
Document make_sample_target_document(const ArmParams& source);

}  // namespace sk
