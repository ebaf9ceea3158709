#include "core/geometry/raycast.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/base/error.h"
#include "core/io/io.h"
#include "core/mesh/primitives.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

// Independent reference: every fan triangle of every face, intersected by plane distance and
// edge-side tests (not Möller–Trumbore).
struct Reference {
  int face = -1;
  double distance = std::numeric_limits<double>::infinity();
};

double triangle_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, const Eigen::Vector3d& o,
                         const Eigen::Vector3d& d) {
  const double none = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double facing = n.dot(d);
  if (std::abs(facing) < 1e-14 * n.norm()) return none;
  const double t = n.dot(a - o) / facing;
  if (t < 0) return none;
  const Eigen::Vector3d x = o + t * d;
  const double s0 = (b - a).cross(x - a).dot(n), s1 = (c - b).cross(x - b).dot(n),
               s2 = (a - c).cross(x - c).dot(n);
  return (s0 >= 0 && s1 >= 0 && s2 >= 0) ? t : none;
}

double face_distance(const Topology& t, const Positions& x, int f, const Eigen::Vector3d& o,
                     const Eigen::Vector3d& d) {
  auto fv = t.face(f);
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 1; k + 1 < fv.size(); ++k)
    best = std::min(best, triangle_distance(x.row(fv[0]).transpose(), x.row(fv[k]).transpose(),
                                            x.row(fv[k + 1]).transpose(), o, d));
  return best;
}

Reference brute_force(const Topology& t, const Positions& x, const Eigen::Vector3d& o,
                      const Eigen::Vector3d& d) {
  Reference r;
  for (int f = 0; f < t.num_faces(); ++f) {
    const double dist = face_distance(t, x, f, o, d);
    if (dist < r.distance) r = {f, dist};
  }
  return r;
}

// Checks one cast against the reference; returns whether it hit.
bool expect_matches_brute_force(const RayCaster& caster, const Topology& t, const Positions& x,
                                const Eigen::Vector3d& o, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d d = direction.normalized();
  const Reference ref = brute_force(t, x, o, d);
  const auto hit = caster.cast(o, direction);
  EXPECT_EQ(hit.has_value(), ref.face >= 0) << "origin " << o.transpose() << " dir " << d.transpose();
  if (!hit || ref.face < 0) return false;
  const double tol = 1e-9 * (1 + ref.distance);
  EXPECT_NEAR(hit->distance, ref.distance, tol);
  // The reported polygon really is hit at that distance (ties on shared edges may pick either).
  EXPECT_NEAR(face_distance(t, x, hit->face, o, d), ref.distance, tol) << "face " << hit->face;
  EXPECT_LT((hit->point - (o + ref.distance * d)).norm(), tol);
  double nearest = std::numeric_limits<double>::infinity();
  int nearest_vertex = -1;
  for (int v : t.face(hit->face)) {
    const double dist = (x.row(v).transpose() - hit->point).norm();
    if (dist < nearest) nearest = dist, nearest_vertex = v;
  }
  EXPECT_EQ(hit->vertex, nearest_vertex);
  return true;
}

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::Vector3d v(g(rng), g(rng), g(rng));
  return v.normalized();
}

Positions bumpy(const Positions& x, std::mt19937& rng, double amount) {
  std::uniform_real_distribution<double> u(-amount, amount);
  Positions y = x;
  for (int i = 0; i < y.rows(); ++i) y.row(i) *= 1 + u(rng);
  return y;
}

TEST(RayCaster, MatchesBruteForceOnRandomRaysAtABumpySphere) {
  std::mt19937 rng(7);
  Mesh sphere = make_quad_sphere(16);
  const Positions x = bumpy(sphere.positions, rng, 0.05);  // non-planar quads
  RayCaster caster(sphere.topology, x);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int hits = 0, misses = 0;
  for (int i = 0; i < 600; ++i) {
    const Eigen::Vector3d o(u(rng), u(rng), u(rng));
    // Half the rays aim near the sphere, half go anywhere (many miss).
    const Eigen::Vector3d d = i % 2 ? random_unit(rng) : Eigen::Vector3d(0.6 * random_unit(rng) - o);
    (expect_matches_brute_force(caster, *sphere.topology, x, o, 2.5 * d) ? hits : misses)++;
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses, 50);
}

