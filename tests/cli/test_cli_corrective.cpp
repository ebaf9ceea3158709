// sculptkit-cli corrective and --pose/--as of bandage and relax: a bad pose or a character without
// a skin is one error line, exit 1, nothing written; a relax in pose appends a corrective whose
// skinning gives back the relaxed posed mesh; a posed OBJ from bandage gives the same corrective.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/io.h"
#include "core/rig/pose.h"
#include "core/rig/skin.h"
#include "tests/support/skinned_tube.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

namespace fs = std::filesystem;
using test::quoted;

struct Fixture {
  std::string dir, tube, plain;
  Fixture(const std::string& name) : dir(test::make_temp_dir(name)) {
    tube = test::write_skinned_tube(dir, "tube");
    test::SkinnedTube no_skin;
    no_skin.skinned = false;
    plain = test::write_skinned_tube(dir, "plain", no_skin);
  }
};

TEST(CliCorrective, BadPosesAndMissingSkinsAreOneLineAndWriteNothing) {
  const Fixture f("cli_corrective_bad");
  const std::string out = f.dir + "/out.glb";
  const std::string select = " --select sphere:1,0,0,0.3 -o " + quoted(out);
  const struct {
    std::string arguments, fragment;
  } cases[] = {
      {"bandage --mesh " + quoted(f.tube) + " --pose Walk@0.5 --as fix" + select, "no animation named 'Walk'"},
      {"bandage --mesh " + quoted(f.tube) + " --pose Bend@2 --as fix" + select, "outside animation 'Bend'"},
      {"relax --rest " + quoted(f.tube) + " --mesh " + quoted(f.plain) + " --pose Bend@0.5 --as fix" + select,
       "no skinned mesh"},
      {"bandage --mesh " + quoted(f.tube) + " --pose Bend --as fix" + select, "not NAME@SECONDS"},
      {"corrective --mesh " + quoted(f.plain) + " --pose Bend@1 --posed " + quoted(f.plain) + " --as fix -o " + quoted(out),
       "no skinned mesh"},
  };
  for (const auto& c : cases) {
    const test::CommandResult r = test::run_cli(c.arguments);
    EXPECT_EQ(r.exit_code, 1) << c.arguments << '\n' << r.err;
    EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.arguments;
  }
  EXPECT_EQ(test::run_cli("bandage --mesh " + quoted(f.tube) + " --pose Bend@1" + select).exit_code, 2);
  EXPECT_EQ(test::run_cli("bandage --mesh " + quoted(f.tube) + " --as fix" + select).exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliCorrective, RelaxInPoseStoresACorrectiveThatSkinsBackToTheRelaxedPose) {
  const Fixture f("cli_corrective_relax");
  const std::string args = "relax --rest " + quoted(f.tube) + " --mesh " + quoted(f.tube) +
                           " --pose Bend@1 --select sphere:1,0,0,0.35 --iterations 10 -o ";
  ASSERT_EQ(test::run_cli(args + quoted(f.dir + "/relaxed.obj")).exit_code, 0);
  const test::CommandResult r = test::run_cli(args + quoted(f.dir + "/out.glb") + " --as elbow_relax");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("corrective 'elbow_relax' at Bend@1"), std::string::npos) << r.out;
  test::expect_valid_gltf(f.dir + "/out.glb", f.tube);

  const Document relaxed = load_document(f.dir + "/relaxed.obj");
  const Document out = load_document(f.dir + "/out.glb");
  const Rig rig = read_rig(out);
  Pose pose = evaluate_pose(out, rig, {"Bend", 1});
  pose.weights[out.find_sculpt("elbow_relax")][0] = 1;
  const Positions posed = posed_positions(out, rig, pose);
  EXPECT_LT((posed - relaxed.rest).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT((posed_positions(out, rig, evaluate_pose(out, rig, {"Bend", 1})) - relaxed.rest).cwiseAbs().maxCoeff(), 1e-3);

  // The same fix through `corrective` from the posed OBJ.
  const test::CommandResult c = test::run_cli("corrective --mesh " + quoted(f.tube) + " --pose Bend@1 --posed " +
                                              quoted(f.dir + "/relaxed.obj") + " --as elbow_relax -o " +
                                              quoted(f.dir + "/from_obj.glb"));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  test::expect_valid_gltf(f.dir + "/from_obj.glb", f.tube);
  const Document from_obj = load_document(f.dir + "/from_obj.glb");
  EXPECT_EQ(from_obj.sculpts.back().shape.positions(from_obj.rest), out.sculpts.back().shape.positions(out.rest));
}

// A selection that reaches no vertex in pose moves nothing: the file is written back with its own
// targets only, not with an empty corrective.
TEST(CliCorrective, AnEditThatMovesNothingAddsNoCorrective) {
  const Fixture f("cli_corrective_empty");
  const test::CommandResult r = test::run_cli("bandage --mesh " + quoted(f.tube) +
                                              " --pose Bend@1 --as nothing --select sphere:100,100,100,1 -o " +
                                              quoted(f.dir + "/out.glb"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("corrective 'nothing' at Bend@1: the edit moved no vertex"), std::string::npos) << r.out;
  const Document in = load_document(f.tube), out = load_document(f.dir + "/out.glb");
  ASSERT_EQ(out.sculpts.size(), in.sculpts.size());
  EXPECT_EQ(out.find_sculpt("nothing"), -1);
  for (size_t i = 0; i < in.sculpts.size(); ++i) EXPECT_EQ(out.sculpt_positions(i), in.sculpt_positions(i));
  EXPECT_EQ(out.rest, in.rest);
  test::expect_valid_gltf(f.dir + "/out.glb", f.tube);
}

TEST(CliCorrective, ShapeWeightsAsGivenAreTheShapesUnderTheFix) {
  const Fixture f("cli_corrective_weights");
  const Document doc = load_document(f.tube);
  const Rig rig = read_rig(doc);
  Pose pose = evaluate_pose(doc, rig, {"Bend", 1});
  set_shape_weight(doc, pose, "Swell", 1.0);
  Positions fixed = posed_positions(doc, rig, pose);
  fixed.row(30) += Eigen::RowVector3d(0, 0, 0.02);
  write_obj_shape(doc, fixed, f.dir + "/fixed.obj");
  const std::string args = "corrective --mesh " + quoted(f.tube) + " --pose Bend@1 --posed " +
                           quoted(f.dir + "/fixed.obj") + " --as fix -o ";
  const test::CommandResult given = test::run_cli(args + quoted(f.dir + "/given.glb") + " --shape-weight Swell=1");
  ASSERT_EQ(given.exit_code, 0) << given.err;
  EXPECT_NE(given.out.find(": 1 vertices moved"), std::string::npos) << given.out;
  test::expect_valid_gltf(f.dir + "/given.glb", f.tube);
  // With the file's weight (0.25) the rest of the Swell becomes part of the fix.
  const test::CommandResult file_weights = test::run_cli(args + quoted(f.dir + "/file.glb"));
  ASSERT_EQ(file_weights.exit_code, 0) << file_weights.err;
  EXPECT_EQ(file_weights.out.find(": 1 vertices moved"), std::string::npos) << file_weights.out;
  test::expect_valid_gltf(f.dir + "/file.glb", f.tube);
  const test::CommandResult unknown = test::run_cli(args + quoted(f.dir + "/unknown.glb") + " --shape-weight Smile=1");
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("has no sculpt named 'Smile'"), std::string::npos) << unknown.err;
  EXPECT_FALSE(fs::exists(f.dir + "/unknown.glb"));
}

}  // namespace
}  // namespace sk
