// LiveResolve: the once-per-frame re-solve keyed on the selection version, with the real Relax core
// on two quad spheres. "Select connected" (the L key) is one of the edits that must re-solve.
#include <gtest/gtest.h>

#include "app/ui/live_resolve.h"
#include "core/mesh/primitives.h"
#include "core/mesh/selection_ops.h"

namespace {

using sk::ui::ToolKind;

// Two separate spheres, x = -3 and x = +3; the sculpt squashes both tops.
sk::Document two_spheres() {
  const sk::Mesh s = sk::make_quad_sphere(5);
  const int n = static_cast<int>(s.positions.rows());
  std::vector<std::vector<int>> faces;
  for (int copy = 0; copy < 2; ++copy)
    for (int f = 0; f < s.topology->num_faces(); ++f) {
      std::vector<int> face;
      for (int v : s.topology->face(f)) face.push_back(v + copy * n);
      faces.push_back(face);
    }
  sk::Document doc;
  doc.topology = std::make_shared<const sk::Topology>(2 * n, faces);
  doc.rest.resize(2 * n, 3);
  doc.rest << s.positions, s.positions;
  doc.rest.topRows(n).col(0).array() -= 3;
  doc.rest.bottomRows(n).col(0).array() += 3;
  sk::Positions squashed = doc.rest;
  for (int i = 0; i < 2 * n; ++i)
    if (squashed(i, 1) > 0.5) squashed(i, 1) = 0.5 + 0.2 * (squashed(i, 1) - 0.5);
  doc.add_sculpt("squashed", squashed);
  return doc;
}

struct Fixture {
  sk::ui::DocumentSession session{two_spheres()};
  sk::ui::LiveTool tool;
  sk::ui::ToolSettings settings;
  sk::ui::LiveResolve resolve;
  int n = session.num_vertices() / 2;
  Fixture() {
    tool.set_document(session.document().topology, session.document().rest);
    session.set_active_sculpt(0);
    sk::VertexWeights cap = sk::VertexWeights::Zero(2 * n);
    for (int i = 0; i < n; ++i) cap[i] = session.active_positions()(i, 1) > 0.45 ? 1.0 : 0.0;
    session.set_selection(cap, "Paint");
    tool.request(ToolKind::relax, session.active_positions(), session.selection(), settings);
    resolve.requested(session);
    solved();
  }
  sk::Positions solved() {
    tool.wait();
    EXPECT_TRUE(tool.poll()) << tool.last_error();
    return tool.preview() ? *tool.preview() : sk::Positions();
  }
  double moved_on_second_sphere(const sk::Positions& p) const {
    return (p.bottomRows(n) - session.active_positions().bottomRows(n)).rowwise().norm().maxCoeff();
  }
};

TEST(UiLiveResolve, SelectConnectedUnderTheCursorReSolves) {
  Fixture f;
  EXPECT_FALSE(f.resolve.tick(f.session, f.tool, f.settings));  // nothing changed since Start
  EXPECT_EQ(f.moved_on_second_sphere(*f.tool.preview()), 0.0);
  sk::VertexWeights w = f.session.selection();
  sk::select_connected(w, *f.session.document().topology, f.n + 3);  // a vertex of the second sphere
  f.session.set_selection(std::move(w), "Select connected");
  EXPECT_TRUE(f.resolve.tick(f.session, f.tool, f.settings));
  EXPECT_FALSE(f.resolve.tick(f.session, f.tool, f.settings));  // once per change, not per frame
  const sk::Positions p = f.solved();
  EXPECT_GT(f.moved_on_second_sphere(p), 1e-3);  // the newly selected sphere was relaxed too
}

TEST(UiLiveResolve, StrokesThatChangeNothingAndCommittedOffStatesDoNotSolve) {
  Fixture f;
  f.session.begin_stroke();
  f.session.selection_for_stroke();  // a dab over already-saturated weights: version moves, weights not
  f.session.end_stroke();
  EXPECT_FALSE(f.resolve.tick(f.session, f.tool, f.settings));

  f.settings.live = false;
  f.session.set_selection(sk::VertexWeights::Ones(2 * f.n), "Select all");
  EXPECT_FALSE(f.resolve.tick(f.session, f.tool, f.settings));
  f.settings.live = true;  // turning live back on does not solve the change it already saw
  EXPECT_FALSE(f.resolve.tick(f.session, f.tool, f.settings));

  f.session.set_selection(sk::VertexWeights::Zero(2 * f.n), "Clear selection");
  EXPECT_FALSE(f.resolve.tick(f.session, f.tool, f.settings));  // nothing to solve

  f.tool.cancel();
  f.session.set_selection(sk::VertexWeights::Ones(2 * f.n), "Select all");
  EXPECT_FALSE(f.resolve.tick(f.session, f.tool, f.settings));  // no tool running
}

}  // namespace
