// Shared inputs of the symmetry tests: the ICT face with its paired sculpts, an asymmetric
// character made from it, and a small two-part mirrored mesh with quads, triangles and a hexagon.
#pragma once
#include <random>
#include <string>
#include <vector>

#include "core/io/io.h"
#include "core/mesh/mesh.h"
#include "tests/support/test_meshes.h"
#include "tests/support/test_support.h"

namespace sk::test {

inline std::string ict_file(const std::string& stem) { return ict_dir() + "/" + stem + ".obj"; }

// The ICT neutral with the sculpts named by `stems`, in order.
inline Document ict_document(const std::vector<std::string>& stems) {
  std::vector<std::string> paths;
  for (const auto& s : stems) paths.push_back(ict_file(s));
  return load_sculpt_set(ict_file("generic_neutral_mesh"), paths);
}

// RMS over all vertices of ‖a_v − b_v‖.
inline double rms_distance(const Positions& a, const Positions& b) {
  return std::sqrt((a - b).rowwise().squaredNorm().mean());
}

// An asymmetric ICT character: neutral + Σ cᵢ (identityᵢ − neutral) with unequal weights, plus
// uniform noise of `noise` cm on every coordinate of the vertices with x > 0.
inline Positions asymmetric_ict_rest(const Positions& neutral, double noise) {
  const double weights[] = {1.5, -1.0, 0.8, 2.0};
  Positions rest = neutral;
  for (int i = 0; i < 4; ++i)
    rest += weights[i] * (load_document(ict_file("identity00" + std::to_string(i))).rest - neutral);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-noise, noise);
  for (int v = 0; v < rest.rows(); ++v)
    if (neutral(v, 0) > 0)
      for (int c = 0; c < 3; ++c) rest(v, c) += u(rng);
  return rest;
}

// Part A: the mixed patch (quads, a triangle pair, a hexagon), jittered and moved to x > 0.
// Part B: A's mirror image across x = 0 with reversed faces (so both are oriented alike), then
// turned by `angle` about the y axis through its centroid. B's vertex i mirrors A's vertex i.
struct MirroredParts {
  Mesh mesh;
  int part_size = 0;
  Eigen::Matrix3d turn;  // the rotation applied to B
};

inline MirroredParts mirrored_parts(double angle) {
  const Mesh patch = make_planar_mixed_patch();
  MirroredParts p;
  p.part_size = patch.topology->num_vertices();
  const int n = p.part_size;
  Positions a = jitter(patch.positions, 0.05, 3);
  a.col(0).array() += 1.0 - a.col(0).minCoeff();
  Positions b = a;
  b.col(0) *= -1;
  p.turn = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::RowVector3d centre = b.colwise().mean();
  for (int v = 0; v < n; ++v) b.row(v) = (b.row(v) - centre) * p.turn.transpose() + centre;
  std::vector<std::vector<int>> faces = faces_of(*patch.topology);
  for (auto f : faces_of(*patch.topology, n)) faces.emplace_back(f.rbegin(), f.rend());
  p.mesh.topology = std::make_shared<Topology>(2 * n, faces);
  p.mesh.positions.resize(2 * n, 3);
  p.mesh.positions << a, b;
  return p;
}

}  // namespace sk::test
