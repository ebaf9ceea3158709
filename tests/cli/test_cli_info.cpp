#include <gtest/gtest.h>

#include "tests/support/test_support.h"

namespace sk {
namespace {

const std::string kAssimp = "/usr/share/assimp/models/glTF2";

using test::count_lines;

TEST(CliInfo, IctNeutralFacts) {
  auto r = test::run_cli("info '" + test::ict_dir() + "/generic_neutral_mesh.obj'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("vertices:        26719\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("26384 (25836 quads, 548 triangles, 0 n-gons)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("components:      56\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("boundary loops:  "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("BLAS:            "), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(CliInfo, MorphCubeSculptsAndWeldCounts) {
  auto r = test::run_cli("info " + kAssimp +
                         "/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("vertices:        8 welded (24 in the file)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6 (6 quads, 0 triangles, 0 n-gons)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  thin  max displacement "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  angle  max displacement "), std::string::npos) << r.out;
}

TEST(CliInfo, MalformedFilesExitOneWithOneLine) {
  for (const std::string name :
       {"IndexOutOfRange/IndexOutOfRange.gltf", "IndexOutOfRange/AllIndicesOutOfRange.gltf",
        "MissingBin/BoxTextured.gltf", "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
        "IncorrectVertexArrays/Cube.gltf", "RecursiveNodes/RecursiveNodes.gltf",
        "SchemaFailures/sceneWrongType.gltf", "TestNoRootNode/NoScene.gltf"}) {
    SCOPED_TRACE(name);
    auto r = test::run_cli("info " + kAssimp + "/" + name);
    EXPECT_EQ(r.exit_code, 1) << r.out;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("sculptkit-cli: error: " + kAssimp + "/" + name + ": ", 0), 0u) << r.err;
  }
}

TEST(CliInfo, UsageErrorsAndHelp) {
  EXPECT_EQ(test::run_cli("info").exit_code, 2);
  EXPECT_EQ(test::run_cli("info a.obj b.obj").exit_code, 2);
  auto help = test::run_cli("info --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("usage: sculptkit-cli info FILE"), std::string::npos);
  auto unknown = test::run_cli("info /nonexistent/mesh.stl");
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("/nonexistent/mesh.stl: unknown file type"), std::string::npos);
}

}  // namespace
}  // namespace sk
