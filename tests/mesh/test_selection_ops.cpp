#include "core/mesh/selection_ops.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "core/base/error.h"
#include "core/io/io.h"
#include "core/mesh/primitives.h"
#include "tests/support/test_meshes.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

// Grid centred on x = 0: vertex (i, j) at (i − nx/2, j, 0), exactly symmetric across x = 0.
Mesh centred_grid(int nx, int ny) {
  Mesh grid = make_quad_grid(nx, ny);
  grid.positions.col(0).array() -= nx / 2;
  return grid;
}

int grid_index(int nx, int i, int j) { return j * (nx + 1) + i; }

TEST(Falloff, KnownValues) {
  EXPECT_DOUBLE_EQ(falloff_weight(Falloff::smooth, 0), 1);
  EXPECT_DOUBLE_EQ(falloff_weight(Falloff::smooth, 0.25), 0.84375);  // 1 − 3/16 + 2/64
  EXPECT_DOUBLE_EQ(falloff_weight(Falloff::smooth, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(falloff_weight(Falloff::smooth, 0.75), 0.15625);
  EXPECT_DOUBLE_EQ(falloff_weight(Falloff::linear, 0.3), 0.7);
  EXPECT_DOUBLE_EQ(falloff_weight(Falloff::constant, 0.99), 1);
  for (Falloff f : {Falloff::smooth, Falloff::linear, Falloff::constant}) {
    EXPECT_EQ(falloff_weight(f, 1), 0);
    EXPECT_EQ(falloff_weight(f, 7), 0);
    EXPECT_EQ(falloff_weight(f, std::nan("")), 0);
    double previous = 1;
    for (int k = 0; k <= 1000; ++k) {  // non-increasing in [0, 1]
      const double w = falloff_weight(f, k / 1000.0);
      EXPECT_LE(w, previous);
      EXPECT_GE(w, 0);
      previous = w;
    }
  }
  // Smooth has zero slope at both ends (no visible ring at the brush edge).
  EXPECT_NEAR((1 - falloff_weight(Falloff::smooth, 1e-4)) / 1e-4, 0, 1e-3);
  EXPECT_NEAR(falloff_weight(Falloff::smooth, 1 - 1e-4) / 1e-4, 0, 1e-3);
}

TEST(ApplyDab, WeightsFollowTheFalloffAtKnownDistances) {
  const int nx = 20, ny = 20;
  Mesh grid = make_quad_grid(nx, ny);
  BrushDab dab;
  dab.centre = {10, 10, 0};
  dab.radius = 4;
  dab.strength = 0.8;
  // (offset along x, expected weight) for each falloff, d = offset / 4.
  const std::vector<std::pair<Falloff, std::vector<double>>> expected = {
      {Falloff::linear, {0.8, 0.6, 0.4, 0.2, 0}},
      {Falloff::smooth, {0.8, 0.8 * 0.84375, 0.4, 0.8 * 0.15625, 0}},
      {Falloff::constant, {0.8, 0.8, 0.8, 0.8, 0}}};
  for (const auto& [falloff, weights_along_x] : expected) {
    dab.falloff = falloff;
    VertexWeights w = VertexWeights::Zero(grid.positions.rows());
    const std::vector<int> changed = apply_dab(w, *grid.topology, grid.positions, dab);
    for (int k = 0; k <= 4; ++k) {
      EXPECT_NEAR(w[grid_index(nx, 10 + k, 10)], weights_along_x[k], 1e-15) << k;
      EXPECT_NEAR(w[grid_index(nx, 10, 10 - k)], weights_along_x[k], 1e-15) << k;
    }
    // Diagonal neighbour at distance √8, and every vertex against the formula.
    EXPECT_NEAR(w[grid_index(nx, 12, 12)], 0.8 * falloff_weight(falloff, std::sqrt(8.0) / 4), 1e-15);
    std::vector<int> inside;
    for (int v = 0; v < w.size(); ++v) {
      const double d = (grid.positions.row(v) - dab.centre.transpose()).norm();
      EXPECT_NEAR(w[v], 0.8 * falloff_weight(falloff, d / 4), 1e-15);
      if (d < 4) inside.push_back(v);
    }
    EXPECT_EQ(changed, inside);  // ascending, exactly the vertices strictly inside
  }
}

TEST(ApplyDab, AddSaturatesAndSubtractAfterAddRestoresZero) {
  std::mt19937 rng(2);
  Mesh sphere = make_quad_sphere(20);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.05, 1);
  for (int trial = 0; trial < 20; ++trial) {
    BrushDab dab;
    dab.centre = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    dab.radius = 0.5 * u(rng);
    dab.strength = u(rng);
    dab.falloff = static_cast<Falloff>(trial % 3);
    VertexWeights w = VertexWeights::Zero(sphere.positions.rows());
    const auto added = apply_dab(w, *sphere.topology, sphere.positions, dab);
    ASSERT_FALSE(added.empty());
    EXPECT_GT(w.maxCoeff(), 0);
    dab.mode = BrushMode::subtract;
    const auto removed = apply_dab(w, *sphere.topology, sphere.positions, dab);
    EXPECT_EQ(removed, added);
    EXPECT_TRUE((w.array() == 0).all()) << "trial " << trial;
  }
  // Repeated add dabs saturate at 1, and then change nothing.
  BrushDab dab;
  dab.centre = {0, 0, 1};
  dab.radius = 0.3;
  dab.strength = 0.4;
  VertexWeights w = VertexWeights::Zero(sphere.positions.rows());
  for (int k = 0; k < 5; ++k) apply_dab(w, *sphere.topology, sphere.positions, dab);
  EXPECT_EQ(w.maxCoeff(), 1);
  EXPECT_GE(w.minCoeff(), 0);
  dab.falloff = Falloff::constant;
  for (int k = 0; k < 3; ++k) apply_dab(w, *sphere.topology, sphere.positions, dab);
  EXPECT_TRUE(apply_dab(w, *sphere.topology, sphere.positions, dab).empty());
}

// Smoothing averages with the 1-ring using the weights from before the dab (order independent).
TEST(ApplyDab, SmoothMovesTowardsTheRingAverage) {
  const int nx = 20, ny = 20;
  Mesh grid = make_quad_grid(nx, ny);
  VertexWeights w(grid.positions.rows());
  for (int v = 0; v < w.size(); ++v) w[v] = grid.positions(v, 0) <= 10 ? 1 : 0;  // a hard step
  const VertexWeights before = w;
  BrushDab dab;
  dab.centre = {10, 10, 0};
  dab.radius = 1.5;
  dab.strength = 0.5;
  dab.falloff = Falloff::constant;
  dab.mode = BrushMode::smooth;
  const auto changed = apply_dab(w, *grid.topology, grid.positions, dab);
  EXPECT_DOUBLE_EQ(w[grid_index(nx, 10, 10)], 1 + 0.5 * (0.75 - 1));  // ring: 1, 0, 1, 1
  EXPECT_DOUBLE_EQ(w[grid_index(nx, 11, 10)], 0.5 * 0.25);            // ring: 1, 0, 0, 0
  EXPECT_DOUBLE_EQ(w[grid_index(nx, 9, 10)], 1);                      // ring all 1
  EXPECT_EQ(changed, (std::vector<int>{grid_index(nx, 10, 9), grid_index(nx, 11, 9),
                                       grid_index(nx, 10, 10), grid_index(nx, 11, 10),
                                       grid_index(nx, 10, 11), grid_index(nx, 11, 11)}));
  for (int v = 0; v < w.size(); ++v)
    if (!std::count(changed.begin(), changed.end(), v)) {
      EXPECT_EQ(w[v], before[v]);
    }
  // A constant selection is a fixed point of smoothing.
  VertexWeights flat = VertexWeights::Constant(w.size(), 0.3);
  EXPECT_TRUE(apply_dab(flat, *grid.topology, grid.positions, dab).empty());
}

TEST(MirrorMap, ExactOnASymmetricGrid) {
  const int nx = 20, ny = 6;
  Mesh grid = centred_grid(nx, ny);
  const auto map = mirror_map(grid.positions, 0, 1e-6);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) EXPECT_EQ(map[grid_index(nx, i, j)], grid_index(nx, nx - i, j));
  // Across y = 0 only the row j = 0 has partners (itself).
  const auto map_y = mirror_map(grid.positions, 1, 1e-6);
  for (int v = 0; v < static_cast<int>(map_y.size()); ++v)
    EXPECT_EQ(map_y[v], grid.positions(v, 1) == 0 ? v : -1);
}

