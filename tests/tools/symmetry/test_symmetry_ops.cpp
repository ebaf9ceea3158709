#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/base/error.h"
#include "core/io/io.h"
#include "core/tools/symmetry/symmetry_ops.h"
#include "tests/tools/symmetry/symmetry_test_data.h"

namespace sk {
namespace {

double rms_displacement(const Positions& sculpt, const Positions& rest) {
  return test::rms_distance(sculpt, rest);
}

struct Ict {
  Document doc = test::ict_document({"mouthSmile_L", "mouthSmile_R", "eyeBlink_L", "eyeBlink_R"});
  Positions sculpt(const std::string& name) const {
    return doc.sculpt_positions(static_cast<size_t>(doc.find_sculpt(name)));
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

// Whether coordinate (v, c) of the halves carries the weighted shares of the displacement (to
// float rounding: shares of float displacements over a float rest are taken in float, and one
// below 2⁻²⁷ of the rest may go to the other half).
bool shared(const SplitSculpt& h, const Positions& rest, const Positions& whole, double w, int v, int c) {
  const double d = whole(v, c) - rest(v, c);
  const double tolerance =
      1e-12 + std::numeric_limits<float>::epsilon() * std::abs(d) + 0x1p-27 * std::abs(rest(v, c));
  return std::abs(h.left(v, c) - rest(v, c) - w * d) < tolerance &&
         std::abs(h.right(v, c) - rest(v, c) - (1 - w) * d) < tolerance;
}

template <class T>
void expect_exact_shares(std::mt19937& rng) {
  std::uniform_real_distribution<T> mantissa(-1, 1), weight(0, 1);
  std::uniform_int_distribution<int> exponent(-60, 20);
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    const T d = std::ldexp(mantissa(rng), exponent(rng));
    const T w = i % 7 == 0 ? T(i % 3) / 2 : weight(rng);  // 0, ½ and 1 among the random weights
    const auto [left, right] = split_displacement(d, w);
    ASSERT_EQ(left + right, d) << d << " " << w;
    ASSERT_EQ(static_cast<double>(left) + static_cast<double>(right), static_cast<double>(d));
    ASSERT_LE(std::abs(left), std::abs(d));
    ASSERT_LE(std::abs(right), std::abs(d));
    ASSERT_GE(left * d, 0);
    ASSERT_GE(right * d, 0);
    ASSERT_LE(std::abs(left - w * d), 2 * std::numeric_limits<T>::epsilon() * std::abs(d));
    if (w == 0) {
      ASSERT_EQ(left, 0);
    }
    if (w == 1) {
      ASSERT_EQ(right, 0);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 200000);
}

TEST(SymmetryOps, SplitDisplacementSharesAddUpExactly) {
  std::mt19937 rng(11);
  expect_exact_shares<float>(rng);
  expect_exact_shares<double>(rng);
}

// Split then combine on the ICT face: over its float rest as a glTF document holds it, every
// coordinate comes back bit for bit; over the OBJ's double rest, all but the coordinates no pair
// of doubles can share (the halves on a coarser grid of doubles than the sculpt), which come back
// within an ulp.
void expect_split_combines(const Document& doc, double width, bool float_rest) {
  const Positions& rest = doc.rest;
  const SymmetryOps ops(*doc.topology, rest, compute_symmetry_map(*doc.topology, rest, {}), {}, "ict");
  for (const char* name : {"mouthSmile_L", "mouthSmile_R", "eyeBlink_L"}) {
    const Positions& sculpt = doc.sculpt_positions(static_cast<size_t>(doc.find_sculpt(name)));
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
        EXPECT_TRUE(shared(halves, rest, sculpt, w, v, c)) << name << " vertex " << v << " coordinate " << c;
        if (sculpt(v, c) == rest(v, c)) continue;
        ++moving;
        if (combined(v, c) == sculpt(v, c)) continue;
        ++inexact;
        const double larger = std::max(std::abs(rest(v, c)), std::abs(sculpt(v, c)));
        EXPECT_LE(std::abs(combined(v, c) - sculpt(v, c)), std::nextafter(larger, INFINITY) - larger);
      }
    }
    std::printf("%s rest, %s: %d of %d moving coordinates bit-exact\n", float_rest ? "float" : "double", name,
                moving - inexact, moving);
    EXPECT_GT(moving, 20000);
    EXPECT_EQ(inexact, halves.num_inexact);
    EXPECT_LT(inexact, float_rest ? 1 : 0.005 * moving);
  }
}

TEST(SymmetryOps, SplitHalvesCombineBitForBit) {
  const Ict ict;
  const std::string path = test::make_temp_dir("symmetry-split-float") + "/face.glb";
  save_document(ict.doc, path);
  const Document from_gltf = load_document(path);
  ASSERT_TRUE((from_gltf.rest.cast<float>().cast<double>().array() == from_gltf.rest.array()).all());
  expect_split_combines(from_gltf, 2.0, true);
  expect_split_combines(ict.doc, 2.0, false);
}

// Each half of a symmetric sculpt is the other half's flip.
TEST(SymmetryOps, HalvesOfASymmetricSculptAreEachOthersFlip) {
  const Ict ict;
  const Positions& rest = ict.doc.rest;
  const SymmetryOps ops(*ict.doc.topology, rest, compute_symmetry_map(*ict.doc.topology, rest, {}), {}, "ict");
  const Positions symmetric = ops.mirror(ict.sculpt("mouthSmile_L"), MirrorSide::positive);
  const SplitSculpt halves = ops.split(symmetric, 2.0);
  const double scale = (symmetric - rest).cwiseAbs().maxCoeff();
  std::printf("flip(L) vs R: %.3g of the largest displacement\n",
              test::max_distance(ops.flip(halves.left), halves.right) / scale);
  EXPECT_LT(test::max_distance(ops.flip(halves.left), halves.right), 1e-12 * scale);
  EXPECT_LT(test::max_distance(ops.flip(halves.right), halves.left), 1e-12 * scale);
  EXPECT_GT(test::rms_distance(halves.left, rest), 0.4 * test::rms_distance(symmetric, rest));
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
  EXPECT_EQ(combined_sculpt_name("smile_L"), "smile");
  EXPECT_EQ(combined_sculpt_name("brow.R"), "brow");
  EXPECT_EQ(combined_sculpt_name("jawOpen"), "jawOpen_combined");
  EXPECT_EQ(parse_mirror_side("-", "--keep"), MirrorSide::negative);
  EXPECT_THROW(parse_mirror_side("left", "--keep"), Error);
}

}  // namespace
}  // namespace sk
