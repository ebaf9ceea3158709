#include "tests/support/test_meshes.h"

#include <random>

#include "core/mesh/primitives.h"

namespace sk::test {

Mesh make_planar_mixed_patch() {
  const Mesh grid = make_quad_grid(4, 3);
  const int row = 5;
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < grid.topology->num_faces(); ++f) {
    auto v = grid.topology->face(f);
    if (f == 0) {
      faces.push_back({v[0], v[1], v[2]});
      faces.push_back({v[0], v[2], v[3]});
    } else if (f == 6) {
      const int a = v[0];
      faces.push_back({a, a + 1, a + 2, a + 2 + row, a + 1 + row, a + row});
    } else if (f != 7) {
      faces.push_back({v.begin(), v.end()});
    }
  }
  return {std::make_shared<Topology>(grid.topology->num_vertices(), faces), grid.positions};
}

std::vector<std::vector<int>> faces_of(const Topology& t, int offset) {
  std::vector<std::vector<int>> faces;
  faces.reserve(static_cast<size_t>(t.num_faces()));
  for (int f = 0; f < t.num_faces(); ++f) {
    faces.emplace_back(t.face(f).begin(), t.face(f).end());
    for (int& v : faces.back()) v += offset;
  }
  return faces;
}

VertexWeights ball_selection(const Positions& x, const Eigen::Vector3d& centre, double radius) {
  VertexWeights w = VertexWeights::Zero(x.rows());
  for (int v = 0; v < x.rows(); ++v)
    if ((x.row(v).transpose() - centre).norm() < radius) w(v) = 1.0;
  return w;
}

Positions crumple(const Positions& x, const VertexWeights& selection, double amount, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-amount, amount);
  Positions out = x;
  for (int v = 0; v < x.rows(); ++v)
    if (selection(v) > 0)
      for (int c = 0; c < 3; ++c) out(v, c) += noise(rng);
  return out;
}

Positions jitter(const Positions& x, double amount, unsigned seed) {
  return crumple(x, VertexWeights::Ones(x.rows()), amount, seed);
}

double max_distance(const Positions& a, const Positions& b) {
  return (a - b).rowwise().norm().maxCoeff();
}

}  // namespace sk::test