// Reference: mutual nearest neighbours of the mirror images by testing all pairs.
std::vector<int> brute_force_mirror(const Positions& x, int axis, double tol) {
  const int n = static_cast<int>(x.rows());
  std::vector<int> nearest(n, -1);
  for (int v = 0; v < n; ++v) {
    Eigen::Vector3d p = x.row(v).transpose();
    p[axis] = -p[axis];
    double best = tol;
    for (int u = 0; u < n; ++u) {
      const double d = (x.row(u).transpose() - p).norm();
      if (d < best || (d == best && nearest[v] < 0)) best = d, nearest[v] = u;
    }
  }
  std::vector<int> map(n, -1);
  for (int v = 0; v < n; ++v)
    if (nearest[v] >= 0 && nearest[nearest[v]] == v) map[v] = nearest[v];
  return map;
}

TEST(MirrorMap, MatchesAllPairsSearchOnANoisyCloud) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1), noise(-4e-4, 4e-4);
  const int half = 600;
  Positions x(2 * half + 100, 3);
  for (int i = 0; i < half; ++i) {
    x.row(i) << std::abs(u(rng)), u(rng), u(rng);
    x.row(half + i) << -x(i, 0) + noise(rng), x(i, 1) + noise(rng), x(i, 2) + noise(rng);
  }
  for (int i = 2 * half; i < x.rows(); ++i) x.row(i) << u(rng), u(rng), u(rng);  // unpaired
  for (int axis = 0; axis < 3; ++axis) {
    const auto map = mirror_map(x, axis, 1e-3);
    EXPECT_EQ(map, brute_force_mirror(x, axis, 1e-3)) << "axis " << axis;
  }
  // A tolerance larger than the spacing (many candidates per search).
  EXPECT_EQ(mirror_map(x, 0, 0.15), brute_force_mirror(x, 0, 0.15));
  const auto map = mirror_map(x, 0, 1e-3);
  EXPECT_GT(std::count_if(map.begin(), map.end(), [](int m) { return m >= 0; }), 2 * half - 20);
}

