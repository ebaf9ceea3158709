// The parts panel's state on the scene fixture's character (BodyNode; EyeL and EyeR sharing mesh
// Eye; HatNode): hide / isolate / lock, what stays selectable and what the tools get, and that
// undo keeps the state.
#include <gtest/gtest.h>

#include "app/ui/document_session.h"
#include "app/ui/parts_state.h"
#include "core/io/io.h"
#include "tests/io/gltf/scene_fixture.h"
#include "tests/support/test_support.h"

namespace sk {
namespace {

using ui::DocumentSession;
using ui::PartsState;

enum { kBody, kEyeL, kEyeR, kHat };

Document character() {
  const std::string dir = test::make_temp_dir("ui-parts");
  return load_document(test::character_scene().write(dir + "/scene.gltf"));
}

// The selection's sum over one part's vertices.
double selected_on(const DocumentSession& s, int part) {
  const Part& p = s.parts()[static_cast<size_t>(part)];
  return s.selection().segment(p.first_vertex, p.vertex_count).sum();
}

TEST(UiPartsState, HideIsolateAndLockFollowThePanelsRules) {
  const DocumentSession s(character());
  const std::vector<Part>& parts = s.parts();
  ASSERT_EQ(parts.size(), 4u);
  PartsState state = ui::initial_parts_state(parts);
  state = ui::toggle_hidden(state, kHat);
  EXPECT_EQ(state.hidden, (std::vector<bool>{false, false, false, true}));
  state = ui::isolate(state, kBody);
  EXPECT_EQ(state.hidden, (std::vector<bool>{false, true, true, true}));
  EXPECT_EQ(ui::isolate(state, kBody).hidden, (std::vector<bool>(4, false)));  // again: show all
  EXPECT_EQ(ui::show_all(state).hidden, (std::vector<bool>(4, false)));
  // Locking one instance locks its mesh: both eyes.
  state = ui::toggle_locked(parts, state, kEyeR);
  EXPECT_EQ(state.locked, (std::vector<bool>{false, true, true, false}));
  EXPECT_EQ(ui::toggle_locked(parts, state, kEyeL).locked, (std::vector<bool>(4, false)));
}

TEST(UiPartsState, GreyedPartsAndTheSculptListLine) {
  const DocumentSession s(character());
  EXPECT_EQ(ui::greyed_parts(s.parts(), "blink"), (PartMask{true, false, false, true}));
  EXPECT_EQ(ui::greyed_parts(s.parts(), ""), (PartMask{false, false, false, false}));
  EXPECT_EQ(ui::parts_carrying_text(s.parts(), "blink"), "EyeL, EyeR");
  EXPECT_EQ(ui::parts_carrying_text(s.parts(), "smile"), "BodyNode");
}

TEST(UiPartsState, LockedAndHiddenPartsAreNeverSelected) {
  DocumentSession s(character());
  const int n = s.num_vertices();
  s.set_selection(VertexWeights::Ones(n), "Select all");
  PartsState state = ui::toggle_locked(s.parts(), s.parts_state(), kEyeL);
  state = ui::toggle_hidden(state, kHat);
  s.set_parts_state(state);
  EXPECT_EQ(selected_on(s, kEyeL) + selected_on(s, kEyeR) + selected_on(s, kHat), 0.0);
  EXPECT_EQ(selected_on(s, kBody), 8.0);
  // Select all again, and a stroke across everything: the locked and hidden parts stay out.
  s.set_selection(VertexWeights::Ones(n), "Select all");
  EXPECT_EQ(selected_on(s, kEyeR) + selected_on(s, kHat), 0.0);
  s.begin_stroke();
  s.selection_for_stroke().setConstant(0.5);
  s.end_stroke();
  EXPECT_EQ(selected_on(s, kEyeL) + selected_on(s, kHat), 0.0);
  EXPECT_EQ(selected_on(s, kBody), 4.0);
  // Undo goes back through the strokes but keeps the state, and never selects a locked vertex.
  s.undo();
  s.undo();
  s.undo();
  EXPECT_EQ(s.parts_state(), state);
  EXPECT_EQ(selected_on(s, kEyeL) + selected_on(s, kEyeR) + selected_on(s, kHat), 0.0);
}

TEST(UiPartsState, ToolsGetOnlyTheActiveSculptsEditableParts) {
  DocumentSession s(character());
  s.set_active_sculpt(s.document().find_sculpt("smile"));
  s.set_selection(VertexWeights::Ones(s.num_vertices()), "Select all");
  const VertexWeights tool = s.tool_selection();
  const auto sum = [&](int part) {
    const Part& p = s.parts()[static_cast<size_t>(part)];
    return tool.segment(p.first_vertex, p.vertex_count).sum();
  };
  EXPECT_EQ(sum(kBody), 8.0);
  EXPECT_EQ(sum(kEyeL) + sum(kEyeR) + sum(kHat), 0.0);  // their meshes have no "smile"
  EXPECT_EQ(selected_on(s, kEyeL), 8.0);  // the selection itself is kept for other sculpts
  s.set_active_sculpt(s.document().find_sculpt("blink"));
  s.set_parts_state(ui::toggle_locked(s.parts(), s.parts_state(), kEyeL));
  EXPECT_EQ(s.tool_selection().sum(), 0.0);  // blink's only mesh is locked
}

TEST(UiPartsState, HiddenPartsAreCollapsedInWhatTheViewportShows) {
  DocumentSession s(character());
  const std::uint64_t before = s.shape_version();
  s.set_parts_state(ui::toggle_hidden(s.parts_state(), kHat));
  EXPECT_GT(s.shape_version(), before);  // the view re-uploads and the picker refits
  Positions scratch;
  const Positions display = s.display_positions();  // the active sculpt, smile
  const Positions& shown = s.shown_positions(nullptr, scratch);
  const Part& hat = s.parts()[kHat];
  for (int v = hat.first_vertex; v < hat.first_vertex + hat.vertex_count; ++v)
    EXPECT_EQ(shown.row(v), display.row(hat.first_vertex));  // every face has no area
  const Part& body = s.parts()[kBody];
  EXPECT_EQ(shown.middleRows(body.first_vertex, body.vertex_count),
            display.middleRows(body.first_vertex, body.vertex_count));
  // A tool's preview is collapsed the same way, and the document itself is untouched.
  const Positions preview = s.document().rest * 2.0;
  const Positions& shown_preview = s.shown_positions(&preview, scratch);
  EXPECT_EQ(shown_preview.row(hat.first_vertex + 3), preview.row(hat.first_vertex));
  EXPECT_EQ(shown_preview.row(body.first_vertex + 3), preview.row(body.first_vertex + 3));
  EXPECT_NE(s.document().rest.row(hat.first_vertex + 3), s.document().rest.row(hat.first_vertex));
}

TEST(UiPartsState, NewSculptFromRestCoversThePartsUnderTheSelection) {
  DocumentSession s(character());
  const int n = s.num_vertices();
  EXPECT_EQ(ui::new_sculpt_parts(s.parts(), VertexWeights::Zero(n)), (PartMask(4, true)));
  VertexWeights grazing = VertexWeights::Zero(n);
  grazing[s.parts()[kEyeL].first_vertex + 2] = 0.25;  // one vertex of one eye: its whole mesh
  EXPECT_EQ(ui::new_sculpt_parts(s.parts(), grazing), (PartMask{false, true, true, false}));

  const size_t before = s.document().sculpts.size();
  EXPECT_NE(s.add_sculpt_from_rest(PartMask(4, false)), "");  // no part: refused, nothing added
  EXPECT_EQ(s.document().sculpts.size(), before);
  s.set_selection(grazing, "Paint selection");
  ASSERT_EQ(s.add_sculpt_from_rest(ui::new_sculpt_parts(s.parts(), s.selection())), "");
  ASSERT_EQ(s.document().sculpts[static_cast<size_t>(s.active_sculpt())].name, "sculpt");
  EXPECT_EQ(s.document().sculpts.back().shape.positions(s.document().rest), s.document().rest);
  EXPECT_EQ(ui::parts_carrying_text(s.parts(), "sculpt"), "EyeL, EyeR");
  EXPECT_EQ(ui::greyed_parts(s.parts(), "sculpt"), (PartMask{true, false, false, true}));
  // Select all: the tools get the eyes only.
  s.set_selection(VertexWeights::Ones(n), "Select all");
  EXPECT_EQ(s.tool_selection().sum(), s.parts()[kEyeL].vertex_count + s.parts()[kEyeR].vertex_count);
  EXPECT_EQ(s.tool_selection().segment(s.parts()[kBody].first_vertex, s.parts()[kBody].vertex_count).sum(), 0.0);
  // Undo removes it from every part, redo brings it back on the eyes; a rename keeps its parts.
  s.undo();
  s.undo();
  EXPECT_EQ(ui::parts_carrying_text(s.parts(), "sculpt"), "");
  s.redo();
  EXPECT_EQ(ui::parts_carrying_text(s.parts(), "sculpt"), "EyeL, EyeR");
  ASSERT_EQ(s.rename_sculpt(s.active_sculpt(), "squint"), "");
  EXPECT_EQ(ui::parts_carrying_text(s.parts(), "squint"), "EyeL, EyeR");
  EXPECT_EQ(s.parts()[kEyeL].sculpts.back(), "squint");  // in document order, after blink
}

}  // namespace
}  // namespace sk
