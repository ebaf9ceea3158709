// The app's autosave: what it writes (through core/recovery) restores the last applied edit bit
// for bit; broken recovery files give one clear error naming the file; the autosave clock.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/base/atomic_file.h"
#include "app/ui/autosave.h"
#include "app/ui/document_session.h"
#include "core/base/error.h"
#include "core/mesh/primitives.h"
#include "core/io/io.h"
#include "core/io/recovery.h"
#include "tests/io/gltf/scene_fixture.h"
#include "tests/support/test_support.h"

namespace {

sk::Document sphere_document() {
  sk::Mesh m = sk::make_quad_sphere(4);
  sk::Document d;
  d.path = "/somewhere/character.glb";
  d.format = sk::FileFormat::glb;
  d.topology = m.topology;
  d.rest = m.positions;
  d.add_sculpt("inflate", m.positions * 1.1);
  d.add_sculpt("flat", m.positions.array() * 0.5);
  return d;
}

// A session after the user painted a selection and applied a tool to the second sculpt: the
// edit moves a few vertices by amounts no decimal round trip would keep exactly.
sk::ui::DocumentSession session_with_applied_edit() {
  sk::ui::DocumentSession session(sphere_document());
  session.set_active_sculpt(1);
  sk::VertexWeights sel = sk::VertexWeights::Zero(session.num_vertices());
  sel[5] = 0.75;
  sel[9] = 1.0 / 3.0;
  session.set_selection(sel, "Paint selection");
  sk::Positions edited = session.document().sculpt_positions(1);
  for (int v : {5, 9, 17}) edited.row(v) += Eigen::RowVector3d(std::sqrt(2.0), -1e-13, std::nextafter(0.1, 1.0));
  EXPECT_EQ(session.set_sculpt_positions(1, edited, "Bandage"), "");
  return session;
}

TEST(UiAutosave, RestoreGivesBackTheLastAppliedEditExactly) {
  const std::string dir = sk::test::make_temp_dir("ui_autosave_restore");
  const std::string path = dir + "/state/sculptkit/recovery.skr";  // folder does not exist yet
  const sk::ui::DocumentSession session = session_with_applied_edit();
  ASSERT_TRUE(session.modified());
  sk::ui::write_autosave(path, session.document(), session.selection(), session.active_sculpt());

  const sk::RecoveryState r = sk::read_recovery(path);
  const sk::Document& doc = session.document();
  EXPECT_EQ(r.document.path, doc.path);
  EXPECT_EQ(r.document.format, doc.format);
  EXPECT_TRUE(r.document.topology->same_connectivity(*doc.topology));
  EXPECT_EQ(r.document.rest, doc.rest);
  ASSERT_EQ(r.document.sculpts.size(), doc.sculpts.size());
  for (size_t k = 0; k < doc.sculpts.size(); ++k) {
    EXPECT_EQ(r.document.sculpts[k].name, doc.sculpts[k].name);
    EXPECT_EQ(r.document.sculpt_positions(k), doc.sculpt_positions(k)) << doc.sculpts[k].name;
  }
  EXPECT_NE(r.document.sculpt_positions(1), sphere_document().sculpt_positions(1));  // the edit is in
  EXPECT_EQ(r.selection, session.selection());
  EXPECT_EQ(r.active_sculpt, 1);
}

TEST(UiAutosave, LaterAutosaveReplacesTheEarlierOne) {
  const std::string dir = sk::test::make_temp_dir("ui_autosave_replace");
  const std::string path = dir + "/recovery.skr";
  sk::ui::DocumentSession session = session_with_applied_edit();
  sk::ui::write_autosave(path, session.document(), session.selection(), session.active_sculpt());
  session.undo();  // back to the loaded sculpt; the next autosave must say so
  sk::ui::write_autosave(path, session.document(), session.selection(), session.active_sculpt());
  EXPECT_EQ(sk::read_recovery(path).document.sculpt_positions(1), sphere_document().sculpt_positions(1));
}

TEST(UiAutosave, CorruptRecoveryFileIsOneClearErrorNamingIt) {
  const std::string dir = sk::test::make_temp_dir("ui_autosave_corrupt");
  const std::string path = dir + "/recovery.skr";
  const sk::ui::DocumentSession session = session_with_applied_edit();
  sk::ui::write_autosave(path, session.document(), session.selection(), session.active_sculpt());
  const std::string bytes = sk::read_file_bytes(path);
  std::vector<std::string> broken;
  for (size_t cut : {bytes.size() - 1, bytes.size() / 2, size_t(30), size_t(3)}) broken.push_back(bytes.substr(0, cut));
  for (size_t at : {size_t(40), bytes.size() / 2, bytes.size() - 20}) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
    broken.push_back(flipped);
  }
  broken.push_back("v 0 0 0\n");
  broken.push_back("");
  for (const std::string& content : broken) {
    sk::write_file_atomic(path, content);
    try {
      sk::read_recovery(path);
      ADD_FAILURE() << "a broken file of " << content.size() << " bytes was accepted";
    } catch (const sk::Error& e) {
      EXPECT_EQ(e.where(), path);
      const std::string message = e.what();
      EXPECT_NE(message.find("recovery"), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  EXPECT_THROW(sk::read_recovery(dir + "/none.skr"), sk::Error);
}

TEST(UiAutosave, FailedAutosaveKeepsThePreviousRecoveryFile) {
  const std::string dir = sk::test::make_temp_dir("ui_autosave_failed");
  const std::string path = dir + "/recovery.skr";
  const sk::ui::DocumentSession session = session_with_applied_edit();
  sk::ui::write_autosave(path, session.document(), session.selection(), session.active_sculpt());
  const std::string before = sk::read_file_bytes(path);
  sk::Document bad = session.document();
  sk::test::edit_sculpt(bad, 0, [&](sk::Positions& p) { p(3, 1) = std::numeric_limits<double>::quiet_NaN(); });
  EXPECT_THROW(sk::ui::write_autosave(path, bad, session.selection(), 0), sk::Error);
  EXPECT_EQ(sk::read_file_bytes(path), before);
}

// The scene fixture's character (BodyNode; EyeL and EyeR sharing mesh Eye; HatNode) with the hat
// hidden and the eyes locked: the restored document has no glTF scene, yet the session shows
// the same parts in the same state, and the tools still leave the eyes and the hat alone.
TEST(UiAutosave, RestoredDocumentKeepsItsPartsHiddenAndLocked) {
  enum { kBody, kEyeL, kEyeR, kHat };
  const std::string dir = sk::test::make_temp_dir("ui_autosave_parts");
  sk::ui::DocumentSession session(sk::load_document(sk::test::character_scene().write(dir + "/scene.gltf")));
  sk::ui::PartsState state = sk::ui::toggle_locked(session.parts(), session.parts_state(), kEyeR);
  session.set_parts_state(sk::ui::toggle_hidden(state, kHat));
  session.set_active_sculpt(session.document().find_sculpt("smile"));
  const std::string path = dir + "/recovery.skr";
  sk::ui::write_autosave(path, session.document(), session.selection(), session.active_sculpt(),
                         session.recovery_parts());

  sk::RecoveryState r = sk::read_recovery(path);
  sk::ui::DocumentSession restored(std::move(r.document));
  EXPECT_EQ(restored.parts().size(), 1u);  // without the scene: one part for the whole file
  restored.restore_parts(std::move(r.parts));
  restored.set_active_sculpt(r.active_sculpt);
  ASSERT_EQ(restored.parts().size(), session.parts().size());
  for (size_t p = 0; p < session.parts().size(); ++p) {
    const sk::Part &a = restored.parts()[p], &b = session.parts()[p];
    EXPECT_EQ(a.node, b.node);
    EXPECT_EQ(a.mesh, b.mesh);
    EXPECT_EQ(a.first_vertex, b.first_vertex);
    EXPECT_EQ(a.vertex_count, b.vertex_count);
    EXPECT_EQ(a.sculpts, b.sculpts) << a.node;
  }
  EXPECT_EQ(restored.parts_state(), session.parts_state());
  EXPECT_EQ(restored.parts_state().locked, (std::vector<bool>{false, true, true, false}));
  EXPECT_EQ(restored.parts_state().hidden, (std::vector<bool>{false, false, false, true}));
  // Select all: only the body is selectable, and only the body reaches the tools.
  restored.set_selection(sk::VertexWeights::Ones(restored.num_vertices()), "Select all");
  const sk::VertexWeights tools = restored.tool_selection();
  for (size_t p = 0; p < restored.parts().size(); ++p) {
    const sk::Part& part = restored.parts()[p];
    EXPECT_EQ(tools.segment(part.first_vertex, part.vertex_count).sum(), p == kBody ? part.vertex_count : 0.0)
        << part.node;
  }
  // A sculpt made after the restore that moves the hat is carried by the hat's mesh only.
  sk::Positions lift = restored.document().rest;
  lift.row(restored.parts()[kHat].first_vertex).y() += 0.25;
  EXPECT_EQ(restored.add_sculpt({"lift", sk::SculptShape(restored.document().rest, lift)}), "");
  EXPECT_EQ(sk::ui::parts_carrying_text(restored.parts(), "lift"), "HatNode");
}

TEST(UiAutosave, LockingOrHidingAPartMakesTheAutosaveDue) {
  const std::string dir = sk::test::make_temp_dir("ui_autosave_parts_due");
  sk::ui::DocumentSession session(sk::load_document(sk::test::character_scene().write(dir + "/scene.gltf")));
  sk::ui::AutosaveClock clock(60.0);
  clock.mark_written(0.0, session.recovery_state_id());
  EXPECT_FALSE(clock.due(100.0, session.recovery_state_id()));
  const sk::ui::PartsState same = session.parts_state();
  session.set_parts_state(same);  // no change: nothing new to write
  EXPECT_FALSE(clock.due(100.0, session.recovery_state_id()));
  session.set_parts_state(sk::ui::toggle_locked(session.parts(), same, 1));
  EXPECT_TRUE(clock.due(100.0, session.recovery_state_id()));
  clock.mark_written(100.0, session.recovery_state_id());
  session.set_parts_state(sk::ui::toggle_hidden(session.parts_state(), 3));
  EXPECT_TRUE(clock.due(200.0, session.recovery_state_id()));
}

TEST(UiAutosave, ClockFiresOncePerIntervalAndOnlyWhenChanged) {
  sk::ui::AutosaveClock clock(60.0);
  clock.mark_clean(0.0, 7);
  EXPECT_FALSE(clock.due(120.0, 7));  // unchanged since load
  EXPECT_FALSE(clock.due(30.0, 8));   // changed but interval not over
  EXPECT_TRUE(clock.due(61.0, 8));
  clock.mark_written(61.0, 8);
  EXPECT_FALSE(clock.due(200.0, 8));
  EXPECT_FALSE(clock.due(100.0, 9));
  EXPECT_TRUE(clock.due(121.0, 9));
}

TEST(UiAutosave, RecoveryFileWritesAModifiedSessionWhenDueAndRemovesIt) {
  const std::string dir = sk::test::make_temp_dir("ui_autosave_recovery_file");
  sk::ui::RecoveryFile file(dir + "/recovery.skr", 60.0);
  sk::ui::DocumentSession clean(sphere_document());
  file.mark_clean(clean, 0.0);
  EXPECT_EQ(file.tick(clean, 0.0, true), "");
  EXPECT_FALSE(file.exists());  // unmodified: nothing to recover, even when forced

  const sk::ui::DocumentSession edited = session_with_applied_edit();
  EXPECT_EQ(file.tick(edited, 30.0, false), "");
  EXPECT_FALSE(file.exists());  // the interval is not over
  EXPECT_EQ(file.tick(edited, 61.0, false), "");
  ASSERT_TRUE(file.exists());
  EXPECT_EQ(sk::read_recovery(file.path()).active_sculpt, 1);
  file.remove();
  EXPECT_FALSE(file.exists());
  EXPECT_EQ(file.tick(edited, 200.0, false), "");  // that state was written already
  EXPECT_FALSE(file.exists());
  EXPECT_EQ(file.tick(edited, 200.0, true), "");  // an Apply writes at once
  EXPECT_TRUE(file.exists());

  sk::ui::RecoveryFile blocked(dir + "/recovery.skr/inside", 60.0);  // a file where the folder goes
  EXPECT_NE(blocked.tick(edited, 0.0, true), "");
}

}  // namespace
