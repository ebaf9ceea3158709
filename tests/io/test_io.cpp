// The document loader (core/io/io.h: load_document) on awkward and damaged files: glTF strips and
// fans, bit-flipped GLBs, OBJ relative indices. The cases that also run the CLI on each file are in
// tests/cli/test_bad_input.cpp.
#include "core/io/io.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <utility>

#include "core/base/error.h"
#include "tests/support/quad_gltf.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

using test::glb_bytes;
using test::Gltf;
using test::gltf_text;
using test::quad_gltf;
using test::write_file;

// Strips and fans are converted; the quad comes back either way.
TEST(BadGltf, TriangleStripsAndFansAreConverted) {
  const std::string dir = test::make_temp_dir("bad-strip");
  // Strip 1 0 2 3 and fan 0 1 2 3 both cover the quad with two triangles.
  for (auto [mode, order] : {std::pair{5, std::array<uint16_t, 4>{1, 0, 2, 3}},
                             std::pair{6, std::array<uint16_t, 4>{0, 1, 2, 3}}}) {
    SCOPED_TRACE(mode);
    Gltf g = quad_gltf();
    std::memcpy(g.bin.data(), order.data(), 8);
    g.doc["accessors"][0]["count"] = 4;
    g.doc["meshes"][0]["primitives"][0]["mode"] = mode;
    const Document doc =
        load_document(write_file(dir + "/mode" + std::to_string(mode) + ".gltf", gltf_text(g)));
    EXPECT_EQ(doc.num_vertices(), 4);
    EXPECT_EQ(doc.topology->num_faces() * 2 - doc.topology->num_triangles(), 2)
        << "one quad or two triangles expected";
    EXPECT_TRUE(doc.topology->non_manifold_faces().empty());
  }
}

// Single bit flips anywhere in a valid GLB: either a clean sk::Error naming the file or a
// consistent, finite document. (Under ASan/UBSan this also checks for memory errors.)
TEST(BadGltf, BitFlippedGlbNeverCrashesOrYieldsNonFiniteGeometry) {
  const std::string dir = test::make_temp_dir("bad-bitflip");
  const std::string full = glb_bytes(quad_gltf());
  std::mt19937 random(20201);
  int rejected = 0, loaded = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string bytes = full;
    const size_t bit = random() % (bytes.size() * 8);
    bytes[bit / 8] = static_cast<char>(bytes[bit / 8] ^ (1 << (bit % 8)));
    const std::string path = write_file(dir + "/flip.glb", bytes);
    try {
      const Document doc = load_document(path);
      ++loaded;
      ASSERT_TRUE(doc.topology) << "bit " << bit;
      EXPECT_EQ(doc.rest.rows(), doc.topology->num_vertices()) << "bit " << bit;
      EXPECT_TRUE(doc.rest.allFinite()) << "bit " << bit;
      for (const Sculpt& s : doc.sculpts) {
        EXPECT_EQ(s.shape.vertex_count(), doc.rest.rows()) << "bit " << bit;
        EXPECT_TRUE(s.shape.positions(doc.rest).allFinite()) << "bit " << bit;
      }
    } catch (const Error& e) {
      ++rejected;
      EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << "bit " << bit << ": " << e.what();
    }
  }
  // Flips in float mantissas load fine, flips in the header or chunk lengths do not: both kinds
  // must have been exercised.
  EXPECT_GT(rejected, 20);
  EXPECT_GT(loaded, 20);
}

// Negative (relative) indices refer back from the current end of the vertex list.
TEST(BadObj, NegativeIndicesAreRelativeToTheVerticesSoFar) {
  const std::string dir = test::make_temp_dir("obj-negative");
  const std::string relative = write_file(
      dir + "/relative.obj",
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nf -3 -2 -1\nv 0 1 0\nf -4 -2 -1\nv 2 0 0\nf 2 -1 3\n");
  const std::string absolute = write_file(
      dir + "/absolute.obj",
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nv 0 1 0\nf 1 3 4\nv 2 0 0\nf 2 5 3\n");
  const Document a = load_document(relative), b = load_document(absolute);
  ASSERT_EQ(a.topology->num_faces(), 3);
  EXPECT_TRUE(a.topology->same_connectivity(*b.topology));
  EXPECT_EQ(a.rest, b.rest);
}

}  // namespace
}  // namespace sk
