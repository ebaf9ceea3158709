// LiveTool with the real Bandage and Relax cores on a small quad sphere: results arrive through
// poll(), unselected vertices are untouched bit for bit, cancel drops the preview.
#include <gtest/gtest.h>

#include "app/ui/live_tool.h"
#include "core/mesh/primitives.h"

namespace {

struct Fixture {
  sk::Mesh sphere = sk::make_quad_sphere(6);
  sk::Positions dented = sphere.positions;
  sk::VertexWeights selection = sk::VertexWeights::Zero(sphere.positions.rows());
  Fixture() {
    for (int i = 0; i < dented.rows(); ++i) {
      if (dented(i, 1) > 0.7) {
        dented(i, 1) = 0.7;  // flatten the cap: the dent Bandage should fill
        selection[i] = 1.0;
      }
    }
  }
};

sk::Positions solve(sk::ui::LiveTool& tool, sk::ui::ToolKind kind, const Fixture& f) {
  tool.request(kind, f.dented, f.selection, sk::ui::ToolSettings{});
  tool.wait();
  EXPECT_TRUE(tool.poll()) << tool.last_error();
  EXPECT_TRUE(tool.preview().has_value());
  return tool.preview() ? *tool.preview() : sk::Positions();
}

TEST(UiLiveTool, BandagePreviewMovesOnlySelectedVertices) {
  Fixture f;
  sk::ui::LiveTool tool;
  tool.set_document(f.sphere.topology, f.sphere.positions);
  const sk::Positions out = solve(tool, sk::ui::ToolKind::bandage, f);
  ASSERT_EQ(out.rows(), f.dented.rows());
  double moved = 0;
  for (int i = 0; i < out.rows(); ++i) {
    if (f.selection[i] == 0) {
      EXPECT_EQ(out.row(i), f.dented.row(i)) << "vertex " << i;
    } else {
      moved = std::max(moved, (out.row(i) - f.dented.row(i)).norm());
    }
  }
  EXPECT_GT(moved, 1e-3);  // the flat cap was filled
  EXPECT_EQ(tool.kind(), sk::ui::ToolKind::bandage);
  tool.cancel();
  EXPECT_FALSE(tool.preview().has_value());
  EXPECT_EQ(tool.kind(), sk::ui::ToolKind::none);
}

// Keep volume switches on the cached solver (no rebuild needed, it does not change the factor).
TEST(UiLiveTool, KeepVolumeTogglesOnTheCachedBandageSolver) {
  Fixture f;
  sk::ui::LiveTool tool;
  tool.set_document(f.sphere.topology, f.sphere.positions);
  const sk::Topology& t = *f.sphere.topology;
  const double rest_volume = sk::enclosed_volume(t, f.sphere.positions);
  for (bool keep_volume : {false, true, false}) {
    sk::ui::ToolSettings settings;
    settings.bandage.keep_volume = keep_volume;
    tool.request(sk::ui::ToolKind::bandage, f.dented, f.selection, settings);
    tool.wait();
    ASSERT_TRUE(tool.poll()) << tool.last_error();
    const double volume = sk::enclosed_volume(t, *tool.preview());
    if (keep_volume) {
      EXPECT_NEAR(volume, rest_volume, 1e-10 * rest_volume);
    } else {
      EXPECT_LT(volume, (1 - 1e-3) * rest_volume);
    }
  }
}

TEST(UiLiveTool, RelaxPreviewMovesOnlySelectedVertices) {
  Fixture f;
  sk::ui::LiveTool tool;
  tool.set_document(f.sphere.topology, f.sphere.positions);
  const sk::Positions out = solve(tool, sk::ui::ToolKind::relax, f);
  for (int i = 0; i < out.rows(); ++i) {
    if (f.selection[i] == 0) {
      EXPECT_EQ(out.row(i), f.dented.row(i)) << "vertex " << i;
    }
  }
}

TEST(UiLiveTool, SolverErrorIsReportedNotThrown) {
  Fixture f;
  sk::ui::LiveTool tool;
  tool.set_document(f.sphere.topology, f.sphere.positions);
  // Selecting the whole closed sphere leaves nothing to anchor the fill: Bandage refuses.
  tool.request(sk::ui::ToolKind::bandage, f.dented, sk::VertexWeights::Ones(f.dented.rows()),
               sk::ui::ToolSettings{});
  tool.wait();
  EXPECT_FALSE(tool.poll());
  EXPECT_NE(tool.last_error().find("selection"), std::string::npos) << tool.last_error();
  EXPECT_FALSE(tool.preview().has_value());
}

}  // namespace
