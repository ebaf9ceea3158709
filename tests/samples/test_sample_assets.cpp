// The committed sample characters are exactly what `sculptkit-cli make-sample` generates.
#include <gtest/gtest.h>

#include "core/io/io.h"
#include "core/samples/procedural_arm.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

// glTF stores float32: compare to the generator within float rounding of the arm's extent.
constexpr double kFloatTolerance = 1e-5;

void expect_same_shape(const Positions& loaded, const Positions& generated) {
  ASSERT_EQ(loaded.rows(), generated.rows());
  EXPECT_LT((loaded - generated).cwiseAbs().maxCoeff(), kFloatTolerance);
}

TEST(SampleAssets, SourceMatchesGenerator) {
  const Document loaded = load_document(test::source_dir() + "/assets/sample_arm.glb");
  const Document generated = make_sample_document(ArmParams{});
  ASSERT_TRUE(loaded.topology->same_connectivity(*generated.topology));
  expect_same_shape(loaded.rest, generated.rest);
  ASSERT_EQ(loaded.sculpts.size(), generated.sculpts.size());
  for (size_t i = 0; i < loaded.sculpts.size(); ++i) {
    EXPECT_EQ(loaded.sculpts[i].name, generated.sculpts[i].name);
    expect_same_shape(loaded.sculpt_positions(i), generated.sculpt_positions(i));
  }
}

TEST(SampleAssets, TargetSharesConnectivityButNotShapeOrOrientation) {
  const Document source = load_document(test::source_dir() + "/assets/sample_arm.glb");
  const Document target = load_document(test::source_dir() + "/assets/sample_arm_target.glb");
  ASSERT_TRUE(target.topology->same_connectivity(*source.topology));
  expect_same_shape(target.rest, make_sample_target_document(ArmParams{}).rest);
  // Source lies along +X, target along +Z.
  const Eigen::RowVector3d source_extent = source.rest.colwise().maxCoeff() - source.rest.colwise().minCoeff();
  const Eigen::RowVector3d target_extent = target.rest.colwise().maxCoeff() - target.rest.colwise().minCoeff();
  EXPECT_GT(source_extent.x(), 3 * source_extent.z());
  EXPECT_GT(target_extent.z(), 3 * target_extent.x());
}

}  // namespace
}  // namespace sk
