#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/tools/symmetry/symmetry_ops.h"
#include "tests/tools/symmetry/symmetry_test_data.h"

namespace sk {
namespace {

double rms_displacement(const Positions& sculpt, const Positions& rest) {
  return test::rms_distance(sculpt, rest);
}

struct Ict {
  Document doc = test::ict_document({"mouthSmile_L", "mouthSmile_R", "eyeBlink_L", "eyeBlink_R"});
  const Positions& sculpt(const std::string& name) const {
    return doc.sculpts[static_cast<size_t>(doc.find_sculpt(name))].positions;
  }
};

// RMS difference between flip(from) and the artist's `to`, relative to the RMS displacement of `to`.
double flip_error(const SymmetryOps& ops, const Positions& rest, const Positions& from, const Positions& to) {
  return test::rms_distance(ops.flip(from), to) / rms_displacement(to, rest);
}

TEST(SymmetryOps, FlipMatchesTheArtistsOtherSide) {
  const Ict ict;
  const SymmetryMap map = compute_symmetry_map(*ict.doc.topology, ict.doc.rest, {});
  const SymmetryOps ops(*ict.doc.topology, ict.doc.rest, map, {}, "ict");
  const double smile = flip_error(ops, ict.doc.rest, ict.sculpt("mouthSmile_L"), ict.sculpt("mouthSmile_R"));
  const double blink = flip_error(ops, ict.doc.rest, ict.sculpt("eyeBlink_L"), ict.sculpt("eyeBlink_R"));
  const double smile_back = flip_error(ops, ict.doc.rest, ict.sculpt("mouthSmile_R"), ict.sculpt("mouthSmile_L"));
  std::printf("flip vs artist (RMS difference / RMS displacement): smile %.4f, blink %.4f, smile R->L %.4f\n",
              smile, blink, smile_back);
  EXPECT_LT(smile, 0.05);
  EXPECT_LT(blink, 0.05);
  EXPECT_LT(smile_back, 0.05);
  // The unflipped sculpt is far from the other side's: the comparison can tell.
  EXPECT_GT(test::rms_distance(ict.sculpt("mouthSmile_L"), ict.sculpt("mouthSmile_R")) /
                rms_displacement(ict.sculpt("mouthSmile_R"), ict.doc.rest), 1.0);
}

TEST(SymmetryOps, FlipTwiceAndMirrorOfASymmetricSculptAreTheIdentity) {
  const Ict ict;
  const Positions& rest = ict.doc.rest;
  const SymmetryOps ops(*ict.doc.topology, rest, compute_symmetry_map(*ict.doc.topology, rest, {}), {}, "ict");
  const Positions& smile = ict.sculpt("mouthSmile_L");
  const double scale = (smile - rest).cwiseAbs().maxCoeff();
  EXPECT_LT(test::max_distance(ops.flip(ops.flip(smile)), smile), 1e-12 * scale);
  const Positions symmetric = ops.mirror(smile, MirrorSide::positive);
  EXPECT_LT(test::max_distance(ops.mirror(symmetric, MirrorSide::positive), symmetric), 1e-12 * scale);
  EXPECT_LT(test::max_distance(ops.mirror(symmetric, MirrorSide::negative), symmetric), 1e-12 * scale);
  EXPECT_LT(test::max_distance(ops.flip(symmetric), symmetric), 1e-12 * scale);
  // Mirror keeps the + side (the character's left, where mouthSmile_L moves) and copies it over.
  int kept = 0, left = 0;
  for (int v = 0; v < rest.rows(); ++v) {
    if (rest(v, 0) <= rest(ops.partner(v), 0)) continue;
    ++left;
    kept += symmetric.row(v) == smile.row(v);
  }
  EXPECT_EQ(kept, left);
  EXPECT_GT(left, 12000);
  EXPECT_GT(rms_displacement(symmetric, rest), 1.3 * rms_displacement(smile, rest));
}

// Whether coordinate (v, c) of the halves carries the weighted shares of the displacement.
bool shared(const SplitSculpt& h, const Positions& rest, const Positions& whole, double w, int v, int c) {
  const double d = whole(v, c) - rest(v, c);
  const double tolerance = 1e-12 * (1 + std::abs(d));
  return std::abs(h.left(v, c) - rest(v, c) - w * d) < tolerance &&
         std::abs(h.right(v, c) - rest(v, c) - (1 - w) * d) < tolerance;
}

TEST(SymmetryOps, SplitHalvesCombineBitForBit) {
  const Ict ict;
  const Positions& rest = ict.doc.rest;
  const SymmetryOps ops(*ict.doc.topology, rest, compute_symmetry_map(*ict.doc.topology, rest, {}), {}, "ict");
  const double width = 2.0;  // cm
  for (const char* name : {"mouthSmile_L", "mouthSmile_R", "eyeBlink_L"}) {
    const Positions& sculpt = ict.sculpt(name);
    const SplitSculpt halves = ops.split(sculpt, width);
    const Positions combined = combine_sculpts(rest, {&halves.left, &halves.right});
    int moving = 0, inexact = 0;
    for (int v = 0; v < rest.rows(); ++v) {
      const double s = rest(v, 0), w = ops.left_weight(v, width);
      const double u = std::clamp(s / width + 0.5, 0.0, 1.0);
      EXPECT_DOUBLE_EQ(w, u * u * (3 - 2 * u));
      if (s > width / 2) {
        EXPECT_TRUE(halves.right.row(v) == rest.row(v)) << v;
      }
      if (s < -width / 2) {
        EXPECT_TRUE(halves.left.row(v) == rest.row(v)) << v;
      }
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(shared(halves, rest, sculpt, w, v, c)) << name << " vertex " << v;
        if (sculpt(v, c) == rest(v, c)) continue;
        ++moving;
        if (combined(v, c) == sculpt(v, c)) continue;
        // No pair of doubles shares this one exactly: the sum is off by an ulp at most.
        ++inexact;
        const double larger = std::max(std::abs(rest(v, c)), std::abs(sculpt(v, c)));
        EXPECT_LE(std::abs(combined(v, c) - sculpt(v, c)), std::nextafter(larger, INFINITY) - larger);
      }
    }
    std::printf("%s: %d of %d moving coordinates bit-exact\n", name, moving - inexact, moving);
    EXPECT_EQ(inexact, halves.num_inexact);
    EXPECT_LT(inexact, 0.005 * moving);
  }
}

// No step at the seam: across every edge that crosses the plane, the left half's displacement
// changes by no more than the sculpt's own change plus the falloff's slope (1.5 / width) times the
// edge's extent across the plane; a hard cut (width 0) steps by half the displacement.
TEST(SymmetryOps, SplitIsContinuousAcrossTheSeam) {
  const Ict ict;
  const Positions& rest = ict.doc.rest;
  const SymmetryOps ops(*ict.doc.topology, rest, compute_symmetry_map(*ict.doc.topology, rest, {}), {}, "ict");
  const Positions& smile = ict.sculpt("mouthSmile_R");
  const double width = 2.0;
  const SplitSculpt halves = ops.split(smile, width), hard = ops.split(smile, 0);
  double worst_smooth = 0, worst_hard = 0;
  int crossing = 0;
  for (const auto& [a, b] : ict.doc.topology->edges()) {
    if ((rest(a, 0) > 0) == (rest(b, 0) > 0)) continue;
    for (int c = 0; c < 3; ++c) {
      const double wa = ops.left_weight(a, width), wb = ops.left_weight(b, width);
      if (!shared(halves, rest, smile, wa, a, c) || !shared(halves, rest, smile, wb, b, c)) continue;
      ++crossing;
      const double own = std::abs((smile(a, c) - rest(a, c)) - (smile(b, c) - rest(b, c)));
      const double max_d = std::max(std::abs(smile(a, c) - rest(a, c)), std::abs(smile(b, c) - rest(b, c)));
      const double step = std::abs((halves.left(a, c) - rest(a, c)) - (halves.left(b, c) - rest(b, c)));
      EXPECT_LE(step, own + 1.5 / width * std::abs(rest(a, 0) - rest(b, 0)) * max_d + 1e-12);
      worst_smooth = std::max(worst_smooth, step - own);
      worst_hard = std::max(worst_hard,
          std::abs((hard.left(a, c) - rest(a, c)) - (hard.left(b, c) - rest(b, c))) - own);
    }
  }
  std::printf("largest step across the seam: %.5f cm with a %.0f cm falloff, %.5f cm with a hard cut\n",
              worst_smooth, width, worst_hard);
  EXPECT_GT(crossing, 100);
  EXPECT_LT(worst_smooth, 0.2 * worst_hard);
}

TEST(SymmetryOps, CombineAddsDisplacements) {
  const Ict ict;
  const Positions& rest = ict.doc.rest;
  const Positions& l = ict.sculpt("mouthSmile_L");
  const Positions& r = ict.sculpt("mouthSmile_R");
  const Positions both = combine_sculpts(rest, {&l, &r});
  EXPECT_LT(test::max_distance(both, rest + (l - rest) + (r - rest)), 1e-12);
  EXPECT_TRUE((combine_sculpts(rest, {&l}).array() == l.array()).all());
  EXPECT_TRUE((combine_sculpts(rest, {&rest, &l}).array() == l.array()).all());
}

// On an asymmetric character (identity mixes plus noise on one side) the topological map still
// pairs every vertex and the flips still reproduce the artist's other side.
TEST(SymmetryOps, FlipOnAnAsymmetricRest) {
  const Ict ict;
  const Positions rest = test::asymmetric_ict_rest(ict.doc.rest, 0.05);
  const SymmetryMap map = compute_symmetry_map(*ict.doc.topology, rest, {});
  ASSERT_TRUE(map.complete());
  const SymmetryOps ops(*ict.doc.topology, rest, map, {}, "asymmetric");
  const auto on_rest = [&](const std::string& name) { return Positions(rest + (ict.sculpt(name) - ict.doc.rest)); };
  const double smile = flip_error(ops, rest, on_rest("mouthSmile_L"), on_rest("mouthSmile_R"));
  const double blink = flip_error(ops, rest, on_rest("eyeBlink_L"), on_rest("eyeBlink_R"));
  std::printf("asymmetric rest, flip vs artist: smile %.4f, blink %.4f\n", smile, blink);
  EXPECT_LT(smile, 0.06);
  EXPECT_LT(blink, 0.06);
}

// A mirror part that is also turned: the flipped displacement follows the turn (local frames),
// where a world-space reflection would not.
TEST(SymmetryOps, DisplacementsFollowTheLocalFrame) {
  const test::MirroredParts parts = test::mirrored_parts(0.5);
  const Positions& rest = parts.mesh.positions;
  const SymmetryMap map = compute_symmetry_map(*parts.mesh.topology, rest, {});
  const SymmetryOps ops(*parts.mesh.topology, rest, map, {}, "parts");
  Positions sculpt = rest;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int v = 0; v < parts.part_size; ++v)
    for (int c = 0; c < 3; ++c) sculpt(v, c) += u(rng);
  const Positions flipped = ops.flip(sculpt);
  const Eigen::Matrix3d reflect_x = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  for (int v = 0; v < parts.part_size; ++v) {
    const Eigen::Vector3d d = (sculpt.row(v) - rest.row(v)).transpose();
    const Eigen::Vector3d got = (flipped.row(v + parts.part_size) - rest.row(v + parts.part_size)).transpose();
    EXPECT_LT((got - parts.turn * reflect_x * d).norm(), 1e-12) << v;
    EXPECT_TRUE(flipped.row(v) == rest.row(v));
  }
}