TEST(MirrorMap, RejectsBadArguments) {
  Mesh grid = centred_grid(4, 4);
  EXPECT_THROW(mirror_map(grid.positions, 3, 1e-6), Error);
  EXPECT_THROW(mirror_map(grid.positions, 0, 0), Error);
  grid.positions(2, 1) = std::nan("");
  EXPECT_THROW(mirror_map(grid.positions, 0, 1e-6), Error);
}

bool symmetric(const VertexWeights& w, const std::vector<int>& map, double tol) {
  for (int v = 0; v < w.size(); ++v)
    if (map[v] >= 0 && std::abs(w[v] - w[map[v]]) > tol) return false;
  return true;
}

TEST(ApplyDab, MirrorDabGivesASymmetricSelectionOnASymmetricGrid) {
  const int nx = 30, ny = 12;
  Mesh grid = centred_grid(nx, ny);
  const auto map = mirror_map(grid.positions, 0, 1e-6);
  VertexWeights w = VertexWeights::Zero(grid.positions.rows());
  BrushDab dab;
  dab.radius = 3.3;
  dab.strength = 0.7;
  for (const Eigen::Vector3d& centre : {Eigen::Vector3d(-6.3, 4.2, 0), Eigen::Vector3d(0.8, 7.1, 0),
                                       Eigen::Vector3d(9.4, 2.5, 0)}) {
    dab.centre = centre;
    apply_dab(w, *grid.topology, grid.positions, dab, &map);
    EXPECT_TRUE(symmetric(w, map, 0)) << centre.transpose();
  }
  // The dab crossing the plane gets the larger factor on both sides, not a double application.
  // x = −1 is 1.8 from the centre, its partner x = 1 only 0.2: both get the factor at 0.2.
  const double nearer = 0.7 * falloff_weight(Falloff::smooth, std::hypot(0.2, 0.1) / 3.3);
  EXPECT_EQ(w[grid_index(nx, 14, 7)], nearer);
  EXPECT_EQ(w[grid_index(nx, 16, 7)], nearer);
  dab.mode = BrushMode::smooth;
  dab.centre = {-5.5, 5, 0};
  dab.radius = 5;
  apply_dab(w, *grid.topology, grid.positions, dab, &map);
  EXPECT_TRUE(symmetric(w, map, 1e-15));
  dab.mode = BrushMode::subtract;
  apply_dab(w, *grid.topology, grid.positions, dab, &map);
  EXPECT_TRUE(symmetric(w, map, 1e-15));
  // Without the map the same dab is one-sided.
  VertexWeights one_sided = VertexWeights::Zero(w.size());
  dab.mode = BrushMode::add;
  apply_dab(one_sided, *grid.topology, grid.positions, dab);
  EXPECT_FALSE(symmetric(one_sided, map, 0));
}

