// Keeping the input's JSON outside a write's changes (core/io/gltf/json_keep.h), and GLB chunks.
#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/io/gltf/json_keep.h"

namespace sk {
namespace {

using nlohmann::json;

TEST(JsonKeep, UnchangedValuesAreTheInputsAndDefaultsStayAbsent) {
  // The serialiser adds zfar 0 and drops the unknown "studio" member; the write changes yfov.
  const json input = {{"cameras", {{{"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}, {"studio", 3}}}}};
  const json before = {{"cameras", {{{"perspective", {{"yfov", 0.7}, {"znear", 0.1}, {"zfar", 0.0}}}}}}};
  json after = before;
  EXPECT_EQ(keep_input_json(input, before, after), input);
  after["cameras"][0]["perspective"]["yfov"] = 0.9;
  const json expected = {{"cameras", {{{"perspective", {{"yfov", 0.9}, {"znear", 0.1}}}, {"studio", 3}}}}};
  EXPECT_EQ(keep_input_json(input, before, after), expected);
  // A default the write changes to something else is written.
  after["cameras"][0]["perspective"]["zfar"] = 100.0;
  EXPECT_EQ(keep_input_json(input, before, after)["cameras"][0]["perspective"]["zfar"], 100.0);
}

TEST(JsonKeep, AppendedElementsAndBuffersAreTheWrittenOnes) {
  const json input = {{"accessors", {{{"count", 3}}}}, {"buffers", {{{"uri", "a.bin"}, {"byteLength", 8}}}}};
  const json before = {{"accessors", {{{"count", 3}, {"normalized", false}}}}, {"buffers", {{{"byteLength", 8}}}}};
  const json after = {{"accessors", {{{"count", 3}, {"normalized", false}}, {{"count", 5}}}},
                      {"buffers", {{{"byteLength", 8}}}}};
  const json kept = keep_input_json(input, before, after);
  EXPECT_EQ(kept["accessors"], (json{{{"count", 3}}, {{"count", 5}}}));
  EXPECT_EQ(kept["buffers"], after["buffers"]);  // the write embeds every buffer
}

TEST(JsonKeep, AMeshSplitOffASharedOneIsKeptAsItsSourceMesh) {
  // Nodes 0 and 1 share mesh 0; the write splits node 1 off as mesh 1 with its own target.
  const json mesh = {{"name", "Eye"}, {"weights", {0}}, {"primitives", {{{"indices", 3}, {"targets", {{{"POSITION", 4}}}}}}}};
  const json input = {{"nodes", {{{"mesh", 0}}, {{"mesh", 0}}}}, {"meshes", {mesh}}};
  json serialised = mesh;  // the serialiser writes mode 4 and weights as floats
  serialised["weights"] = {0.0};
  serialised["primitives"][0]["mode"] = 4;
  const json before = {{"nodes", {{{"mesh", 0}}, {{"mesh", 0}}}}, {"meshes", {serialised}}};
  json split = serialised;
  split["name"] = "Eye.EyeR";
  split["primitives"][0]["targets"][0]["POSITION"] = 7;
  const json after = {{"nodes", {{{"mesh", 0}}, {{"mesh", 1}}}}, {"meshes", {serialised, split}}};
  json expected = mesh;
  expected["name"] = "Eye.EyeR";
  expected["primitives"][0]["targets"][0]["POSITION"] = 7;
  const json kept = keep_input_json(input, before, after);
  EXPECT_EQ(kept["meshes"], (json{mesh, expected}));
  EXPECT_EQ(kept["nodes"][1]["mesh"], 1);
}

TEST(JsonKeep, GlbChunksSplitAndJoin) {
  const std::string glb = join_glb("{\"asset\":{}}", std::string("\x01\x02\x03", 3));
  EXPECT_EQ(glb.size() % 4, 0u);
  const GltfChunks chunks = split_gltf(glb, "x.glb");
  EXPECT_EQ(json::parse(chunks.json), json::parse("{\"asset\":{}}"));
  EXPECT_EQ(chunks.binary, std::string("\x01\x02\x03\x00", 4));
  EXPECT_EQ(split_gltf("{\"asset\":{}}", "x.gltf").json, "{\"asset\":{}}");
  EXPECT_THROW(split_gltf(glb.substr(0, 24), "x.glb"), Error);
}

TEST(JsonKeep, GlbFrameAroundTheBinaryDataIsTheJoinedGlb) {
  for (size_t size = 0; size < 6; ++size) {
    const std::string binary(size, '\x07'), json_text = "{\"asset\":{\"version\":\"2.0\"}}";
    const GlbFrame frame = glb_frame(json_text, size);
    EXPECT_EQ(frame.head + binary + frame.tail, join_glb(json_text, binary)) << size;
    EXPECT_EQ(frame.tail, std::string((4 - size % 4) % 4, '\0')) << size;
  }
}

}  // namespace
}  // namespace sk
