// End-to-end tests of `sculptkit-cli symmetry`: map, flip, mirror, split and combine on the ICT face
// through its OBJ files and through a glTF document, and one-line errors that write nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/document_parts.h"
#include "core/io/io.h"
#include "core/tools/symmetry/symmetry_ops.h"
#include "tests/io/gltf/scene_fixture.h"
#include "tests/support/test_support.h"
#include "tests/tools/symmetry/symmetry_test_data.h"

namespace sk {
namespace {

using test::quoted;

std::string neutral() { return quoted(test::ict_file("generic_neutral_mesh")); }
std::string ict(const std::string& stem) { return quoted(test::ict_file(stem)); }

double relative_rms(const Positions& got, const Positions& want, const Positions& rest) {
  return test::rms_distance(got, want) / test::rms_distance(want, rest);
}

// The ICT face as a glTF document holding the left-side sculpts only.
std::string write_left_sculpts_glb(const std::string& dir) {
  const std::string path = dir + "/face.glb";
  save_document(test::ict_document({"mouthSmile_L", "eyeBlink_L"}), path);
  return path;
}

TEST(CliSymmetry, MapPrintsWhatTheCoreFinds) {
  const Document doc = test::ict_document({});
  for (const char* by : {"topology", "position"}) {
    SymmetryMapOptions options;
    options.match = parse_symmetry_match(by, "--by");
    const SymmetryMap map = compute_symmetry_map(*doc.topology, doc.rest, options);
    const auto r = test::run_cli("symmetry map --mesh " + neutral() + " --by " + by);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    char expected[128];
    std::snprintf(expected, sizeof expected, "matched %.2f%% of the vertices by %s (%d of %d), %d on the seam, %d unmatched",
                  100 * map.matched_fraction(), by, map.num_vertices() - map.num_unmatched,
                  map.num_vertices(), map.num_seam, map.num_unmatched);
    EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
  }
}

TEST(CliSymmetry, ObjFlipMatchesTheArtistsOtherSide) {
  const std::string dir = test::make_temp_dir("cli-symmetry-obj-flip");
  const std::string out = dir + "/flipped.obj";
  const auto r = test::run_cli("symmetry flip --mesh " + neutral() + " --sculpt " + ict("eyeBlink_L") +
                               " -o " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Document doc = test::ict_document({"eyeBlink_L", "eyeBlink_R"});
  const Positions flipped = load_document(out).rest;
  EXPECT_LT(relative_rms(flipped, doc.sculpt_positions(1), doc.rest), 0.05);
  const SymmetryOps ops(*doc.topology, doc.rest, compute_symmetry_map(*doc.topology, doc.rest, {}), {}, "ict");
  EXPECT_TRUE((flipped.array() == ops.flip(doc.sculpt_positions(0)).array()).all());
}

TEST(CliSymmetry, GltfFlipAddsTheOtherSideAndMirrorReplacesInPlace) {
  const std::string dir = test::make_temp_dir("cli-symmetry-gltf");
  const std::string in = write_left_sculpts_glb(dir), flipped = dir + "/flipped.glb", mirrored = dir + "/mirrored.glb";
  auto r = test::run_cli("symmetry flip --mesh " + quoted(in) + " --sculpt mouthSmile_L -o " + quoted(flipped));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("added sculpt 'mouthSmile_R'"), std::string::npos) << r.out;
  test::expect_valid_gltf(flipped, in);
  const Document out = load_document(flipped);
  const Document artist = test::ict_document({"mouthSmile_R"});
  ASSERT_GE(out.find_sculpt("mouthSmile_R"), 0);
  EXPECT_LT(relative_rms(out.sculpt_positions(out.find_sculpt("mouthSmile_R")), artist.sculpt_positions(0),
                         artist.rest), 0.05);
  r = test::run_cli("symmetry mirror --mesh " + quoted(flipped) + " --sculpt mouthSmile_R --keep - -o " +
                    quoted(mirrored));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::expect_valid_gltf(mirrored, flipped);
  const Document m = load_document(mirrored);
  ASSERT_EQ(m.sculpts.size(), out.sculpts.size());
  const Positions& symmetric = m.sculpt_positions(m.find_sculpt("mouthSmile_R"));
  const SymmetryOps ops(*m.topology, m.rest, compute_symmetry_map(*m.topology, m.rest, {}), {}, "m");
  // The result is symmetric: its flip is itself (to the glTF's float precision).
  EXPECT_LT(test::max_distance(ops.flip(symmetric), symmetric), 1e-5);
  EXPECT_GT(test::rms_distance(symmetric, m.rest), 1.3 * test::rms_distance(artist.sculpt_positions(0), artist.rest));
}

TEST(CliSymmetry, ObjSplitThenCombineGivesTheSculptBack) {
  const std::string dir = test::make_temp_dir("cli-symmetry-split");
  auto r = test::run_cli("symmetry split --mesh " + neutral() + " --sculpt " + ict("mouthSmile_L") +
                         " --width 2 -o " + quoted(dir + "/smile.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::folder_listing(dir), (std::set<std::string>{"smile_L.obj", "smile_R.obj"}));
  const Document doc = test::ict_document({"mouthSmile_L"});
  const SymmetryOps ops(*doc.topology, doc.rest, compute_symmetry_map(*doc.topology, doc.rest, {}), {}, "ict");
  const SplitSculpt halves = ops.split(doc.sculpt_positions(0), 2);
  EXPECT_TRUE((load_document(dir + "/smile_L.obj").rest.array() == halves.left.array()).all());
  EXPECT_TRUE((load_document(dir + "/smile_R.obj").rest.array() == halves.right.array()).all());
  r = test::run_cli("symmetry combine --mesh " + neutral() + " --sculpt " + quoted(dir + "/smile_L.obj") +
                    " --sculpt " + quoted(dir + "/smile_R.obj") + " -o " + quoted(dir + "/smile.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Positions combined = load_document(dir + "/smile.obj").rest;
  EXPECT_EQ(((combined.array() != doc.sculpt_positions(0).array()).count()), halves.num_inexact);
  EXPECT_LT(test::max_distance(combined, doc.sculpt_positions(0)), 1e-14);
}

// Through files: the glTF's float deltas split into float shares, written and read back, and
// combined by a second run into a document whose sculpt is the original's bit for bit.
TEST(CliSymmetry, GltfSplitThenCombineGivesTheSculptBackBitForBit) {
  const std::string dir = test::make_temp_dir("cli-symmetry-gltf-split");
  const std::string in = write_left_sculpts_glb(dir), out = dir + "/split.glb", back = dir + "/combined.glb";
  auto r = test::run_cli("symmetry split --mesh " + quoted(in) + " --sculpt mouthSmile_L --width 2 -o " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("within an ulp"), std::string::npos) << r.out;
  test::expect_valid_gltf(out, in);
  const Document original = load_document(in), split = load_document(out);
  ASSERT_GE(split.find_sculpt("mouthSmile_L_L"), 0);
  const Positions& left = split.sculpt_positions(split.find_sculpt("mouthSmile_L_L"));
  const Positions& right = split.sculpt_positions(split.find_sculpt("mouthSmile_L_R"));
  const Positions& whole = original.sculpt_positions(original.find_sculpt("mouthSmile_L"));
  EXPECT_TRUE((split.rest.array() == original.rest.array()).all());
  // The halves as written are what the core makes of the document's sculpt.
  const SymmetryOps ops(*original.topology, original.rest,
                        compute_symmetry_map(*original.topology, original.rest, {}), {}, "face");
  const SplitSculpt halves = ops.split(whole, 2);
  EXPECT_EQ(halves.num_inexact, 0);
  EXPECT_TRUE((left.array() == halves.left.array()).all());
  EXPECT_TRUE((right.array() == halves.right.array()).all());
  // Each half carries a real part of the smile, and nothing past the band on the other side.
  EXPECT_GT(test::rms_distance(left, split.rest), 0.5 * test::rms_distance(whole, split.rest));
  EXPECT_GT(test::rms_distance(right, split.rest), 0.05 * test::rms_distance(whole, split.rest));
  for (int v = 0; v < split.rest.rows(); ++v) {
    if (split.rest(v, 0) > 1) {
      EXPECT_TRUE(right.row(v) == split.rest.row(v)) << v;
    }
    if (split.rest(v, 0) < -1) {
      EXPECT_TRUE(left.row(v) == split.rest.row(v)) << v;
    }
  }
  r = test::run_cli("symmetry combine --mesh " + quoted(out) + " --sculpt mouthSmile_L_L --sculpt mouthSmile_L_R --as smile -o " +
                    quoted(back));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::expect_valid_gltf(back, out);
  const Document combined = load_document(back);
  ASSERT_GE(combined.find_sculpt("smile"), 0);
  const Positions& sum = combined.sculpt_positions(combined.find_sculpt("smile"));
  EXPECT_EQ((sum.array() != whole.array()).count(), 0);
  // The original sculpt, carried through two writes, is unchanged as well.
  const Positions& whole_again = combined.sculpt_positions(combined.find_sculpt("mouthSmile_L"));
  EXPECT_TRUE((whole_again.array() == whole.array()).all());
}

// The ICT face and its smile with a patch of quads on the left cheek split into triangles, as
// lopsided.obj and lopsided_smile.obj.
std::string write_asymmetric_topology(const std::string& dir) {
  Document doc = test::ict_document({"mouthSmile_L"});
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < doc.topology->num_faces(); ++f) {
    const auto v = doc.topology->face(f);
    if (v.size() == 4 && doc.rest(v[0], 0) > 3 && doc.rest(v[0], 0) < 6 && std::abs(doc.rest(v[0], 1) + 1) < 3) {
      faces.push_back({v[0], v[1], v[2]});
      faces.push_back({v[0], v[2], v[3]});
    } else {
      faces.emplace_back(v.begin(), v.end());
    }
  }
  Document plain;
  plain.topology = std::make_shared<Topology>(doc.num_vertices(), faces);
  plain.rest = doc.rest;
  const std::string path = dir + "/lopsided.obj";
  save_document(plain, path);
  plain.rest = doc.sculpt_positions(0);
  save_document(plain, dir + "/lopsided_smile.obj");
  return path;
}

TEST(CliSymmetry, NonSymmetricMeshIsOneLineAndWritesNothing) {
  const std::string dir = test::make_temp_dir("cli-symmetry-bad");
  const std::string mesh = write_asymmetric_topology(dir);
  const std::string out = dir + "/out.obj";
  // The message states the core's matched fraction and count.
  const Document lopsided = load_document(mesh);
  const SymmetryMap core = compute_symmetry_map(*lopsided.topology, lopsided.rest, {});
  ASSERT_FALSE(core.complete());
  char fraction[96];
  std::snprintf(fraction, sizeof fraction, "%.1f%% of the vertices matched (%d of %d)", 100 * core.matched_fraction(),
                core.num_vertices() - core.num_unmatched, core.num_vertices());
  for (const char* action : {"flip", "mirror", "split"}) {
    const auto r = test::run_cli(std::string("symmetry ") + action + " --mesh " + quoted(mesh) + " --sculpt " +
                                 quoted(dir + "/lopsided_smile.obj") + " -o " + quoted(out));
    EXPECT_EQ(r.exit_code, 1) << action;
    EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(mesh + ": is not mirror-symmetric by topology: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(fraction), std::string::npos) << r.err;
  }
  EXPECT_EQ(test::folder_listing(dir), (std::set<std::string>{"lopsided.obj", "lopsided_smile.obj"}));
  // The sample arm lies along x: it has symmetries, but none about x = 0.
  const auto arm = test::run_cli("symmetry flip --mesh " + quoted(test::source_dir() + "/assets/sample_arm.glb") +
                                 " --sculpt elbow_bend_90 --as flipped -o " + quoted(dir + "/arm.glb"));
  EXPECT_EQ(arm.exit_code, 1);
  EXPECT_NE(arm.err.find("sample_arm.glb: is not mirror-symmetric by topology: "), std::string::npos) << arm.err;
  const auto map = test::run_cli("symmetry map --mesh " + quoted(mesh));
  EXPECT_EQ(map.exit_code, 0);
  EXPECT_NE(map.out.find("unmatched vertices:"), std::string::npos) << map.out;
}

TEST(CliSymmetry, BadUsageAndMissingSculpts) {
  const std::string dir = test::make_temp_dir("cli-symmetry-usage");
  const std::string in = write_left_sculpts_glb(dir), out = dir + "/out.glb";
  auto r = test::run_cli("symmetry spin --mesh " + quoted(in));
  EXPECT_EQ(r.exit_code, 2);
  r = test::run_cli("symmetry flip --mesh " + quoted(in) + " --sculpt mouthSmile_L --width 2 -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 2);
  r = test::run_cli("symmetry map --mesh " + quoted(in) + " --plane 0,0,0,1");
  EXPECT_EQ(r.exit_code, 2);
  r = test::run_cli("symmetry flip --mesh " + quoted(in) + " --sculpt noSuchShape_L -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "sculptkit-cli: error: " + in + ": has no sculpt named 'noSuchShape_L'\n");
  r = test::run_cli("symmetry mirror --mesh " + quoted(in) + " --sculpt mouthSmile_L --keep left -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
  r = test::run_cli("symmetry mirror --mesh " + quoted(in) + " --sculpt mouthSmile_L -o " + quoted(in));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(test::folder_listing(dir), (std::set<std::string>{"face.glb"}));
}

// A body cube centred on the plane x = 0 and two eye cubes (meshes of their own) mirrored across it.
// The left eye's mesh carries blink_L; the body's carries a blink_R of its own, the right eye's none.
std::string write_eyes_scene(const std::string& dir) {
  test::SceneBuilder b;
  std::vector<Eigen::Vector3f> body_blink(8, Eigen::Vector3f::Zero()), eye_blink(8, Eigen::Vector3f::Zero());
  body_blink[0] = Eigen::Vector3f(0, 0, 0.1f);
  eye_blink[7] = Eigen::Vector3f(0.05f, -0.25f, 0);
  b.add_root(b.add_node("Body", b.add_cube_mesh("BodyMesh", {-0.5f, -0.5f, -0.5f}, {{"blink_R", body_blink}})));
  b.add_root(b.add_node("EyeL", b.add_cube_mesh("EyeLMesh", {2, 0, 0}, {{"blink_L", eye_blink}})));
  b.add_root(b.add_node("EyeR", b.add_cube_mesh("EyeRMesh", {-3, 0, 0})));
  return b.write(dir + "/eyes.gltf");
}

TEST(CliSymmetry, FlipChangesOnlyTheSourcesPartsAndTheirPartners) {
  const std::string dir = test::make_temp_dir("cli-symmetry-parts");
  const std::string in = write_eyes_scene(dir), out = dir + "/flipped.gltf";
  const auto r = test::run_cli("symmetry flip --mesh " + quoted(in) + " --sculpt blink_L --by position -o " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("acts on EyeL, EyeR\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("replaced sculpt 'blink_R'"), std::string::npos) << r.out;
  test::expect_valid_gltf(out, in);
  const Document before = load_document(in), after = load_document(out);
  const std::vector<Part> parts = document_parts(after);
  ASSERT_EQ(parts.size(), 3u);
  const auto rows = [](const Positions& x, const Part& p) { return x.middleRows(p.first_vertex, p.vertex_count); };
  const Positions& old_right = before.sculpt_positions(static_cast<size_t>(before.find_sculpt("blink_R")));
  const Positions& new_right = after.sculpt_positions(static_cast<size_t>(after.find_sculpt("blink_R")));
  const Positions& left = before.sculpt_positions(static_cast<size_t>(before.find_sculpt("blink_L")));
  // The body, which does not carry blink_L, keeps its own blink_R.
  EXPECT_EQ(rows(new_right, parts[0]), rows(old_right, parts[0]));
  EXPECT_GT((rows(old_right, parts[0]) - rows(before.rest, parts[0])).cwiseAbs().maxCoeff(), 0.05);
  // The right eye gets the left eye's blink mirrored in x: same size, x displacement negated.
  const Positions left_d = rows(left, parts[1]) - rows(before.rest, parts[1]);
  const Positions right_d = rows(new_right, parts[2]) - rows(after.rest, parts[2]);
  EXPECT_NEAR(right_d.colwise().sum()(0), -left_d.colwise().sum()(0), 1e-6);
  EXPECT_NEAR(right_d.colwise().sum()(1), left_d.colwise().sum()(1), 1e-6);
  EXPECT_NEAR(right_d.norm(), left_d.norm(), 1e-6);
  EXPECT_EQ(rows(new_right, parts[1]), rows(after.rest, parts[1]));
}

}  // namespace
}  // namespace sk
