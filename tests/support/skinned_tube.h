// A small skinned glTF character for the rig tests, written as .gltf + .bin: a tube along +x
// (quads as triangle pairs), joints "root" (at the origin) → "elbow" (at x = elbow) → "forearm"
// (on the elbow), weights blending root→elbow around the elbow, the elbow's weight split over
// elbow in JOINTS_0 and forearm in JOINTS_1, a morph target "Swell" at a default weight, and an
// animation "Bend" turning the elbow about +z from 0° at 0 s to `bend_degrees` at 1 s. A valid
// glTF (the Khronos validator reports no error) unless `repeated_joint`.
#pragma once
#include <string>

#include <Eigen/Core>

namespace sk::test {

struct SkinnedTube {
  int rings = 9, segments = 8;
  double length = 2, radius = 0.2, elbow = 1, blend = 0.3;  // blend: half-width of the weight ramp
  double bend_degrees = 90;
  std::string interpolation = "LINEAR";
  double swell_weight = 0.25;
  bool skinned = true;  // false: the same file without skin, joints and weights
  // true: no forearm, the elbow itself in JOINTS_1 as well (invalid glTF, as some exporters write)
  bool repeated_joint = false;
};

// Rest position of tube vertex v (ring-major), in the file's space.
Eigen::Vector3d tube_vertex(const SkinnedTube& tube, int v);
// Weight of the elbow joint at rest position x (the root gets 1 − it).
double tube_elbow_weight(const SkinnedTube& tube, const Eigen::Vector3d& x);
// The "Swell" target's delta at rest position x.
Eigen::Vector3d tube_swell(const SkinnedTube& tube, const Eigen::Vector3d& x);

// Writes `name`.gltf and `name`.bin into `dir`; returns the .gltf path.
std::string write_skinned_tube(const std::string& dir, const std::string& name, const SkinnedTube& tube = {});

}  // namespace sk::test
