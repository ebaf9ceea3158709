// End-to-end tests of `sculptkit-cli bandage`: OBJ and glTF round trips, and one-line errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "core/io/io.h"
#include "core/mesh/primitives.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

// A 12×12 grid in z = 0 whose vertices within 2.5 of (6, 6) are crumpled in z; written as OBJ.
std::string write_crumpled_grid(const std::string& dir, Positions* shape = nullptr) {
  Mesh grid = make_quad_grid(12, 12, 1.0);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> noise(-0.4, 0.4);
  for (int v = 0; v < grid.positions.rows(); ++v)
    if ((grid.positions.row(v) - Eigen::RowVector3d(6, 6, 0)).norm() < 2.5)
      grid.positions(v, 2) = noise(rng);
  const std::string path = dir + "/crumpled.obj";
  std::ofstream out(path);
  char line[128];
  for (int v = 0; v < grid.positions.rows(); ++v) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", grid.positions(v, 0),
                  grid.positions(v, 1), grid.positions(v, 2));
    out << line;
  }
  for (int f = 0; f < grid.topology->num_faces(); ++f) {
    out << 'f';
    for (int v : grid.topology->face(f)) out << ' ' << v + 1;
    out << '\n';
  }
  if (shape) *shape = grid.positions;
  return path;
}

TEST(CliBandage, FlattensACrumpledPatchOfAnObjAndKeepsTheRest) {
  const std::string dir = test::make_temp_dir("cli-bandage-obj");
  Positions input;
  const std::string in = write_crumpled_grid(dir, &input);
  for (const char* power : {"1", "2", "3"}) {
    const std::string out = dir + "/fixed" + power + ".obj";
    const auto r = test::run_cli("bandage --mesh " + in + " -o " + out +
                                 " --select sphere:6,6,0,2.9 --power " + power);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("bandaged"), std::string::npos);
    const Document doc = load_document(out);
    ASSERT_EQ(doc.rest.rows(), input.rows());
    for (int v = 0; v < input.rows(); ++v) {
      const bool selected = (input.row(v) - Eigen::RowVector3d(6, 6, 0)).norm() < 2.9;
      if (selected) {
        EXPECT_NEAR(doc.rest(v, 2), 0.0, 1e-9) << "vertex " << v << " power " << power;
      } else {
        EXPECT_EQ(doc.rest.row(v), input.row(v)) << "vertex " << v;
      }
    }
  }
}

TEST(CliBandage, FixesOneSculptOfAGltfAndKeepsEverythingElse) {
  const std::string dir = test::make_temp_dir("cli-bandage-gltf");
  ASSERT_EQ(test::run_cli("make-sample --out-dir " + dir + " --rings 40 --segments 16").exit_code,
            0);
  const std::string in = dir + "/sample_arm.glb", out = dir + "/fixed.glb";
  const auto r = test::run_cli("bandage --mesh " + in + " -o " + out +
                               " --sculpt elbow_bend_90 --select sphere:30,0,0,6 --laplacian uniform");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::expect_valid_gltf(out, in);
  const Document before = load_document(in), after = load_document(out);
  EXPECT_EQ(after.rest, before.rest);
  ASSERT_EQ(after.sculpts.size(), before.sculpts.size());
  int changed = 0;
  for (size_t s = 0; s < before.sculpts.size(); ++s) {
    const Positions& a = after.sculpt_positions(s);
    const Positions& b = before.sculpt_positions(s);
    if (before.sculpts[s].name != "elbow_bend_90") {
      EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-6) << before.sculpts[s].name;
      continue;
    }
    for (int v = 0; v < a.rows(); ++v) {
      const bool selected = (b.row(v) - Eigen::RowVector3d(30, 0, 0)).norm() < 6;
      if (!selected) {
        EXPECT_LE((a.row(v) - b.row(v)).norm(), 1e-6) << v;
      }
      changed += selected && (a.row(v) - b.row(v)).norm() > 1e-4;
    }
  }
  EXPECT_GT(changed, 10);
}