TEST(ApplyDab, MirrorDabOnTheIctFaceIsSymmetricWhereVerticesMatch) {
  Document doc = load_document(test::ict_dir() + "/generic_neutral_mesh.obj");
  const double tol = 1e-3;  // cm
  const auto map = mirror_map(doc.rest, 0, tol);
  int matched = 0;
  for (int v = 0; v < doc.num_vertices(); ++v) {
    if (map[v] < 0) continue;
    ++matched;
    EXPECT_EQ(map[map[v]], v);
    Eigen::Vector3d image = doc.rest.row(v).transpose();
    image.x() = -image.x();
    EXPECT_LE((doc.rest.row(map[v]).transpose() - image).norm(), tol);
  }
  EXPECT_GT(matched, 0.95 * doc.num_vertices());  // the face model is symmetric up to a few parts
  VertexWeights w = VertexWeights::Zero(doc.num_vertices());
  BrushDab dab;
  dab.radius = 2.5;
  for (int v : {100, 5000, 12000}) {  // dabs centred on vertices of one side
    dab.centre = doc.rest.row(v).transpose();
    EXPECT_FALSE(apply_dab(w, *doc.topology, doc.rest, dab, &map).empty());
  }
  EXPECT_TRUE(symmetric(w, map, 0));
}

TEST(GrowShrink, GrowAddsExactlyTheEdgeNeighboursAndShrinkUndoesIt) {
  Mesh grid = make_quad_grid(24, 24);
  Mesh sphere = make_quad_sphere(16);
  for (const auto& [mesh, centre, radius] :
       {std::tuple{&grid, Eigen::Vector3d(11.3, 12.6, 0), 5.2},
        std::tuple{&sphere, Eigen::Vector3d(0.3, -0.2, 1).normalized(), 0.45},
        std::tuple{&sphere, Eigen::Vector3d(1, 1, 1).normalized(), 0.6}}) {  // at a cube corner
    const Topology& t = *mesh->topology;
    // A hard disk of vertices around an interior vertex of the grid and of a sphere.
    VertexWeights w = test::ball_selection(mesh->positions, centre, radius);
    w[selected_vertices(w).front()] = 0.5;  // soft weights inside are kept
    const VertexWeights original = w;
    // Independent expectation from the edge list.
    VertexWeights expected = original;
    for (const auto& [a, b] : t.edges()) {
      if (original[a] > 0 && original[b] == 0) expected[b] = 1;
      if (original[b] > 0 && original[a] == 0) expected[a] = 1;
    }
    grow_selection(w, t);
    EXPECT_EQ(w, expected);
    EXPECT_GT(selected_vertices(w).size(), selected_vertices(original).size());
    shrink_selection(w, t);
    EXPECT_EQ(w, original);
  }
}

