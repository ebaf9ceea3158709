// sync_view uploads only what changed: positions after a sculpt switch or a solve, selection after
// a paint, the full mesh only for a new topology.
#include <gtest/gtest.h>

#include "app/ui/document_session.h"
#include "app/ui/mesh_view.h"
#include "core/io/io.h"
#include "core/mesh/primitives.h"
#include "tests/io/gltf/scene_fixture.h"
#include "tests/support/test_support.h"

namespace {

struct CountingView : sk::ui::MeshView {
  int meshes = 0, positions = 0, selections = 0, heats = 0;
  sk::Positions last_positions;
  Eigen::VectorXf last_heat, last_greyed;
  void set_mesh(const sk::Topology&, const sk::Positions& p) override { ++meshes; last_positions = p; }
  void update_positions(const sk::Positions& p) override { ++positions; last_positions = p; }
  void update_selection(const sk::VertexWeights&) override { ++selections; }
  void update_heat(const Eigen::VectorXf& v) override { ++heats; last_heat = v; }
  void update_greyed(const Eigen::VectorXf& v) override { last_greyed = v; }
};

sk::Document doc() {
  sk::Mesh m = sk::make_quad_grid(3, 3);
  sk::Document d;
  d.topology = m.topology;
  d.rest = m.positions;
  sk::Positions p = m.positions;
  p(5, 2) = 2.0;
  d.add_sculpt("bump", p);
  return d;
}

TEST(UiViewSync, UploadsOnlyWhatChanged) {
  sk::ui::DocumentSession s(doc());
  CountingView v;
  sk::ui::ViewSyncState state;
  sk::ui::sync_view(s, nullptr, 0, false, state, v);
  EXPECT_EQ(v.meshes, 1);
  EXPECT_EQ(v.selections, 1);
  sk::ui::sync_view(s, nullptr, 0, false, state, v);  // nothing changed
  EXPECT_EQ(v.meshes + v.positions + v.selections, 2);

  s.set_active_sculpt(-1);
  sk::ui::sync_view(s, nullptr, 0, false, state, v);
  EXPECT_EQ(v.meshes, 1);
  EXPECT_EQ(v.positions, 1);
  EXPECT_EQ(v.last_positions, s.document().rest);

  s.begin_stroke();
  s.selection_for_stroke()[2] = 1.0;
  s.end_stroke();
  sk::ui::sync_view(s, nullptr, 0, false, state, v);
  EXPECT_EQ(v.positions, 1);  // painting re-uploads no positions
  EXPECT_EQ(v.selections, 2);

  sk::Positions solved = s.document().rest;
  solved(2, 2) = 0.5;
  sk::ui::sync_view(s, &solved, 1, false, state, v);  // a live result
  EXPECT_EQ(v.meshes, 1);
  EXPECT_EQ(v.positions, 2);
  EXPECT_EQ(v.last_positions, solved);
}

TEST(UiViewSync, HeatMapIsDisplacementFromRest) {
  sk::ui::DocumentSession s(doc());
  CountingView v;
  sk::ui::ViewSyncState state;
  sk::ui::sync_view(s, nullptr, 0, true, state, v);
  ASSERT_EQ(v.last_heat.size(), s.num_vertices());
  EXPECT_FLOAT_EQ(v.last_heat[5], 1.0f);  // the only moved vertex has the peak
  EXPECT_FLOAT_EQ(v.last_heat.sum(), 1.0f);
}

// The scene fixture's character (BodyNode; EyeL and EyeR sharing mesh Eye; HatNode): the view
// greys every vertex of the parts without the active sculpt, and nothing on the rest.
TEST(UiViewSync, PartsWithoutTheActiveSculptAreGreyedInTheView) {
  const std::string dir = sk::test::make_temp_dir("ui-view-greyed");
  sk::ui::DocumentSession s(sk::load_document(sk::test::character_scene().write(dir + "/scene.gltf")));
  CountingView v;
  sk::ui::ViewSyncState state;
  auto expect_greyed = [&](const std::vector<bool>& greyed) {
    ASSERT_EQ(v.last_greyed.size(), s.num_vertices());
    for (size_t p = 0; p < s.parts().size(); ++p) {
      const sk::Part& part = s.parts()[p];
      const Eigen::VectorXf values = v.last_greyed.segment(part.first_vertex, part.vertex_count);
      EXPECT_EQ(values, Eigen::VectorXf::Constant(part.vertex_count, greyed[p] ? 1.f : 0.f)) << part.node;
    }
  };
  s.set_active_sculpt(s.document().find_sculpt("blink"));
  sk::ui::sync_view(s, nullptr, 0, false, state, v);
  expect_greyed({true, false, false, true});
  s.set_active_sculpt(s.document().find_sculpt("smile"));
  sk::ui::sync_view(s, nullptr, 0, false, state, v);
  expect_greyed({false, true, true, true});
  s.set_active_sculpt(-1);
  sk::ui::sync_view(s, nullptr, 0, false, state, v);
  expect_greyed({false, false, false, false});
}

}  // namespace
