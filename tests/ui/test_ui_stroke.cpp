// Stroke without a window: a press on the mesh paints and one on the background navigates, a drag
// moves the camera as the camera's own gesture would, release ends the gesture, the stroke
// remembers the part it started on, and the picker follows the shown shape.
#include <gtest/gtest.h>

#include "app/ui/stroke.h"
#include "core/mesh/primitives.h"

namespace {

using sk::ui::PointerInput;

// A framed sphere under a camera, with the stroke over it.
struct SphereView {
  sk::ui::DocumentSession session{sphere()};
  sk::ui::OrbitCamera camera;
  sk::ui::Stroke stroke;
  sk::ui::ShownPositions shown = [this](sk::Positions& scratch) -> const sk::Positions& {
    return session.shown_positions(nullptr, scratch);
  };
  std::vector<int> parts_asked;
  sk::ui::PartOfVertex part_of = [this](int v) {
    parts_asked.push_back(v);
    return std::string("arm");
  };

  SphereView() {
    camera.width = 400;
    camera.height = 400;
    camera.frame(Eigen::Vector3d::Zero(), 10.0);
    stroke.update_picker(session, 0, shown);
  }
  static sk::Document sphere() {
    const sk::Mesh m = sk::make_quad_sphere(8, 10.0);
    sk::Document doc;
    doc.topology = m.topology;
    doc.rest = m.positions;
    doc.add_sculpt("copy", m.positions);
    return doc;
  }
  bool frame(const PointerInput& input) { return stroke.handle(input, camera, session, shown, part_of); }
  long selected() const { return (session.selection().array() > 0).count(); }
};

PointerInput at(double x, double y) {
  PointerInput in;
  in.window_x = x + 300;  // the viewport starts right of the tool panel
  in.window_y = y + 20;
  in.x = x;
  in.y = y;
  in.in_viewport = true;
  return in;
}

PointerInput press(PointerInput in, int button) {
  in.clicked[button] = in.down[button] = true;
  return in;
}

PointerInput hold(PointerInput in, int button) {
  in.down[button] = true;
  return in;
}

TEST(UiStroke, APressOnTheMeshPaintsUntilRelease) {
  SphereView v;
  v.frame(at(200, 200));
  ASSERT_TRUE(v.stroke.hover());
  EXPECT_FALSE(v.frame(press(at(200, 200), 0)));
  EXPECT_TRUE(v.stroke.painting());
  EXPECT_FALSE(v.stroke.navigating());
  EXPECT_GT(v.selected(), 0);
  EXPECT_EQ(v.stroke.part(), "arm");
  ASSERT_EQ(v.parts_asked.size(), 1u);
  EXPECT_EQ(v.parts_asked[0], v.stroke.hover()->vertex);

  const long after_first_dab = v.selected();
  EXPECT_FALSE(v.frame(hold(at(260, 200), 0)));
  EXPECT_GT(v.selected(), after_first_dab);  // the drag painted more
  EXPECT_TRUE(v.frame(at(260, 200)));        // released: the stroke ends once
  EXPECT_FALSE(v.stroke.painting());
  EXPECT_TRUE(v.session.history().can_undo());
  EXPECT_EQ(v.session.history().undo_label(), "Paint selection");
  EXPECT_FALSE(v.frame(at(260, 200)));
  EXPECT_EQ(v.stroke.part(), "arm");  // remembered after the stroke, for the status line
}

TEST(UiStroke, APressOnTheBackgroundOrbitsByTheDrag) {
  SphereView v;
  const sk::ui::OrbitCamera before = v.camera;
  v.frame(at(5, 5));
  EXPECT_FALSE(v.stroke.hover());
  v.frame(press(at(5, 5), 0));
  EXPECT_FALSE(v.stroke.painting());
  EXPECT_TRUE(v.stroke.navigating());
  EXPECT_EQ(v.selected(), 0);
  EXPECT_TRUE(v.parts_asked.empty());

  v.frame(hold(at(25, 12), 0));
  sk::ui::OrbitCamera expected = before;
  expected.orbit(20, 7);
  EXPECT_DOUBLE_EQ(v.camera.yaw, expected.yaw);
  EXPECT_DOUBLE_EQ(v.camera.pitch, expected.pitch);
  EXPECT_NE(v.camera.yaw, before.yaw);

  v.frame(at(40, 12));  // released: the move after it leaves the camera alone
  EXPECT_FALSE(v.stroke.navigating());
  EXPECT_DOUBLE_EQ(v.camera.yaw, expected.yaw);
}

TEST(UiStroke, AltOnTheMeshNavigatesInsteadOfPainting) {
  SphereView v;
  PointerInput in = press(at(200, 200), 0);
  in.alt = true;
  v.frame(at(200, 200));
  v.frame(in);
  EXPECT_TRUE(v.stroke.navigating());
  EXPECT_FALSE(v.stroke.painting());
  EXPECT_EQ(v.selected(), 0);
  PointerInput held = hold(at(200, 200), 0);
  held.alt = true;
  v.frame(held);
  EXPECT_FALSE(v.stroke.hover());  // no picking while navigating
}

TEST(UiStroke, OtherButtonsPanAndAltRightButtonDollies) {
  SphereView v;
  const sk::ui::OrbitCamera before = v.camera;
  v.frame(at(200, 200));
  v.frame(press(at(200, 200), 1));
  v.frame(hold(at(210, 200), 1));
  sk::ui::OrbitCamera panned = before;
  panned.pan(10, 0);
  EXPECT_TRUE(v.camera.target.isApprox(panned.target));
  EXPECT_NE(v.camera.target, before.target);
  v.frame(at(210, 200));

  SphereView w;  // Alt+RMB dollies (Maya)
  PointerInput in = press(at(200, 200), 1);
  in.alt = true;
  w.frame(at(200, 200));
  w.frame(in);
  w.frame(hold(at(200, 220), 1));
  sk::ui::OrbitCamera dollied = before;
  dollied.dolly(std::exp(-20 * 0.005));
  EXPECT_DOUBLE_EQ(w.camera.distance, dollied.distance);
  EXPECT_EQ(w.camera.target, before.target);

  SphereView m;  // Alt+MMB pans, as MMB does
  in = press(at(200, 200), 2);
  in.alt = true;
  m.frame(at(200, 200));
  m.frame(in);
  m.frame(hold(at(210, 200), 2));
  EXPECT_TRUE(m.camera.target.isApprox(panned.target));
  EXPECT_DOUBLE_EQ(m.camera.distance, before.distance);
}

TEST(UiStroke, NoPaintingWhereTheViewportCannotPaint) {
  SphereView v;
  PointerInput in = press(at(200, 200), 0);
  in.can_paint = false;
  v.frame(in);
  EXPECT_FALSE(v.stroke.hover());
  EXPECT_FALSE(v.stroke.painting());
  EXPECT_TRUE(v.stroke.navigating());

  SphereView outside;
  in = press(at(200, 200), 0);
  in.in_viewport = false;
  outside.frame(in);
  EXPECT_FALSE(outside.stroke.painting());
  EXPECT_FALSE(outside.stroke.navigating());
}

TEST(UiStroke, TheWheelZoomsTowardsTheHoveredPoint) {
  SphereView v;
  PointerInput in = at(200, 200);
  in.wheel = 1;
  const double before = v.camera.distance;
  v.frame(in);
  ASSERT_TRUE(v.stroke.hover());
  EXPECT_LT(v.camera.distance, before);
}

TEST(UiStroke, ThePickerFollowsTheShownShape) {
  SphereView v;
  v.frame(at(200, 200));
  ASSERT_TRUE(v.stroke.hover());
  const double depth = v.stroke.hover()->distance;
  // The viewport now shows the sphere scaled to half its size: the hit moves away.
  sk::Positions half = v.session.document().rest * 0.5;
  sk::ui::ShownPositions shrunk = [&](sk::Positions&) -> const sk::Positions& { return half; };
  v.stroke.update_picker(v.session, 0, shrunk);  // same versions: the picker keeps its shape
  v.stroke.handle(at(200, 200), v.camera, v.session, shrunk, v.part_of);
  EXPECT_DOUBLE_EQ(v.stroke.hover()->distance, depth);
  v.stroke.update_picker(v.session, 1, shrunk);  // a new preview: refit
  v.stroke.handle(at(200, 200), v.camera, v.session, shrunk, v.part_of);
  ASSERT_TRUE(v.stroke.hover());
  EXPECT_NEAR(v.stroke.hover()->distance, depth + 5.0, 0.5);
}

}  // namespace