TEST(GrowShrink, ShrinkRemovesTheOuterRing) {
  Mesh grid = make_quad_grid(10, 10);
  VertexWeights w = VertexWeights::Zero(grid.positions.rows());
  for (int j = 2; j <= 6; ++j)
    for (int i = 3; i <= 7; ++i) w[grid_index(10, i, j)] = 1;
  shrink_selection(w, *grid.topology);
  std::vector<int> expected;
  for (int j = 3; j <= 5; ++j)
    for (int i = 4; i <= 6; ++i) expected.push_back(grid_index(10, i, j));
  EXPECT_EQ(selected_vertices(w), expected);
}

TEST(Invert, TwiceIsIdentity) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  VertexWeights w(500);
  for (int i = 0; i < w.size(); ++i) w[i] = i % 3 ? u(rng) : (i % 2);
  const VertexWeights original = w;
  invert_selection(w);
  for (int i = 0; i < w.size(); ++i) EXPECT_EQ(w[i], 1 - original[i]);
  invert_selection(w);
  EXPECT_LE((w - original).cwiseAbs().maxCoeff(), std::numeric_limits<double>::epsilon());
  for (int i = 0; i < w.size(); i += 3) EXPECT_EQ(w[i], original[i]);  // 0 and 1 exactly
}

TEST(SelectConnected, PicksExactlyOneComponent) {
  // Two disjoint spheres: vertices [0, n) and [n, 2n).
  Mesh a = make_quad_sphere(6);
  const int n = a.topology->num_vertices();
  std::vector<std::vector<int>> faces;
  for (int copy = 0; copy < 2; ++copy)
    for (auto& face : test::faces_of(*a.topology, copy * n)) faces.push_back(std::move(face));
  Topology two(2 * n, faces);
  VertexWeights w = VertexWeights::Zero(2 * n);
  w[3] = 0.25;  // a weight in the other component is kept
  select_connected(w, two, n + 17);
  EXPECT_EQ(w.head(n).sum(), 0.25);
  EXPECT_TRUE((w.tail(n).array() == 1).all());
  EXPECT_THROW(select_connected(w, two, 2 * n), Error);
  EXPECT_THROW(select_connected(w, two, -1), Error);

  Document doc = load_document(test::ict_dir() + "/generic_neutral_mesh.obj");
  const auto& component = doc.topology->component();
  std::set<int> seen;
  for (int seed = 0; seed < doc.num_vertices(); seed += 997) {
    VertexWeights s = VertexWeights::Zero(doc.num_vertices());
    select_connected(s, *doc.topology, seed);
    seen.insert(component[seed]);
    for (int v = 0; v < doc.num_vertices(); ++v)
      ASSERT_EQ(s[v], component[v] == component[seed] ? 1 : 0) << "seed " << seed << " v " << v;
    // Closed under polygon edges, so no neighbour of the selection is left out.
    for (const auto& [x, y] : doc.topology->edges()) ASSERT_EQ(s[x], s[y]);
  }
  EXPECT_GT(seen.size(), 3u);
}

TEST(SelectionOps, RejectSizeMismatches) {
  Mesh grid = make_quad_grid(3, 3);
  VertexWeights w = VertexWeights::Zero(5);
  EXPECT_THROW(apply_dab(w, *grid.topology, grid.positions, BrushDab{}), Error);
  EXPECT_THROW(grow_selection(w, *grid.topology), Error);
  EXPECT_THROW(shrink_selection(w, *grid.topology), Error);
  VertexWeights ok = VertexWeights::Zero(16);
  const std::vector<int> short_map(3, -1);
  EXPECT_THROW(apply_dab(ok, *grid.topology, grid.positions, BrushDab{}, &short_map), Error);
}

}  // namespace
}  // namespace sk