TEST(RayCaster, RaysFromInsideHitTheBackOfTheFaces) {
  std::mt19937 rng(11);
  Mesh sphere = make_quad_sphere(12);
  RayCaster caster(sphere.topology, sphere.positions);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d o = 0.5 * std::cbrt(std::uniform_real_distribution<double>(0, 1)(rng)) *
                              random_unit(rng);
    const Eigen::Vector3d d = random_unit(rng);
    ASSERT_TRUE(expect_matches_brute_force(caster, *sphere.topology, sphere.positions, o, d));
    const auto hit = caster.cast(o, d);
    // Outward-facing polygons are seen from behind, and the hit lies inside the unit sphere,
    // near it (the polygons are chords of the sphere).
    EXPECT_GT(face_vector_area(*sphere.topology, sphere.positions, hit->face).dot(d), 0);
    EXPECT_LE(hit->point.norm(), 1 + 1e-12);
    EXPECT_GT(hit->point.norm(), 0.98);
  }
}

TEST(RayCaster, MissesBesideBehindAndDegenerateRays) {
  Mesh sphere = make_quad_sphere(8);
  RayCaster caster(sphere.topology, sphere.positions);
  const Eigen::Vector3d out(3, 0.2, -0.1);
  EXPECT_TRUE(caster.cast(out, -out).has_value());
  EXPECT_FALSE(caster.cast(out, out).has_value());  // the line meets the sphere behind the origin
  EXPECT_FALSE(caster.cast(Eigen::Vector3d(0, 1.01, -3), Eigen::Vector3d(0, 0, 1)).has_value());
  EXPECT_FALSE(caster.cast(out, Eigen::Vector3d::Zero()).has_value());
  EXPECT_FALSE(caster.cast(out, Eigen::Vector3d(std::nan(""), 0, 0)).has_value());
  // A mesh without polygons (a point cloud) has nothing to hit.
  RayCaster points(std::make_shared<Topology>(3, std::vector<std::vector<int>>{}), Positions::Zero(3, 3));
  points.refit(Positions::Ones(3, 3));
  EXPECT_FALSE(points.cast({0, 0, 5}, {0, 0, -1}).has_value());
}

// Axis-aligned rays at a planar grid have exact answers: the face under (x, y), distance to the
// plane, from above and below.
TEST(RayCaster, AxisAlignedRaysAtAGridHitTheKnownQuad) {
  const int nx = 12, ny = 9;
  Mesh grid = make_quad_grid(nx, ny, 0.5);
  RayCaster caster(grid.topology, grid.positions);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double px = 0.5 * (i + 0.3), py = 0.5 * (j + 0.6);
      for (double side : {1.0, -1.0}) {
        const auto hit = caster.cast({px, py, 4 * side}, {0, 0, -side});
        ASSERT_TRUE(hit.has_value());
        EXPECT_EQ(hit->face, j * nx + i);
        EXPECT_NEAR(hit->distance, 4.0, 1e-12);
        EXPECT_EQ(hit->vertex, (j + 1) * (nx + 1) + i);  // nearest corner: (i, j + 1)
      }
    }
  EXPECT_FALSE(caster.cast({1, 1, 0.5}, {1, 0, 0}).has_value());   // parallel above the plane
  EXPECT_FALSE(caster.cast({-1, 1, 1}, {0, 0, -1}).has_value());   // outside the grid
}