TEST(SymmetryOps, IncompleteMapIsRefused) {
  SymmetryMap map;
  map.vertex_partner = {0, -1, -1};
  map.num_unmatched = 2;
  map.unmatched = {1, 2};
  const Mesh patch = test::make_planar_mixed_patch();
  EXPECT_THROW(SymmetryOps(*patch.topology, patch.positions, map, {}, "patch"), Error);
}

TEST(SymmetryNames, SwapsTheSideConventions) {
  EXPECT_EQ(flipped_sculpt_name("mouthSmile_L"), "mouthSmile_R");
  EXPECT_EQ(flipped_sculpt_name("eyeBlink_R"), "eyeBlink_L");
  EXPECT_EQ(flipped_sculpt_name("brow.L"), "brow.R");
  EXPECT_EQ(flipped_sculpt_name("LeftCheekPuff"), "RightCheekPuff");
  EXPECT_EQ(flipped_sculpt_name("cheek_right_up"), "cheek_left_up");
  EXPECT_EQ(flipped_sculpt_name("jawOpen"), "");
  EXPECT_EQ(flipped_sculpt_name("_L"), "");
  EXPECT_EQ(split_sculpt_names("smile")[0], "smile_L");
  EXPECT_EQ(split_sculpt_names("smile")[1], "smile_R");
  EXPECT_EQ(parse_mirror_side("-", "--keep"), MirrorSide::negative);
  EXPECT_THROW(parse_mirror_side("left", "--keep"), Error);
}

}  // namespace
}  // namespace sk
