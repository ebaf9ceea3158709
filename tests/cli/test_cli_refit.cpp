// End-to-end test of `sculptkit-cli refit` on the sample arm: thickening the forearm of the
// neutral must carry every sculpt along, close to posing the edited arm with the same skinning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/base/atomic_file.h"
#include "core/io/io.h"
#include "core/samples/procedural_arm.h"
#include "core/tools/transfer/transfer.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

using test::quoted;

// The rest arm with its forearm 1.4× thicker, ramping in over the elbow (model space: +X).
Positions thicken_forearm(const Arm& arm) {
  Positions edited = arm.rest.positions;
  const double elbow = arm.params.upper_length;
  for (int v = 0; v < edited.rows(); ++v) {
    const double x = edited(v, 0);
    const double ramp = std::clamp((x - elbow) / 6.0, 0.0, 1.0);
    edited(v, 1) *= 1 + 0.4 * ramp;
    edited(v, 2) *= 1 + 0.4 * ramp;
  }
  return edited;
}

double rms(const Positions& a, const Positions& b) {
  return std::sqrt((a - b).rowwise().squaredNorm().mean());
}

TEST(CliRefit, ThickerForearmFollowsTheSkinnedBendOfTheEditedArm) {
  const std::string dir = test::make_temp_dir("cli-refit");
  const ArmParams params;
  Document character = make_sample_document(params);
  character.format = FileFormat::glb;
  save_document(character, dir + "/arm.glb");
  Arm edited_arm = make_arm(params);
  const Positions old_rest = edited_arm.rest.positions;
  edited_arm.rest.positions = thicken_forearm(edited_arm);
  write_obj_shape(character, edited_arm.rest.positions, dir + "/edited.obj");

  const auto r = test::run_cli("refit --document " + quoted(dir + "/arm.glb") + " --new-rest " +
                               quoted(dir + "/edited.obj") + " -o " + quoted(dir + "/refit.glb"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::expect_valid_gltf(dir + "/refit.glb", dir + "/arm.glb");
  const Document refit = load_document(dir + "/refit.glb");
  ASSERT_EQ(refit.sculpts.size(), character.sculpts.size());
  EXPECT_LE((refit.rest - edited_arm.rest.positions).cwiseAbs().maxCoeff(), 1e-5);  // float file
  const struct { const char* name; double elbow, shoulder; } poses[] = {
      {"elbow_bend_90", 90, 0}, {"elbow_bend_135", 135, 0}, {"shoulder_raise_60", 0, 60},
      {"elbow_bend_90_shoulder_45", 90, 45}};
  for (const auto& pose : poses) {
    const int index = refit.find_sculpt(pose.name);
    ASSERT_GE(index, 0) << pose.name;
    const Positions expected = pose_arm(edited_arm, pose.elbow, pose.shoulder);
    const Positions& got = refit.sculpt_positions(index);
    // The naive refit: the old sculpt's offsets added to the new rest (the thickening does not
    // turn with the forearm).
    const Positions offsets =
        edited_arm.rest.positions + (character.sculpt_positions(character.find_sculpt(pose.name)) - old_rest);
    const double error = rms(got, expected), naive = rms(offsets, expected);
    const double motion = rms(expected, edited_arm.rest.positions);
    std::printf("%-26s refit %.4f, offsets %.4f, motion %.3f\n", pose.name, error, naive, motion);
    EXPECT_LT(error, 0.03 * motion) << pose.name;
    EXPECT_LT(error, 0.5 * naive) << pose.name;
  }
}

// The CLI refits one block of sculpts_per_solve sculpts at a time (only that block's full positions
// held): more sculpts than one block give the file of one transfer_sculpts call for them all.
TEST(CliRefit, MoreSculptsThanOneSolveBlockGiveTheOneCallFile) {
  const std::string dir = test::make_temp_dir("cli-refit-blocks");
  const ArmParams params;
  Document character = make_sample_document(params);
  const int samples = static_cast<int>(character.sculpts.size());
  const int count = transfer_settings::sculpts_per_solve.fallback + 2;
  for (int k = samples; k < count; ++k) {  // the sample sculpts again, each by its own amount
    const Positions sample = character.sculpt_positions(k % samples);
    character.add_sculpt("scaled_" + std::to_string(k), character.rest + (sample - character.rest) * (0.5 + k / double(count)));
  }
  character.format = FileFormat::glb;
  save_document(character, dir + "/arm.glb");
  write_obj_shape(character, thicken_forearm(make_arm(params)), dir + "/edited.obj");

  Document expected = load_document(dir + "/arm.glb");
  const Document edited = load_document(dir + "/edited.obj");
  const std::vector<Positions> sculpts = sculpt_shapes(expected);
  std::vector<const Positions*> pointers;
  for (const Positions& s : sculpts) pointers.push_back(&s);
  const TransferResult all =
      transfer_sculpts(precompute_transfer_target(expected.topology, edited.rest), expected.rest, pointers);
  ASSERT_EQ(all.sculpts.size(), static_cast<size_t>(count));
  expected.rest = edited.rest;
  for (int k = 0; k < count; ++k) expected.set_sculpt_positions(k, all.sculpts[k]);
  std::filesystem::create_directories(dir + "/out");
  std::filesystem::create_directories(dir + "/expected");
  for (const std::string file : {"refit.glb", "refit.gltf"}) {
    const auto r = test::run_cli("refit --document " + quoted(dir + "/arm.glb") + " --new-rest " +
                                 quoted(dir + "/edited.obj") + " -o " + quoted(dir + "/out/" + file));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    save_document(expected, dir + "/expected/" + file);
    EXPECT_EQ(read_file_bytes(dir + "/out/" + file), read_file_bytes(dir + "/expected/" + file)) << file;
  }
}

}  // namespace
}  // namespace sk
