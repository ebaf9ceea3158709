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

// The status bar line: what the last dab cost and how the factor followed it.
TEST(UiLiveTool, StatusReportsWhatEachBandageDabCost) {
  Fixture f;
  sk::ui::LiveTool tool;
  tool.set_document(f.sphere.topology, f.sphere.positions);
  const int selected = static_cast<int>((f.selection.array() > 0).count());
  solve(tool, sk::ui::ToolKind::bandage, f);
  sk::ui::LiveStatus status = tool.status();
  EXPECT_EQ(status.kind, sk::ui::ToolKind::bandage);
  EXPECT_EQ(status.update, sk::DirichletUpdate::refactor);
  EXPECT_EQ(status.vertices, selected);
  EXPECT_GT(status.region_vertices, status.vertices);  // the factored margin around the free set
  EXPECT_GT(status.solve_ms, 0);
  EXPECT_LE(status.factor_ms, status.solve_ms);
  EXPECT_FALSE(status.precomputing);
  EXPECT_NE(status.text().find("refactor"), std::string::npos) << status.text();
  solve(tool, sk::ui::ToolKind::bandage, f);  // same selection and shape: back-substitution only
  status = tool.status();
  EXPECT_EQ(status.update, sk::DirichletUpdate::solve_only);
  EXPECT_NE(status.text().find("solve-only"), std::string::npos) << status.text();
  tool.cancel();
  EXPECT_EQ(tool.status().kind, sk::ui::ToolKind::none);
  EXPECT_EQ(tool.status().text(), "");
}

TEST(UiLiveTool, StatusReportsRelaxMovingVertices) {
  Fixture f;
  sk::ui::LiveTool tool;
  tool.set_document(f.sphere.topology, f.sphere.positions);
  solve(tool, sk::ui::ToolKind::relax, f);
  const sk::ui::LiveStatus status = tool.status();
  EXPECT_EQ(status.kind, sk::ui::ToolKind::relax);
  EXPECT_EQ(status.update, sk::DirichletUpdate::none);
  // The selected cap minus its border ring (pinned by default).
  const int selected = static_cast<int>((f.selection.array() > 0).count());
  EXPECT_GT(status.vertices, 0);
  EXPECT_LT(status.vertices, selected);
  EXPECT_NE(status.text().find("moving"), std::string::npos) << status.text();
}

// The rest-only setup runs in the background from set_document(); a request made at once waits
// for it on the worker, and the answer is the one a tool given time to precompute gives.
TEST(UiLiveTool, RequestsRightAfterLoadingMatchRequestsAfterPrecomputation) {
  Fixture f;
  sk::ui::LiveTool eager, patient;
  eager.set_document(f.sphere.topology, f.sphere.positions);
  const sk::Positions right_away = solve(eager, sk::ui::ToolKind::bandage, f);
  patient.set_document(f.sphere.topology, f.sphere.positions);
  patient.wait_precomputed();
  EXPECT_FALSE(patient.precomputing());
  EXPECT_EQ(patient.status().text(), "");
  EXPECT_EQ(solve(patient, sk::ui::ToolKind::bandage, f), right_away);
  // A new document while the old one's setup may still run: the old one is dropped safely.
  patient.set_document(f.sphere.topology, f.sphere.positions);
  patient.set_document(f.sphere.topology, f.sphere.positions);
  EXPECT_EQ(solve(patient, sk::ui::ToolKind::relax, f).rows(), f.dented.rows());
}

}  // namespace