TEST(CliBandage, KeepVolumeGivesTheSculptItsRestVolumeBack) {
  const std::string dir = test::make_temp_dir("cli-bandage-volume");
  ASSERT_EQ(test::run_cli("make-sample --out-dir " + dir + " --rings 40 --segments 16").exit_code,
            0);
  const std::string in = dir + "/sample_arm.glb";
  const std::string select = " --sculpt elbow_bend_90 --select sphere:30,0,0,7";
  ASSERT_EQ(test::run_cli("bandage --mesh " + in + " -o " + dir + "/plain.glb" + select).exit_code, 0);
  const auto r = test::run_cli("bandage --mesh " + in + " -o " + dir + "/kept.glb" + select +
                               " --keep-volume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("keep volume: added back"), std::string::npos) << r.out;
  for (const char* name : {"/plain.glb", "/kept.glb"}) test::expect_valid_gltf(dir + name, in);
  auto sculpt_volume = [](const Document& doc) {
    for (const auto& sculpt : doc.sculpts)
      if (sculpt.name == "elbow_bend_90") return enclosed_volume(*doc.topology, sculpt.shape.positions(doc.rest));
    return 0.0;
  };
  const Document plain = load_document(dir + "/plain.glb"), kept = load_document(dir + "/kept.glb");
  const double rest_volume = enclosed_volume(*kept.topology, kept.rest);
  EXPECT_LT(sculpt_volume(plain), (1 - 1e-3) * rest_volume);
  EXPECT_NEAR(sculpt_volume(kept), rest_volume, 1e-6 * rest_volume);  // float32 positions in glTF
}

TEST(CliBandage, EmptySelectionIsANoOpWithAMessage) {
  const std::string dir = test::make_temp_dir("cli-bandage-empty");
  Positions input;
  const std::string in = write_crumpled_grid(dir, &input);
  const auto r = test::run_cli("bandage --mesh " + in + " -o " + dir + "/out.obj" +
                               " --select sphere:100,100,100,1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("empty selection"), std::string::npos) << r.err;
  EXPECT_EQ(load_document(dir + "/out.obj").rest, input);
}

TEST(CliBandage, BadSelectionsAndOptionsGiveOneLineErrors) {
  const std::string dir = test::make_temp_dir("cli-bandage-errors");
  const std::string in = write_crumpled_grid(dir);
  const std::string base = "bandage --mesh " + in + " -o " + dir + "/out.obj ";
  auto one_line_error = [](const test::CommandResult& r) {
    return r.err.rfind("sculptkit-cli: error: ", 0) == 0 && r.err.find('\n') == r.err.size() - 1;
  };
  const auto whole = test::run_cli(base + "--select all");
  EXPECT_EQ(whole.exit_code, 1);
  EXPECT_TRUE(one_line_error(whole)) << whole.err;
  EXPECT_NE(whole.err.find("connected component 0"), std::string::npos) << whole.err;

  const std::string index_file = dir + "/bad.txt";
  std::ofstream(index_file) << "3\n99999\n";
  const auto out_of_range = test::run_cli(base + "--select file:" + index_file);
  EXPECT_EQ(out_of_range.exit_code, 1);
  EXPECT_TRUE(one_line_error(out_of_range)) << out_of_range.err;
  EXPECT_NE(out_of_range.err.find("bad.txt"), std::string::npos) << out_of_range.err;

  Mesh other = make_quad_grid(3, 3);
  const std::string rest = dir + "/other.obj";
  {
    std::ofstream o(rest);
    for (int v = 0; v < other.positions.rows(); ++v)
      o << "v " << other.positions(v, 0) << ' ' << other.positions(v, 1) << " 0\n";
    for (int f = 0; f < other.topology->num_faces(); ++f) {
      o << 'f';
      for (int v : other.topology->face(f)) o << ' ' << v + 1;
      o << '\n';
    }
  }
  const auto mismatch = test::run_cli(base + "--select sphere:6,6,0,3 --rest " + rest);
  EXPECT_EQ(mismatch.exit_code, 1);
  EXPECT_TRUE(one_line_error(mismatch)) << mismatch.err;
  EXPECT_NE(mismatch.err.find("connectivity differs"), std::string::npos) << mismatch.err;

  EXPECT_EQ(test::run_cli(base + "--select sphere:6,6,0,3 --power 4").exit_code, 2);
  EXPECT_EQ(test::run_cli(base + "--select sphere:6,6,0,3 --laplacian cotan").exit_code, 2);
  const auto overwrite = test::run_cli("bandage --mesh " + in + " -o " + in + " --select all");
  EXPECT_EQ(overwrite.exit_code, 1);
  EXPECT_NE(overwrite.err.find("refusing to overwrite"), std::string::npos) << overwrite.err;
}

}  // namespace
}  // namespace sk
