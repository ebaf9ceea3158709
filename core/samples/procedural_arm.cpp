#include "core/samples/procedural_arm.h"

#include <algorithm>
#include <cmath>

namespace sk {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kCapRings = 4;          // shrinking loops that round off each end before the pole
constexpr double kTorsoLength = 8.0;  // part of the shoulder/torso modelled before the joint

double smoothstep(double edge0, double edge1, double x) {
  double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Radius of the arm at model-space position x along it: wide deltoid, narrowing forearm.
double radius_at(const ArmParams& p, double x) {
  const double elbow = p.upper_length, wrist = p.upper_length + p.fore_length;
  double scale;
  if (x < 0) scale = 1.45;
  else if (x < elbow) scale = 1.45 - 0.45 * smoothstep(0, elbow, x);
  else scale = 1.0 - 0.3 * smoothstep(elbow, wrist, x);
  return p.radius * p.thickness * scale;
}

// Bone weights (torso, upper arm, forearm) blended smoothly across each joint.
Eigen::Vector3d bone_weights(const ArmParams& p, double x) {
  const double zone = 0.9 * p.radius;
  double upper = smoothstep(-zone, zone, x);
  double fore = smoothstep(p.upper_length - zone, p.upper_length + zone, x);
  return {1 - upper, upper - fore, fore};
}

struct Loop {
  double x, radius;
};

// Model-space loops from the shoulder pole to the wrist pole (poles excluded).
std::vector<Loop> make_loops(const ArmParams& p) {
  const double start = -kTorsoLength, end = p.upper_length + p.fore_length;
  std::vector<Loop> loops;
  const double r0 = radius_at(p, start), r1 = radius_at(p, end);
  for (int k = kCapRings; k >= 1; --k) {  // shoulder cap, outermost first
    double a = 0.5 * kPi * k / (kCapRings + 1);
    loops.push_back({start - 0.6 * r0 * std::sin(a), r0 * std::cos(a)});
  }
  for (int i = 0; i < p.rings; ++i) {
    double x = start + (end - start) * i / (p.rings - 1);
    loops.push_back({x, radius_at(p, x)});
  }
  for (int k = 1; k <= kCapRings; ++k) {  // wrist cap
    double a = 0.5 * kPi * k / (kCapRings + 1);
    loops.push_back({end + 0.6 * r1 * std::sin(a), r1 * std::cos(a)});
  }
  return loops;
}

Eigen::Matrix3d rotation_about(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::AngleAxisd(degrees * kPi / 180.0, axis.normalized()).toRotationMatrix();
}

}  // namespace

Arm make_arm(const ArmParams& params) {
  const ArmParams& p = params;
  const std::vector<Loop> loops = make_loops(p);
  const int nloops = static_cast<int>(loops.size()), seg = p.segments;
  const int shoulder_pole = nloops * seg, wrist_pole = shoulder_pole + 1;

  Positions model(nloops * seg + 2, 3);
  std::vector<double> along(model.rows());
  for (int i = 0; i < nloops; ++i)
    for (int j = 0; j < seg; ++j) {
      double theta = 2 * kPi * j / seg;
      // Slightly flattened cross-section, as real arms are.
      model.row(i * seg + j) << loops[i].x, loops[i].radius * std::cos(theta),
          0.85 * loops[i].radius * std::sin(theta);
      along[i * seg + j] = loops[i].x;
    }
  const double start = -kTorsoLength, end = p.upper_length + p.fore_length;
  model.row(shoulder_pole) << start - 0.6 * radius_at(p, start), 0, 0;
  model.row(wrist_pole) << end + 0.6 * radius_at(p, end), 0, 0;
  along[shoulder_pole] = model(shoulder_pole, 0);
  along[wrist_pole] = model(wrist_pole, 0);

  std::vector<std::vector<int>> faces;
  auto at = [seg](int i, int j) { return i * seg + (j % seg); };
  for (int i = 0; i + 1 < nloops; ++i)  // outward: (+θ) then (+x)
    for (int j = 0; j < seg; ++j) faces.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
  for (int j = 0; j < seg; ++j) {
    faces.push_back({shoulder_pole, at(0, j + 1), at(0, j)});
    faces.push_back({wrist_pole, at(nloops - 1, j), at(nloops - 1, j + 1)});
  }

  Arm arm;
  arm.params = p;
  arm.rest.positions = (model * p.orientation.transpose()).rowwise() + p.origin.transpose();
  arm.rest.topology = std::make_shared<Topology>(static_cast<int>(model.rows()), faces, "procedural arm");
  arm.weights.resize(model.rows());
  for (int v = 0; v < model.rows(); ++v) arm.weights[v] = bone_weights(p, along[v]);
  arm.shoulder_joint = p.origin;
  arm.elbow_joint = p.orientation * Eigen::Vector3d(p.upper_length, 0, 0) + p.origin;
  arm.bend_axis = p.orientation * Eigen::Vector3d::UnitZ();
  return arm;
}

Positions pose_arm(const Arm& arm, double elbow_degrees, double shoulder_degrees) {
  // Bone transforms x ↦ R x + t. Torso is the identity; the forearm is a child of the upper arm.
  const Eigen::Matrix3d R_upper = rotation_about(arm.bend_axis, shoulder_degrees);
  const Eigen::Vector3d t_upper = arm.shoulder_joint - R_upper * arm.shoulder_joint;
  const Eigen::Matrix3d R_elbow = rotation_about(arm.bend_axis, elbow_degrees);
  const Eigen::Matrix3d R_fore = R_upper * R_elbow;
  const Eigen::Vector3d t_fore = R_upper * (arm.elbow_joint - R_elbow * arm.elbow_joint) + t_upper;

  const Positions& rest = arm.rest.positions;
  Positions posed(rest.rows(), 3);
  for (int v = 0; v < rest.rows(); ++v) {
    const Eigen::Vector3d x = rest.row(v).transpose();
    const Eigen::Vector3d& w = arm.weights[v];
    posed.row(v) = (w[0] * x + w[1] * (R_upper * x + t_upper) + w[2] * (R_fore * x + t_fore)).transpose();
  }
  return posed;
}

Document make_sample_document(const ArmParams& params) {
  const Arm arm = make_arm(params);
  Document doc;
  doc.topology = arm.rest.topology;
  doc.rest = arm.rest.positions;
  doc.add_sculpt("elbow_bend_90", pose_arm(arm, 90, 0));
  doc.add_sculpt("elbow_bend_135", pose_arm(arm, 135, 0));
  doc.add_sculpt("shoulder_raise_60", pose_arm(arm, 0, 60));
  doc.add_sculpt("elbow_bend_90_shoulder_45", pose_arm(arm, 90, 45));
  return doc;
}

ArmParams sample_target_params(const ArmParams& source) {
  ArmParams target = source;
  target.upper_length *= 0.85;
  target.fore_length *= 0.9;
  target.thickness = 1.35;
  target.orientation = Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return target;
}

Document make_sample_target_document(const ArmParams& source) {
  const Arm arm = make_arm(sample_target_params(source));
  Document doc;
  doc.topology = arm.rest.topology;
  doc.rest = arm.rest.positions;
  return doc;
}

}  // namespace sk
