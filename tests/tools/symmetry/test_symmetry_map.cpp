#include <gtest/gtest.h>

#include <array>
#include <map>
#include <set>

#include "core/base/error.h"
#include "core/tools/symmetry/symmetry_map.h"
#include "core/tools/symmetry/symmetry_ops.h"
#include "tests/tools/symmetry/symmetry_test_data.h"

namespace sk {
namespace {

// Every mapped vertex's partner maps back, and its 1-ring maps onto the partner's ring in reverse
// cyclic order (checked here independently of the growth: by sets and by orientation).
void expect_involution_with_reversed_rings(const Topology& t, const SymmetryMap& map) {
  for (int v = 0; v < t.num_vertices(); ++v) {
    const int p = map.vertex_partner[v];
    if (p < 0) continue;
    ASSERT_EQ(map.vertex_partner[p], v) << "vertex " << v;
    const auto ring = t.ring(v), ring_p = t.ring(p);
    ASSERT_EQ(ring.size(), ring_p.size()) << "vertex " << v;
    std::vector<int> mapped;
    for (int u : ring) mapped.push_back(map.vertex_partner[u]);
    if (std::count(mapped.begin(), mapped.end(), -1)) continue;
    std::vector<int> reversed(ring_p.rbegin(), ring_p.rend());
    bool rotation = false;
    for (size_t s = 0; s < reversed.size() && !rotation; ++s) {
      std::rotate(reversed.begin(), reversed.begin() + 1, reversed.end());
      rotation = reversed == mapped;
    }
    EXPECT_TRUE(rotation) << "ring of vertex " << v << " does not map onto the reversed ring of " << p;
  }
}

TEST(SymmetryPlane, ParsesAxesAndGeneralPlanes) {
  EXPECT_EQ(parse_symmetry_plane("y", "--plane").normal, Eigen::Vector3d::UnitY());
  const SymmetryPlane p = parse_symmetry_plane("0,0,2,-4", "--plane");
  EXPECT_EQ(p.normal, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(p.offset, -2);
  EXPECT_EQ(p.reflect(Eigen::Vector3d(1, 2, 5)), Eigen::Vector3d(1, 2, -1));
  EXPECT_THROW(parse_symmetry_plane("1,2", "--plane"), Error);
  EXPECT_THROW(parse_symmetry_plane("0,0,0,1", "--plane"), Error);
  EXPECT_THROW(parse_symmetry_plane("x,", "--plane"), Error);
  EXPECT_THROW(parse_symmetry_match("mirror", "--by"), Error);
}

TEST(SymmetryMap, PositionalOnIctNeutral) {
  const Document doc = test::ict_document({});
  SymmetryMapOptions options;
  options.match = SymmetryMatch::position;
  const SymmetryMap map = compute_symmetry_map(*doc.topology, doc.rest, options);
  const double tolerance = options.tolerance * bounding_box_diagonal(doc.rest);
  std::printf("positional: %.2f%% matched, %d seam, %d unmatched\n", 100 * map.matched_fraction(),
              map.num_seam, map.num_unmatched);
  EXPECT_GT(map.matched_fraction(), 0.98);
  EXPECT_LT(map.matched_fraction(), 1.0);
  EXPECT_GT(map.num_seam, 50);
  // Independently, by exact coordinates (x → −x is exact on the OBJ's decimals): how many vertices
  // have their mirror image among the vertices, and which share their position with another vertex
  // (the face is cut along the lips and eyelids). Position alone cannot tell such twins apart:
  // nearly every vertex the map leaves unmatched is one of them or has one nearest its mirror
  // image (found here by brute force); the few others have a nearer rival for their partner.
  std::map<std::array<double, 3>, int> at;
  auto key = [&](int v, double sign) { return std::array<double, 3>{sign * doc.rest(v, 0), doc.rest(v, 1), doc.rest(v, 2)}; };
  for (int v = 0; v < doc.num_vertices(); ++v) ++at[key(v, 1)];
  int exact_mirror = 0, twins = 0;
  for (int v = 0; v < doc.num_vertices(); ++v) {
    exact_mirror += at.count(key(v, -1)) > 0;
    twins += at[key(v, 1)] > 1;
  }
  std::printf("exact mirror image: %.2f%% of the vertices; %d share their position with another\n",
              100.0 * exact_mirror / doc.num_vertices(), twins);
  EXPECT_GT(exact_mirror, 0.995 * doc.num_vertices());
  int by_twins = 0;
  for (int v : map.unmatched) {
    const Eigen::RowVector3d image = options.plane.reflect(doc.rest.row(v).transpose()).transpose();
    Eigen::Index nearest = 0;
    (doc.rest.rowwise() - image).rowwise().squaredNorm().minCoeff(&nearest);
    by_twins += at[key(v, 1)] > 1 || at[key(static_cast<int>(nearest), 1)] > 1;
  }
  std::printf("unmatched by position: %d, of which %d at twins\n", map.num_unmatched, by_twins);
  EXPECT_GT(by_twins, 0.95 * map.num_unmatched);
  for (int v = 0; v < doc.num_vertices(); ++v) {
    const int p = map.vertex_partner[v];
    if (p < 0) continue;
    EXPECT_EQ(map.vertex_partner[p], v);
    EXPECT_LE((options.plane.reflect(doc.rest.row(v).transpose()) - doc.rest.row(p).transpose()).norm(),
              tolerance);
    if (p == v) {
      EXPECT_LE(std::abs(doc.rest(v, 0)), tolerance);
    }
  }
  EXPECT_EQ(static_cast<int>(map.unmatched.size()), map.num_unmatched);
}

TEST(SymmetryMap, TopologicalOnIctMapsEveryVertexAndAgreesWithPosition) {
  const Document doc = test::ict_document({});
  const Topology& t = *doc.topology;
  const SymmetryMap topo = compute_symmetry_map(t, doc.rest, {});
  SymmetryMapOptions by_position;
  by_position.match = SymmetryMatch::position;
  const SymmetryMap pos = compute_symmetry_map(t, doc.rest, by_position);
  std::printf("topological: %.2f%% matched, %d seam\n", 100 * topo.matched_fraction(), topo.num_seam);
  ASSERT_TRUE(topo.complete()) << topo.num_unmatched << " unmatched";
  expect_involution_with_reversed_rings(t, topo);
  // Where position finds a partner, the topological one is as good a mirror image (they differ
  // only where separate parts have coincident vertices, e.g. the eye meshes on the eyelids).
  const double tolerance = by_position.tolerance * bounding_box_diagonal(doc.rest);
  int agree = 0, both = 0;
  for (int v = 0; v < t.num_vertices(); ++v) {
    if (pos.vertex_partner[v] < 0) continue;
    ++both, agree += pos.vertex_partner[v] == topo.vertex_partner[v];
    EXPECT_LE((by_position.plane.reflect(doc.rest.row(v).transpose()) -
               doc.rest.row(topo.vertex_partner[v]).transpose()).norm(), tolerance) << "vertex " << v;
  }
  std::printf("position and topology agree on %d of %d\n", agree, both);
  EXPECT_GT(agree, 0.995 * both);
  // Several parts: the eyeballs (parts with no vertex on the seam) map onto each other.
  std::set<std::pair<int, int>> part_pairs;
  for (int v = 0; v < t.num_vertices(); ++v)
    part_pairs.insert({t.component()[v], t.component()[topo.vertex_partner[v]]});
  int crossing = 0;
  for (const auto& [a, b] : part_pairs) crossing += a != b;
  EXPECT_GE(crossing, 4);
  // Faces: every face has a mirror face, and the face map is an involution.
  for (int f = 0; f < t.num_faces(); ++f) {
    const int g = topo.face_partner[f];
    ASSERT_GE(g, 0) << "face " << f;
    EXPECT_EQ(topo.face_partner[g], f);
    EXPECT_EQ(t.face_size(f), t.face_size(g));
  }
}

TEST(SymmetryMap, AsymmetricRestKeepsTheNeutralsMap) {
  const Document doc = test::ict_document({});
  const Positions rest = test::asymmetric_ict_rest(doc.rest, 0.05);
  const SymmetryMap reference = compute_symmetry_map(*doc.topology, doc.rest, {});
  const SymmetryMap topo = compute_symmetry_map(*doc.topology, rest, {});
  SymmetryMapOptions by_position;
  by_position.match = SymmetryMatch::position;
  const SymmetryMap pos = compute_symmetry_map(*doc.topology, rest, by_position);
  std::printf("asymmetric rest: position %.2f%%, topology %.2f%%\n", 100 * pos.matched_fraction(),
              100 * topo.matched_fraction());
  EXPECT_LT(pos.matched_fraction(), 0.5);  // the positions are no longer symmetric
  EXPECT_EQ(topo.vertex_partner, reference.vertex_partner);
  EXPECT_EQ(topo.face_partner, reference.face_partner);
}

TEST(SymmetryMap, SeparatePartsWithNgonsAndATurnedMirror) {
  const test::MirroredParts parts = test::mirrored_parts(0.5);
  const SymmetryMap map = compute_symmetry_map(*parts.mesh.topology, parts.mesh.positions, {});
  ASSERT_TRUE(map.complete());
  EXPECT_EQ(map.num_seam, 0);
  for (int v = 0; v < parts.part_size; ++v) EXPECT_EQ(map.vertex_partner[v], v + parts.part_size);
  const int num_faces = parts.mesh.topology->num_faces();
  for (int f = 0; f < num_faces / 2; ++f) EXPECT_EQ(map.face_partner[f], f + num_faces / 2);
}

// The face turned a quarter about z is symmetric about y = 0: the map follows the plane asked for,
// and about x = 0 it finds no mirror (the face's other symmetries do not cross that plane).
TEST(SymmetryMap, FollowsThePlaneAskedFor) {
  const Document doc = test::ict_document({});
  const SymmetryMap reference = compute_symmetry_map(*doc.topology, doc.rest, {});
  const Eigen::Matrix3d quarter = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Positions turned = doc.rest * quarter.transpose();
  SymmetryMapOptions about_y;
  about_y.plane = parse_symmetry_plane("y", "--plane");
  EXPECT_EQ(compute_symmetry_map(*doc.topology, turned, about_y).vertex_partner, reference.vertex_partner);
  const SymmetryMap about_x = compute_symmetry_map(*doc.topology, turned, {});
  std::printf("turned face about x: %.2f%% matched\n", 100 * about_x.matched_fraction());
  EXPECT_LT(about_x.matched_fraction(), 0.5);
}

TEST(SymmetryMap, SeamEdgeSeedGivesTheSameMap) {
  const Document doc = test::ict_document({});
  const Positions rest = test::asymmetric_ict_rest(doc.rest, 0.05);
  const SymmetryMap reference = compute_symmetry_map(*doc.topology, doc.rest, {});
  const auto& edges = doc.topology->edges();
  const auto seam = std::find_if(edges.begin(), edges.end(), [&](const std::array<int, 2>& e) {
    return reference.vertex_partner[e[0]] == e[0] && reference.vertex_partner[e[1]] == e[1];
  });
  ASSERT_NE(seam, edges.end());
  SymmetryMapOptions options;
  options.seam_edge = *seam;
  EXPECT_EQ(compute_symmetry_map(*doc.topology, rest, options).vertex_partner, reference.vertex_partner);
  options.seam_edge = std::array<int, 2>{0, doc.num_vertices() - 1};
  EXPECT_THROW(compute_symmetry_map(*doc.topology, rest, options), Error);
}

// The ICT face with the quads of a patch on the left cheek split into triangles: not symmetric by
// topology there, so the map is incomplete and says how much matched.
TEST(SymmetryMap, NonSymmetricMeshReportsTheMatchedFraction) {
  const Document doc = test::ict_document({});
  std::vector<std::vector<int>> faces;
  int split = 0;
  for (int f = 0; f < doc.topology->num_faces(); ++f) {
    const auto v = doc.topology->face(f);
    const Eigen::RowVector3d c = doc.rest.row(v[0]);
    if (v.size() == 4 && c.x() > 3 && c.x() < 6 && std::abs(c.y() + 1) < 3 && split < 40) {
      faces.push_back({v[0], v[1], v[2]});
      faces.push_back({v[0], v[2], v[3]});
      ++split;
    } else {
      faces.emplace_back(v.begin(), v.end());
    }
  }
  ASSERT_EQ(split, 40);
  const Topology t(doc.num_vertices(), faces);
  const SymmetryMap map = compute_symmetry_map(t, doc.rest, {});
  std::printf("non-symmetric: %.2f%% matched\n", 100 * map.matched_fraction());
  EXPECT_FALSE(map.complete());
  EXPECT_GT(map.matched_fraction(), 0.9);
  expect_involution_with_reversed_rings(t, map);
  try {
    require_complete(map, "face.obj");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), "face.obj");
    EXPECT_NE(e.problem().find("not mirror-symmetric by topology"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("% of the vertices matched"), std::string::npos) << e.what();
    // It names the failed pieces (the split cheek is in the face's piece) and the two options.
    ASSERT_FALSE(map.unmatched_pieces.empty());
    const UnmatchedPiece& worst = map.unmatched_pieces[0];
    EXPECT_EQ(t.component()[worst.first_vertex], t.component()[map.unmatched[0]]);
    EXPECT_NE(e.problem().find("the piece of vertex " + std::to_string(worst.first_vertex) + " (" +
                               std::to_string(worst.unmatched) + " of " + std::to_string(worst.vertices) + ")"),
              std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("--seam-edge V1,V2"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("--plane A,B,C,D"), std::string::npos) << e.what();
  }
}

// The ICT neutral leaning across the plane by a tenth of its height (x += 0.1 (y − y_min)), with
// uniform noise of 0.5 mm (the face is in cm) on every coordinate.
Positions leaning_noisy_rest(const Positions& neutral) {
  Positions rest = neutral;
  const double y_min = neutral.col(1).minCoeff();
  rest.col(0) += 0.1 * (neutral.col(1).array() - y_min).matrix();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int v = 0; v < rest.rows(); ++v)
    for (int c = 0; c < 3; ++c) rest(v, c) += u(rng);
  return rest;
}

TEST(SymmetryMap, LeaningNoisyRestMapsCompletelyAndFlipsBack) {
  const Document doc = test::ict_document({"mouthSmile_L"});
  const Positions rest = leaning_noisy_rest(doc.rest);
  const double height = doc.rest.col(1).maxCoeff() - doc.rest.col(1).minCoeff();
  EXPECT_NEAR((rest.col(0) - doc.rest.col(0)).maxCoeff(), 0.1 * height, 0.06);
  SymmetryMapOptions by_position;
  by_position.match = SymmetryMatch::position;
  EXPECT_LT(compute_symmetry_map(*doc.topology, rest, by_position).matched_fraction(), 0.5);
  const SymmetryMap map = compute_symmetry_map(*doc.topology, rest, {});
  std::printf("leaning noisy rest: %.2f%% matched (%d of %d)\n", 100 * map.matched_fraction(),
              map.num_vertices() - map.num_unmatched, map.num_vertices());
  ASSERT_TRUE(map.complete()) << map.num_unmatched << " unmatched";
  expect_involution_with_reversed_rings(*doc.topology, map);
  // The upright neutral's partners, up to pieces that lie within the noise of one another (the
  // eye's stacked layers): every partner sits where the upright partner sits, to 1 mm.
  const SymmetryMap upright = compute_symmetry_map(*doc.topology, doc.rest, {});
  int same = 0;
  for (int v = 0; v < map.num_vertices(); ++v) {
    same += map.vertex_partner[v] == upright.vertex_partner[v];
    EXPECT_LE((doc.rest.row(map.vertex_partner[v]) - doc.rest.row(upright.vertex_partner[v])).norm(), 0.1)
        << "vertex " << v;
  }
  std::printf("same partner as on the upright neutral: %d of %d\n", same, map.num_vertices());
  // Flip a sculpt on the leaning rest twice: the sculpt again; once: its support on the partners.
  const Positions sculpt = rest + (doc.sculpt_positions(0) - doc.rest);
  const SymmetryOps ops(*doc.topology, rest, map, {}, "leaning");
  const Positions flipped = ops.flip(sculpt);
  const double scale = (sculpt - rest).cwiseAbs().maxCoeff();
  EXPECT_LE((ops.flip(flipped) - sculpt).cwiseAbs().maxCoeff(), 1e-9 * scale);
  for (int v = 0; v < map.num_vertices(); ++v)
    EXPECT_EQ((sculpt.row(v) - rest.row(v)).squaredNorm() > 0,
              (flipped.row(map.vertex_partner[v]) - rest.row(map.vertex_partner[v])).squaredNorm() > 0)
        << "vertex " << v;
}

TEST(SymmetryMap, CacheComputesOncePerRestAndOptions) {
  const Document doc = test::ict_document({});
  SymmetryMapCache cache;
  const SymmetryMap first = cache.get(doc.topology, doc.rest, {});
  EXPECT_EQ(cache.get(doc.topology, doc.rest, {}).vertex_partner, first.vertex_partner);
  EXPECT_EQ(cache.num_computations(), 1);
  SymmetryMapOptions by_position;
  by_position.match = SymmetryMatch::position;
  cache.get(doc.topology, doc.rest, by_position);
  EXPECT_EQ(cache.num_computations(), 2);
  Positions moved = doc.rest;
  moved(0, 0) += 1;
  cache.get(doc.topology, moved, by_position);
  EXPECT_EQ(cache.num_computations(), 3);
}

}  // namespace
}  // namespace sk
