// Parts and tool scope: naming parts (node names, mesh:NAME, all), whole-mesh scope and what a
// restricted selection leaves out.
#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/mesh/parts.h"

namespace sk {
namespace {

// Body (4 vertices, carries "smile"), two instances of mesh Eye (2 each, carry "blink"), and a
// node called "Eye" that shows mesh Hat (3 vertices, no sculpt).
std::vector<Part> scene() {
  return {{"Body", "BodyMesh", 0, 4, {"smile"}},
          {"EyeL", "Eye", 4, 2, {"blink"}},
          {"EyeR", "Eye", 6, 2, {"blink"}},
          {"Eye", "Hat", 8, 3, {}}};
}

TEST(Parts, CarryingIsPerMesh) {
  EXPECT_EQ(parts_carrying(scene(), "blink"), (PartMask{false, true, true, false}));
  EXPECT_EQ(parts_carrying(scene(), "smile"), (PartMask{true, false, false, false}));
  EXPECT_EQ(parts_carrying(scene(), "none"), (PartMask{false, false, false, false}));
}

TEST(Parts, ABareNameIsANodeAndMeshPrefixNamesAMesh) {
  EXPECT_EQ(parse_parts_spec(scene(), "Eye", "f.glb"), (PartMask{false, false, false, true}));
  EXPECT_EQ(parse_parts_spec(scene(), "mesh:Eye", "f.glb"), (PartMask{false, true, true, false}));
  EXPECT_EQ(parse_parts_spec(scene(), "mesh:Hat,Body", "f.glb"), (PartMask{true, false, false, true}));
  EXPECT_EQ(parse_parts_spec(scene(), "all", "f.glb"), (PartMask{true, true, true, true}));
}

TEST(Parts, OneInstanceNamesItsWholeMesh) {
  EXPECT_EQ(parse_parts_spec(scene(), "EyeR", "f.glb"), (PartMask{false, true, true, false}));
}

TEST(Parts, AnUnknownNameIsOneErrorListingTheParts) {
  try {
    parse_parts_spec(scene(), "Body,Nose", "f.glb");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where(), "f.glb");
    EXPECT_EQ(e.problem(), "has no part 'Nose'; its parts are Body (mesh:BodyMesh), EyeL (mesh:Eye), "
                           "EyeR (mesh:Eye), Eye (mesh:Hat)");
  }
  EXPECT_THROW(parse_parts_spec(scene(), "mesh:Body", "f.glb"), Error);
}

TEST(Parts, RestrictionZeroesTheOtherPartsAndCountsWhatItIgnored) {
  VertexWeights w = VertexWeights::Zero(11);
  w << 1, 0.5, 0, 0, 1, 0, 0.2, 0.3, 0, 0, 1;
  const VertexWeights before = w;
  const IgnoredSelection ignored = restrict_selection(scene(), parts_carrying(scene(), "smile"), w);
  EXPECT_EQ(w.head(4), before.head(4));
  EXPECT_EQ(w.tail(7).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(ignored.total(), 4);
  EXPECT_EQ(ignored.describe(scene()), "ignored 4 selected vertices on EyeL (1), EyeR (2), Eye (1)");
  EXPECT_EQ(vertex_mask(scene(), PartMask{false, true, false, true}, 11),
            (std::vector<bool>{false, false, false, false, true, true, false, false, true, true, true}));
}

}  // namespace
}  // namespace sk