TEST(RayCaster, ReportsThePolygonOfTrianglesQuadsAndNgons) {
  // A triangle, a quad and a hexagon side by side in z = 0.
  Positions x(13, 3);
  x << 0, 0, 0, 1, 0, 0, 0.5, 1, 0,            // triangle 0–2
      2, 0, 0, 3, 0, 0, 3, 1, 0, 2, 1, 0,      // quad 3–6
      5, 0, 0, 6, 0.5, 0, 6, 1.5, 0, 5, 2, 0, 4, 1.5, 0, 4, 0.5, 0;  // hexagon 7–12
  auto topology = std::make_shared<Topology>(
      13, std::vector<std::vector<int>>{{0, 1, 2}, {3, 4, 5, 6}, {7, 8, 9, 10, 11, 12}});
  RayCaster caster(topology, x);
  const Eigen::Vector3d down(0, 0, -1);
  EXPECT_EQ(caster.cast({0.5, 0.3, 1}, down)->face, 0);
  EXPECT_EQ(caster.cast({2.9, 0.9, 1}, down)->face, 1);
  EXPECT_EQ(caster.cast({2.9, 0.9, 1}, down)->vertex, 5);
  for (double y : {0.2, 1.0, 1.8}) {
    const auto hit = caster.cast({4.7, y, 1}, down);
    ASSERT_TRUE(hit.has_value()) << y;
    EXPECT_EQ(hit->face, 2);
  }
  EXPECT_FALSE(caster.cast({1.5, 0.5, 1}, down).has_value());  // gap between the polygons
}

TEST(RayCaster, RefitAfterDeformationEqualsARebuiltTree) {
  std::mt19937 rng(3);
  Mesh sphere = make_quad_sphere(14);
  RayCaster refitted(sphere.topology, sphere.positions);
  // Twist about z and stretch, then add bumps: boxes move far from where they were built.
  Positions y = sphere.positions;
  for (int i = 0; i < y.rows(); ++i) {
    const double a = 1.5 * y(i, 2), c = std::cos(a), s = std::sin(a);
    const double px = y(i, 0), py = y(i, 1);
    y.row(i) << 1.8 * (c * px - s * py), s * px + c * py, 0.7 * y(i, 2);
  }
  y = bumpy(y, rng, 0.04);
  const RayCaster stale = refitted;
  refitted.refit(y);
  RayCaster rebuilt(sphere.topology, y);
  std::uniform_real_distribution<double> u(-2, 2);
  int stale_differs = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d o(u(rng), u(rng), u(rng));
    const Eigen::Vector3d d = Eigen::Vector3d(0.5 * random_unit(rng)) - o;
    const auto a = refitted.cast(o, d), b = rebuilt.cast(o, d), s = stale.cast(o, d);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (a) {
      EXPECT_EQ(a->face, b->face);
      EXPECT_EQ(a->distance, b->distance);
      EXPECT_EQ(a->vertex, b->vertex);
    }
    if (a.has_value() != s.has_value() || (a && a->face != s->face)) ++stale_differs;
    if (i % 10 == 0) expect_matches_brute_force(refitted, *sphere.topology, y, o, d);
  }
  EXPECT_GT(stale_differs, 100);  // the deformation matters, so the agreement above means something
  EXPECT_THROW(refitted.refit(Positions(3, 3)), Error);
}

TEST(RayCaster, MatchesBruteForceOnTheIctFace) {
  Document doc = load_document(test::ict_dir() + "/generic_neutral_mesh.obj");
  RayCaster caster(doc.topology, doc.rest);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> face(0, doc.topology->num_faces() - 1);
  std::uniform_real_distribution<double> weight(0.1, 1);
  Eigen::Vector3d centre = 0.5 * (doc.rest.colwise().minCoeff() + doc.rest.colwise().maxCoeff()).transpose();
  int hits = 0;
  for (int i = 0; i < 60; ++i) {
    // From a camera 60 cm away towards a point inside a random polygon, as the brush does.
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    double total = 0;
    for (int v : doc.topology->face(face(rng))) {
      const double w = weight(rng);
      target += w * doc.rest.row(v).transpose();
      total += w;
    }
    target /= total;
    const Eigen::Vector3d o = centre + 60 * random_unit(rng);
    hits += expect_matches_brute_force(caster, *doc.topology, doc.rest, o, target - o);
  }
  EXPECT_GT(hits, 50);
}

TEST(RayCaster, RejectsMismatchedPositions) {
  Mesh sphere = make_quad_sphere(3);
  EXPECT_THROW(RayCaster(sphere.topology, Positions(5, 3)), Error);
}

}  // namespace
}  // namespace sk
