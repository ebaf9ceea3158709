// End-to-end tests of `sculptkit-cli transfer` and `sculptkit-cli compare` on the ICT face.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/io/io.h"
#include "tests/support/test_support.h"
#include "core/tools/transfer/transfer.h"

namespace sk {
namespace {

namespace fs = std::filesystem;

using test::count_lines;
using test::quoted;

std::string ict(const std::string& name) { return test::ict_dir() + "/" + name + ".obj"; }

// Every line of an OBJ except the vertex positions.
std::string non_vertex_lines(const std::string& path) {
  std::istringstream in(read_file_bytes(path));
  std::string line, kept;
  while (std::getline(in, line))
    if (line.rfind("v ", 0) != 0) kept += line + "\n";
  return kept;
}

TEST(CliTransfer, ObjRouteWritesTargetLayoutAndMatchesCore) {
  const std::string dir = test::make_temp_dir("cli-transfer-obj");
  const auto r = test::run_cli("transfer --source-rest " + quoted(ict("generic_neutral_mesh")) +
                               " --sculpt " + quoted(ict("jawOpen")) + " --sculpt " +
                               quoted(ict("eyeBlink_L")) + " --target-rest " +
                               quoted(ict("identity002")) + " --out-dir " + quoted(dir + "/out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("transferred 2 sculpts (pixar)"), std::string::npos) << r.out;
  const Document source = load_document(ict("generic_neutral_mesh"));
  const Document target = load_document(ict("identity002"));
  const Document jaw = load_document(ict("jawOpen")), blink = load_document(ict("eyeBlink_L"));
  const Positions* sculpts[] = {&jaw.rest, &blink.rest};
  const TransferResult expected =
      transfer_sculpts(precompute_transfer_target(target.topology, target.rest), source.rest, sculpts);
  const double diag = bounding_box_diagonal(target.rest);
  int i = 0;
  for (const char* name : {"jawOpen.obj", "eyeBlink_L.obj"}) {
    const std::string out = dir + "/out/" + name;
    ASSERT_TRUE(fs::exists(out)) << out;
    EXPECT_EQ(non_vertex_lines(out), non_vertex_lines(ict("identity002")));  // faces, UVs, groups
    const Document written = load_document(out);
    EXPECT_LE((written.rest - expected.sculpts[i++]).cwiseAbs().maxCoeff(), 1e-6 * diag) << name;
  }
}

TEST(CliTransfer, GltfRouteKeepsNamesAndStaticParts) {
  const std::string dir = test::make_temp_dir("cli-transfer-gltf");
  const Document neutral = load_document(ict("generic_neutral_mesh"));
  Document source;
  source.format = FileFormat::gltf;
  source.topology = neutral.topology;
  source.rest = neutral.rest;
  for (const char* name : {"jawOpen", "eyeBlink_L", "mouthSmile_R"})
    source.add_sculpt(name, load_document(ict(name)).rest);
  save_document(source, dir + "/source.gltf");
  // Target: a new identity, rotated 90° about Y and moved.
  Positions identity = neutral.rest + 0.9 * (load_document(ict("identity003")).rest - neutral.rest);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  identity = Positions((identity * Q.transpose()).rowwise() + Eigen::RowVector3d(30, 0, 0));
  Document target;
  target.format = FileFormat::gltf;
  target.topology = neutral.topology;
  target.rest = identity;
  target.add_sculpt("jawOpen", identity);  // replaced by the transfer
  save_document(target, dir + "/target.gltf");

  const auto r = test::run_cli("transfer --source " + quoted(dir + "/source.gltf") + " --target " +
                               quoted(dir + "/target.gltf") + " -o " + quoted(dir + "/out.gltf") +
                               " --only jawOpen,eyeBlink_L");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::expect_valid_gltf(dir + "/out.gltf", dir + "/target.gltf");
  const Document out = load_document(dir + "/out.gltf");
  const Document target_loaded = load_document(dir + "/target.gltf");
  ASSERT_EQ(out.sculpts.size(), 2u);
  EXPECT_EQ(out.sculpts[0].name, "jawOpen");
  EXPECT_EQ(out.sculpts[1].name, "eyeBlink_L");
  const Topology& topo = *out.topology;
  const double diag = bounding_box_diagonal(out.rest);
  for (const Sculpt& s : out.sculpts) {
    const Positions s_positions = s.shape.positions(out.rest);
    EXPECT_TRUE(s_positions.allFinite());
    const Positions src_positions = source.sculpt_positions(source.find_sculpt(s.name));
    // Parts the source sculpt does not touch are unchanged in the written target.
    std::vector<char> touched(topo.num_components(), 0);
    for (int v = 0; v < topo.num_vertices(); ++v)
      if ((src_positions.row(v) - neutral.rest.row(v)).norm() > 1e-5) touched[topo.component()[v]] = 1;
    double untouched_drift = 0, moved = 0;
    for (int v = 0; v < topo.num_vertices(); ++v) {
      const double d = (s_positions.row(v) - target_loaded.rest.row(v)).norm();
      if (!touched[topo.component()[v]]) untouched_drift = std::max(untouched_drift, d);
      else moved = std::max(moved, d);
    }
    EXPECT_LE(untouched_drift, 1e-6 * diag) << s.name;
    EXPECT_GT(moved, 0.5) << s.name;
  }

  // For the Blender import test (tests/scripts_transfer.cmake): the same result as a .glb.
  if (const char* blender_dir = std::getenv("SK_TRANSFER_BLENDER_OUT")) {
    const auto g = test::run_cli("transfer --source " + quoted(dir + "/source.gltf") + " --target " +
                                 quoted(dir + "/target.gltf") + " -o " +
                                 quoted(std::string(blender_dir) + "/transfer.glb") +
                                 " --only jawOpen,eyeBlink_L");
    ASSERT_EQ(g.exit_code, 0) << g.err;
  }
}

TEST(CliTransfer, BadInputsAreOneLineErrors) {
  const std::string dir = test::make_temp_dir("cli-transfer-errors");
  std::ofstream(dir + "/quad.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  const std::string base = "transfer --source-rest " + quoted(ict("generic_neutral_mesh")) +
                           " --sculpt " + quoted(ict("jawOpen"));
  // Mismatched connectivity names both files, the counts and the first differing face.
  auto r = test::run_cli(base + " --target-rest " + quoted(dir + "/quad.obj") + " --out-dir " +
                         quoted(dir + "/out"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("generic_neutral_mesh.obj"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("quad.obj"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("26719 vertices"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("4 vertices"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("first differing face 0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out/jawOpen.obj"));

  r = test::run_cli(base + " --target-rest " + quoted(ict("identity000")) + " --out-dir " +
                    quoted(dir) + " --method arap");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown transfer method 'arap'"), std::string::npos) << r.err;

  // Writing into the data folder would replace the sculpt input itself.
  r = test::run_cli(base + " --target-rest " + quoted(ict("identity000")) + " --out-dir " +
                    quoted(test::ict_dir()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("refusing to overwrite"), std::string::npos) << r.err;

  r = test::run_cli(base + " --out-dir " + quoted(dir));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing --target-rest"), std::string::npos) << r.err;
  r = test::run_cli("transfer --source a.gltf --target b.gltf -o out.obj");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(CliCompare, DistancesAndAlignment) {
  const std::string dir = test::make_temp_dir("cli-compare");
  const Document neutral = load_document(ict("generic_neutral_mesh"));
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Positions moved = (neutral.rest * Q.transpose()).rowwise() + Eigen::RowVector3d(1, 2, 3);
  write_obj_shape(neutral, moved, dir + "/moved.obj");
  const std::string args = quoted(dir + "/moved.obj") + " " + quoted(ict("generic_neutral_mesh"));
  auto value_after = [](const std::string& out, const std::string& key) {
    const size_t at = out.find(key);
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + key.size()));
  };
  auto r = test::run_cli("compare " + args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double raw = value_after(r.out, "rms: ");
  EXPECT_GT(raw, 1.0);
  r = test::run_cli("compare " + args + " --align translation");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(value_after(r.out, "rms: "), 0.1);
  EXPECT_LT(value_after(r.out, "rms: "), raw);
  r = test::run_cli("compare " + args + " --align rigid");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(value_after(r.out, "rms: "), 1e-4);
  EXPECT_LT(value_after(r.out, "max: "), 1e-4);
  r = test::run_cli("compare " + quoted(ict("jawOpen")) + " " + quoted(ict("generic_neutral_mesh")));
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NEAR(value_after(r.out, "max: "), 4.19865, 1e-4);  // jawOpen's largest vertex motion
  r = test::run_cli("compare " + args + " --align shear");
  EXPECT_EQ(r.exit_code, 1);
  r = test::run_cli("compare " + quoted(ict("jawOpen")));
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace sk
