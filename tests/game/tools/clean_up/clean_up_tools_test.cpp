// Clean Up tools (command_switch, clean_up_curve, select) on the workbench:
// switching by the shoulder click, curves from clicked points and a
// double-click, and move / copy / delete of a selected object by gesture,
// each checked in the document and undone.
#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "engine/geom/curve_query.h"
#include "engine/input/desktop_pen.h"
#include "engine/input/tracker_source.h"
#include "game/core/tool_registry.h"
#include "game/gesture/gesture_generator.h"
#include "game/tools/clean_up_curve/clean_up_curve.h"
#include "game/tools/command_switch/command_switch.h"
#include "game/tools/depth_cues/depth_cues.h"
#include "game/tools/menu/menu.h"
#include "game/tools/select/select.h"
#include "game/tools/surface_build/surface_build.h"
#include "game/workbench/guides.h"
#include "game/workbench/session.h"
#include "game/workbench/workbench.h"
#include "tests/game/tools/tool_world.h"

namespace spatial::tools {
namespace {

using workbench::Mode;

struct World : test::ToolWorld {
  using test::ToolWorld::ToolWorld;
  bool told(const std::string& part) const {
    for (const std::string& n : notices)
      if (n.find(part) != std::string::npos) return true;
    return false;
  }
  // Tab at the keyboard: the application switches the mode between frames.
  void tab() {
    bench().mode = bench().mode == Mode::RoughSketch ? Mode::CleanUp : Mode::RoughSketch;
    bench().tool = bench().mode == Mode::CleanUp ? "select" : "line";
    pen(resources.get<input::PenState>().position_mm, false);
  }
  void click(glm::dvec3 p) {
    pen(p, true);
    pen(p, true);
    pen(p, false);
    for (int i = 0; i < 10; ++i) pen(p, false);  // 0.1 s apart: not a double-click
  }
  void double_click(glm::dvec3 p) {
    pen(p, true);
    pen(p, false);
    pen(p, true);
    pen(p, false);
  }
  glm::dvec3 shoulder() {
    game::CommandSwitcher s;
    return s.shoulder(resources.get<input::EyePoints>(), true);
  }
  glm::dvec3 icon(const std::string& label) {
    glm::dvec3 at(1e9);
    registry.view<const workbench::MenuIcon>().each([&](const workbench::MenuIcon& i) {
      if (i.label == label) at = i.centre_mm;
    });
    SPATIAL_ASSERT(at.x < 1e8, "no menu icon " + label);
    return at;
  }
  // A point on the first curve halfway between passage points 1 and 2 (away from both, so
  // a press there takes the whole curve rather than grabbing a point).
  glm::dvec3 on_curve_between_points() {
    const document::Curve& c = *all<document::Curve>()[0];
    return geom::closest_point(c.curve, 0.5 * (c.passage[1] + c.passage[2])).point;
  }
  void to_clean_up() {
    click(shoulder());
    ASSERT_EQ(bench().mode, Mode::CleanUp);
  }
  // Places a curve through 4 points.
  void make_curve(glm::dvec3 offset = glm::dvec3(0.0)) {
    const glm::dvec3 pts[] = {{100, -100, 0}, {120, -30, 40}, {110, 40, 20}, {100, 100, -10}};
    for (int i = 0; i < 3; ++i) click(pts[i] + offset);
    double_click(pts[3] + offset);
  }
  // In Clean Up: two curves, 120 mm apart, and the ruled surface between them.
  void make_ruled_surface() {
    to_clean_up();
    make_curve();
    make_curve({0, 0, 120});
    click(icon("RULED"));
    click(glm::dvec3(120, -30, 40));
    click(glm::dvec3(120, -30, 160));
  }
  // A generated drag of the given kind, starting at `from`.
  void gesture_drag(game::Gesture kind, glm::dvec3 from, std::uint32_t seed = 5) {
    std::mt19937 rng(seed);
    const game::LabelledDrag drag = game::generate_drag(game::UserStyle{}, kind, rng);
    const glm::dvec3 shift = from - drag.p.front();
    for (const glm::dvec3& p : drag.p) pen(p + shift, true);
    pen(drag.p.back() + shift, false);
    for (int i = 0; i < 10; ++i) pen(drag.p.back() + shift, false);
  }
};

TEST(CommandSwitch, AShoulderClickTogglesTheModeAndDrawsNothing) {
  World w;
  EXPECT_EQ(w.bench().mode, Mode::RoughSketch);
  w.click(w.shoulder());
  EXPECT_EQ(w.bench().mode, Mode::CleanUp);
  EXPECT_EQ(w.bench().tool, "select");
  w.click(w.shoulder());
  EXPECT_EQ(w.bench().mode, Mode::RoughSketch);
  EXPECT_TRUE(w.all<document::Stroke>().empty());  // the clicks were commands, not lines
}

TEST(CommandSwitch, LeftHandedTheLeftShoulderTogglesTheMode) {
  World w;
  w.bench().left_handed = true;
  game::CommandSwitcher right_handed;
  const auto& eyes = w.resources.get<input::EyePoints>();
  w.click(right_handed.shoulder(eyes, true));  // the right shoulder: now the other hand's side
  EXPECT_EQ(w.bench().mode, Mode::RoughSketch);
  w.click(right_handed.shoulder(eyes, false));  // the left one
  EXPECT_EQ(w.bench().mode, Mode::CleanUp);
}

TEST(CleanUpCurve, ClickedPointsAndADoubleClickMakeAnInterpolatingCurve) {
  World w;
  w.to_clean_up();
  w.make_curve();
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const auto curves = w.all<document::Curve>();
  ASSERT_EQ(curves.size(), 1u);
  ASSERT_EQ(curves[0]->passage.size(), 4u);
  EXPECT_NEAR(glm::distance(curves[0]->passage[1], glm::dvec3(120, -30, 40)), 0.0, 1e-9);
  EXPECT_EQ(curves[0]->curve.degree, 3);
  // The draft's preview is gone; the curve is drawn with its passage points.
  std::size_t shown_points = 0;
  w.registry.view<const document::Curve, const render::PointsDrawable>().each(
      [&](const document::Curve&, const render::PointsDrawable& p) { shown_points = p.points_mm.size(); });
  EXPECT_EQ(shown_points, 4u);
  ASSERT_TRUE(w.session.undo().ok());
  EXPECT_TRUE(w.all<document::Curve>().empty());
}

TEST(CleanUpCurve, ClicksOnTheRoughSketchPlaceFeaturePointsThere) {
  World w;
  // A rough line in Rough Sketch, then Clean Up clicks right on it.
  for (int i = 0; i <= 40; ++i) w.pen({100.0, -100.0 + 5.0 * i, 0.0}, true);
  w.pen({100.0, 100.0, 0.0}, false);
  ASSERT_EQ(w.all<document::Stroke>().size(), 1u);
  w.to_clean_up();
  w.click({100, -100, 0});
  w.click({100, 0, 0});
  w.double_click({100, 100, 0});
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const auto curves = w.all<document::Curve>();
  ASSERT_EQ(curves.size(), 1u);  // the stroke was traced, not selected
  EXPECT_EQ(curves[0]->passage.size(), 3u);
  EXPECT_EQ(w.all<document::Stroke>().size(), 1u);
}

TEST(CleanUpCurve, LeavingCleanUpKeepsTheCurveInProgressShownAndSaysSo) {
  World w;
  w.to_clean_up();
  w.click({100, -100, 0});
  w.click({120, 0, 0});
  w.click(w.shoulder());  // back to Rough Sketch
  EXPECT_EQ(w.bench().mode, Mode::RoughSketch);
  EXPECT_TRUE(w.all<document::Curve>().empty());
  EXPECT_TRUE(w.told("curve in progress kept: 2 points"));
  // Still shown while sketching.
  std::size_t shown = 0;
  w.registry.view<const clean_up_curve::DraftPreview, const render::PointsDrawable>().each(
      [&](const clean_up_curve::DraftPreview&, const render::PointsDrawable& p) {
        if (p.visible) shown = p.points_mm.size();
      });
  EXPECT_EQ(shown, 2u);
  // Back in Clean Up (by Tab this time) the next clicks continue it.
  w.tab();
  EXPECT_TRUE(w.told("curve in progress: 2 points"));
  w.click({110, 60, 10});
  w.double_click({100, 100, 0});
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const auto curves = w.all<document::Curve>();
  ASSERT_EQ(curves.size(), 1u);
  ASSERT_EQ(curves[0]->passage.size(), 4u);
  EXPECT_NEAR(glm::distance(curves[0]->passage[0], glm::dvec3(100, -100, 0)), 0.0, 1e-9);
  EXPECT_NEAR(glm::distance(curves[0]->passage[3], glm::dvec3(100, 100, 0)), 0.0, 1e-9);
}

TEST(CleanUpCurve, TabKeepsTheCurveAndSelectingMeanwhileDoesNotDropIt) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.click({100, -100, 200});
  w.click({120, 0, 200});
  w.click({110, 60, 200});
  w.tab();
  EXPECT_TRUE(w.told("curve in progress kept: 3 points"));
  w.tab();
  w.click(w.on_curve_between_points());  // selects the first curve; the draft waits
  EXPECT_NE(w.resources.get<select::Selection>().object, 0u);
  EXPECT_EQ(w.resources.get<clean_up_curve::CurveDraft>().points_mm.size(), 3u);
  w.click({400, 400, 300});  // empty space: only drops the selection
  EXPECT_EQ(w.resources.get<select::Selection>().object, 0u);
  EXPECT_EQ(w.resources.get<clean_up_curve::CurveDraft>().points_mm.size(), 3u);
  w.double_click({100, 100, 200});  // continues the kept curve and finishes it
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  ASSERT_EQ(w.all<document::Curve>().size(), 2u);
  std::size_t longest = 0;
  for (const document::Curve* c : w.all<document::Curve>()) longest = std::max(longest, c->passage.size());
  EXPECT_EQ(longest, 4u);
}

TEST(CleanUpCurve, EscCancelsTheCurveBeingClickedAndTheNextClickIsJudgedAfresh) {
  World w;
  w.to_clean_up();
  w.make_curve();
  EXPECT_FALSE(clean_up_curve::cancel_curve_in_progress(w.resources));  // nothing in progress
  w.click({100, -100, 200});
  w.click({120, 0, 200});
  EXPECT_TRUE(clean_up_curve::cancel_curve_in_progress(w.resources));
  EXPECT_FALSE(clean_up_curve::cancel_curve_in_progress(w.resources));
  w.pen({0, 0, 0}, false);
  bool shown = false;
  w.registry.view<const clean_up_curve::DraftPreview, const render::PointsDrawable>().each(
      [&](const clean_up_curve::DraftPreview&, const render::PointsDrawable& p) { shown = shown || p.visible; });
  EXPECT_FALSE(shown);
  // The switcher still counts the cancelled curve, but a click on a curve selects it, not a point on it.
  w.click(w.on_curve_between_points());
  EXPECT_NE(w.resources.get<select::Selection>().object, 0u);
  EXPECT_TRUE(w.resources.get<clean_up_curve::CurveDraft>().points_mm.empty());
  w.click({400, 400, 300});  // drops the selection
  EXPECT_EQ(w.resources.get<select::Selection>().object, 0u);
  // And a new curve from empty space, all of it.
  w.click({100, -100, 300});
  w.click({120, 0, 300});
  w.double_click({100, 100, 300});
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  ASSERT_EQ(w.all<document::Curve>().size(), 2u);
  std::size_t new_points = 0;
  for (const document::Curve* c : w.all<document::Curve>())
    if (c->passage[0].z == 300.0) new_points = c->passage.size();
  EXPECT_EQ(new_points, 3u);
}

// Issue 15, item 4: the workspace turns about the selected object's centre,
// so the selection stays where it is on the screen while the rest turns.
TEST(Select, TheWorkspaceTurnsAboutTheSelection) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.make_curve({0, 0, 200});
  w.click(w.on_curve_between_points());  // selects the first curve (the lower one)
  const document::ObjectId selected = w.resources.get<select::Selection>().object;
  ASSERT_NE(selected, 0u);
  auto centre = [&](bool of_selected) {
    glm::dvec3 lo(1e300), hi(-1e300);
    w.registry.view<const document::Curve, const document::DocObject>().each(
        [&](const document::Curve& c, const document::DocObject& o) {
          if ((o.id == selected) != of_selected) return;
          for (const auto& p : c.curve.points) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
          }
        });
    return w.resources.get<workbench::Workspace>().screen_point(0.5 * (lo + hi));
  };
  const glm::dvec3 selected_before = centre(true), other_before = centre(false);
  auto& nav = w.resources.get<input::NavInput>().state;
  nav.rotation = {0.0, 0.0, 1.0};  // a turn about the viewing axis
  for (int i = 0; i < 60; ++i) w.pen({0, 0, 0}, false);
  nav.rotation = {0.0, 0.0, 0.0};
  for (int i = 0; i < 60; ++i) w.pen({0, 0, 0}, false);
  EXPECT_LT(glm::distance(centre(true), selected_before), 1e-6);
  EXPECT_GT(glm::distance(centre(false), other_before), 20.0);
}

TEST(Select, APlainDragMovesTheObject) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.gesture_drag(game::Gesture::Move, w.on_curve_between_points());
  EXPECT_EQ(w.resources.get<select::Selection>().last_gesture, game::Gesture::Move);
  const auto curves = w.all<document::Curve>();
  ASSERT_EQ(curves.size(), 1u);
  const glm::dvec3 moved = curves[0]->passage[1] - glm::dvec3(120, -30, 40);
  EXPECT_GT(glm::length(moved), 20.0);  // the generated move is several cm long
  // Every passage point moved by the same offset.
  EXPECT_NEAR(glm::distance(curves[0]->passage[3] - glm::dvec3(100, 100, -10), moved), 0.0, 1e-9);
  ASSERT_TRUE(w.session.undo().ok());
  EXPECT_NEAR(glm::distance(w.all<document::Curve>()[0]->passage[1], glm::dvec3(120, -30, 40)), 0.0, 1e-9);
}

TEST(Select, ALoopAtTheStartCopiesTheObject) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.gesture_drag(game::Gesture::Copy, w.on_curve_between_points());
  EXPECT_EQ(w.resources.get<select::Selection>().last_gesture, game::Gesture::Copy);
  EXPECT_EQ(w.all<document::Curve>().size(), 2u);
  EXPECT_TRUE(w.told("loop: copied"));
  // Undo from the keys (the Session's pseudo-command) says what it undid.
  w.resources.get<workbench::CommandQueue>().push("history.undo", {});
  w.pen(w.resources.get<input::PenState>().position_mm, false);
  EXPECT_EQ(w.all<document::Curve>().size(), 1u);
  EXPECT_TRUE(w.told("undone: object.copy"));
}

TEST(Select, AShakeDeletesTheObject) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.gesture_drag(game::Gesture::Delete, w.on_curve_between_points());
  EXPECT_EQ(w.resources.get<select::Selection>().last_gesture, game::Gesture::Delete);
  EXPECT_TRUE(w.all<document::Curve>().empty());
  EXPECT_TRUE(w.told("shake: deleted"));
  ASSERT_TRUE(w.session.undo().ok());
  EXPECT_EQ(w.all<document::Curve>().size(), 1u);
}

// A press on the selected curve's passage point without a drag records
// nothing, also at the desktop, where the pen is at another depth on the
// point's ray (it made an empty curve.move_point step).
TEST(Select, APressOnAPointWithoutADragIsNoUndoStep) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.bench().picking.mode = workbench::Workbench::Picking::Mode::ViewRay;
  w.click(w.on_curve_between_points());
  ASSERT_NE(w.resources.get<select::Selection>().object, 0u);
  const std::size_t steps = w.session.editor().history().size();
  const glm::dvec3 eye(700, 0, 0), point(120, -30, 40);               // the second passage point
  w.click(eye + (point - eye) * ((700.0 - 60.0) / (700.0 - 120.0)));  // on its ray, at depth 60
  EXPECT_EQ(w.session.editor().history().size(), steps);
  EXPECT_NEAR(glm::distance(w.all<document::Curve>()[0]->passage[1], glm::dvec3(120, -30, 40)), 0.0, 1e-9);
}

TEST(Select, AClickOnEmptySpaceStartsACurveWhenNothingIsSelected) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.click({400, 400, 300});  // far from the curve
  EXPECT_EQ(w.resources.get<select::Selection>().object, 0u);
  EXPECT_EQ(w.resources.get<clean_up_curve::CurveDraft>().points_mm.size(), 1u);
}

TEST(Select, AClickOnEmptySpaceWithASelectionOnlyDeselects) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.make_curve({0, 0, 200});
  w.click(w.on_curve_between_points());
  const document::ObjectId first = w.resources.get<select::Selection>().object;
  ASSERT_NE(first, 0u);
  w.click({400, 400, 300});  // empty space
  EXPECT_EQ(w.resources.get<select::Selection>().object, 0u);
  EXPECT_TRUE(w.resources.get<clean_up_curve::CurveDraft>().points_mm.empty());  // no curve begun
  // The next click on an object selects it (it is not a point of a curve the deselecting click began).
  w.click(glm::dvec3(120, -30, 240));
  const document::ObjectId second = w.resources.get<select::Selection>().object;
  EXPECT_NE(second, 0u);
  EXPECT_NE(second, first);
  EXPECT_TRUE(w.resources.get<clean_up_curve::CurveDraft>().points_mm.empty());
  w.click({400, 400, 300});  // deselects again
  EXPECT_EQ(w.resources.get<select::Selection>().object, 0u);
  // With nothing selected, clicks on empty space make a curve as ever.
  w.click({300, -100, 0});
  w.click({320, 0, 40});
  w.double_click({300, 100, 0});
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  ASSERT_EQ(w.all<document::Curve>().size(), 3u);
  std::size_t points = 0;
  for (const document::Curve* c : w.all<document::Curve>())
    if (c->passage[0].x == 300.0) points = c->passage.size();
  EXPECT_EQ(points, 3u);
}

TEST(Select, EscDeselects) {
  World w;
  w.to_clean_up();
  w.make_curve();
  EXPECT_FALSE(select::deselect(w.resources));
  w.click(w.on_curve_between_points());
  ASSERT_NE(w.resources.get<select::Selection>().object, 0u);
  EXPECT_TRUE(select::deselect(w.resources));
  EXPECT_FALSE(select::deselect(w.resources));
  w.pen({0, 0, 0}, false);
  EXPECT_EQ(w.resources.get<select::Selection>().object, 0u);
  const workbench::HandleKnob* rotate = nullptr;
  w.registry.view<const workbench::HandleKnob>().each([&](const workbench::HandleKnob& k) {
    if (k.kind == workbench::HandleKind::Rotate) rotate = &k;
  });
  ASSERT_NE(rotate, nullptr);
  EXPECT_FALSE(rotate->visible);
}

TEST(SurfaceBuild, EscDisarmsTheSurfaceFunction) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.make_curve({0, 0, 120});
  EXPECT_FALSE(surface_build::disarm(w.resources));
  w.click(w.icon("RULED"));
  w.click(glm::dvec3(120, -30, 40));  // the first curve picked
  ASSERT_EQ(w.resources.get<surface_build::SurfaceBuild>().curves.size(), 1u);
  auto marks_shown = [&] {
    std::size_t n = 0;
    w.registry.view<const surface_build::PickMarks, const render::PointsDrawable>().each(
        [&](const surface_build::PickMarks&, const render::PointsDrawable& p) {
          if (p.visible) n = p.points_mm.size();
        });
    return n;
  };
  EXPECT_EQ(marks_shown(), 1u);  // the pick is marked where it was clicked
  EXPECT_TRUE(surface_build::disarm(w.resources));
  EXPECT_FALSE(surface_build::disarm(w.resources));
  EXPECT_TRUE(w.resources.get<workbench::ArmedSurfaceFunction>().function.empty());
  EXPECT_TRUE(w.resources.get<surface_build::SurfaceBuild>().curves.empty());
  w.pen({0, 0, 0}, false);
  EXPECT_EQ(marks_shown(), 0u);
  EXPECT_EQ(w.resources.get<select::Selection>().object, 0u);  // the mark went with the function
  // Now an ordinary selection (no surface), and a drag moves the curve again (select no longer only marks).
  const document::Curve* upper = nullptr;
  for (const document::Curve* c : w.all<document::Curve>())
    if (c->passage[0].z == 120.0) upper = c;
  ASSERT_NE(upper, nullptr);
  const glm::dvec3 on_upper = geom::closest_point(upper->curve, 0.5 * (upper->passage[1] + upper->passage[2])).point;
  w.gesture_drag(game::Gesture::Move, on_upper);
  EXPECT_TRUE(w.all<document::Surface>().empty());
  EXPECT_EQ(w.resources.get<select::Selection>().last_gesture, game::Gesture::Move);
  int unmoved = 0;
  for (const document::Curve* c : w.all<document::Curve>())
    if (glm::distance(c->passage[0], glm::dvec3(100, -100, 120)) < 1e-9) ++unmoved;
  EXPECT_EQ(unmoved, 0);
}

TEST(Select, DraggingAPassagePointReshapesTheCurveInRealTime) {
  World w;
  w.to_clean_up();
  w.make_curve();
  const glm::dvec3 start(120, -30, 40);
  w.pen(start, true);
  for (int i = 1; i <= 20; ++i) {
    w.pen(start + glm::dvec3(0, 0, 1.5 * i), true);
    if (i == 10) {  // mid-drag: the document already follows
      EXPECT_NEAR(w.all<document::Curve>()[0]->passage[1].z, 40.0 + 15.0, 1e-9);
    }
  }
  w.pen(start + glm::dvec3(0, 0, 30), false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const document::Curve& c = *w.all<document::Curve>()[0];
  EXPECT_NEAR(glm::distance(c.passage[1], start + glm::dvec3(0, 0, 30)), 0.0, 1e-9);
  EXPECT_NEAR(glm::distance(c.passage[0], glm::dvec3(100, -100, 0)), 0.0, 1e-9);  // the others stay
  // The curve passes through the moved point.
  EXPECT_LT(glm::distance(geom::closest_point(c.curve, c.passage[1]).point, c.passage[1]), 1e-6);
  // The whole drag is one undo step.
  ASSERT_TRUE(w.session.undo().ok());
  EXPECT_NEAR(glm::distance(w.all<document::Curve>()[0]->passage[1], start), 0.0, 1e-9);
}

TEST(Select, DraggingAControlPointEditsTheSurfaceIncrementally) {
  World w;
  w.make_ruled_surface();
  ASSERT_EQ(w.all<document::Surface>().size(), 1u);
  document::ObjectId id = 0;
  glm::dvec3 cp(0.0);
  w.registry.view<const document::Surface, const document::DocObject>().each(
      [&](const document::Surface& s, const document::DocObject& o) {
        id = o.id;
        cp = s.surface.point(1, 1);  // not a corner: those are the curves' ends, which a press takes first
      });
  w.pen(cp, true);
  for (int i = 1; i <= 10; ++i) w.pen(cp + glm::dvec3(2.0 * i, 0, 0), true);
  w.pen(cp + glm::dvec3(20, 0, 0), false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const document::Surface& s = *w.all<document::Surface>()[0];
  EXPECT_NEAR(glm::distance(s.surface.point(1, 1), cp + glm::dvec3(20, 0, 0)), 0.0, 1e-9);
  EXPECT_EQ(s.construction, "edited");
  EXPECT_GE(w.session.view().incremental_updates(id), 9u);  // every frame but the first re-used the tessellation
  ASSERT_TRUE(w.session.undo().ok());
  EXPECT_EQ(w.all<document::Surface>()[0]->construction, "ruled");
}

TEST(Select, APressOnASurfacesEdgeCurveTakesTheCurve) {
  World w;
  w.make_ruled_surface();
  ASSERT_EQ(w.all<document::Surface>().size(), 1u);
  // On the lower curve, which is also the surface's edge: the curve moves, the surface stays.
  const glm::dvec3 on_edge = w.on_curve_between_points();
  const document::Curve before = *w.all<document::Curve>()[0];
  w.pen(on_edge, true);
  for (int i = 1; i <= 10; ++i) w.pen(on_edge + glm::dvec3(0, 0, -3.0 * i), true);
  w.pen(on_edge + glm::dvec3(0, 0, -30), false);
  for (int i = 0; i < 10; ++i) w.pen(on_edge + glm::dvec3(0, 0, -30), false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  int moved = 0;
  for (const document::Curve* c : w.all<document::Curve>())
    if (std::abs(c->passage[0].z - (before.passage[0].z - 30.0)) < 1e-6) ++moved;
  EXPECT_EQ(moved, 1);
  EXPECT_EQ(w.all<document::Surface>()[0]->construction, "ruled");
}

TEST(Select, MenuColourRestylesTheSelectedObject) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.click(glm::dvec3(110, 10, 30));  // on the curve, between passage points
  ASSERT_NE(w.resources.get<select::Selection>().object, 0u);
  w.click(w.icon("BLUE"));
  const document::Style* style = nullptr;
  w.registry.view<const document::Curve, const document::Style>().each(
      [&](const document::Curve&, const document::Style& st) { style = &st; });
  ASSERT_NE(style, nullptr);
  EXPECT_FLOAT_EQ(style->colour[2], 0.85f);
}

const workbench::HandleKnob* knob(World& w, const std::string& kind) {
  const workbench::HandleKnob* found = nullptr;
  w.registry.view<const workbench::HandleKnob>().each([&](const workbench::HandleKnob& k) {
    if (workbench::to_string(k.kind) == kind) found = &k;
  });
  return found;
}

TEST(Handles, TheRotateKnobTurnsTheSelectedCurveAboutItsCentre) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.click(w.on_curve_between_points());
  const workbench::HandleKnob* k = knob(w, "rotate");
  ASSERT_NE(k, nullptr);
  ASSERT_TRUE(k->visible);
  const glm::dvec3 c = k->centre_mm;
  const double r = k->ring_radius_mm;
  const glm::dvec3 before = w.all<document::Curve>()[0]->passage[0];
  // Along the ring from the knob (angle 0, +Y) a quarter turn to +Z.
  for (int i = 0; i <= 20; ++i) {
    const double a = 1.5707963267948966 * i / 20;
    w.pen(c + r * glm::dvec3(0, std::cos(a), std::sin(a)), true);
  }
  w.pen(c + r * glm::dvec3(0, 0, 1), false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const glm::dvec3 after = w.all<document::Curve>()[0]->passage[0];
  // A quarter turn about X: (y, z) -> (-z, y) around the centre.
  const glm::dvec3 d = before - c;
  EXPECT_NEAR(glm::distance(after, c + glm::dvec3(d.x, -d.z, d.y)), 0.0, 1e-6);
  ASSERT_TRUE(w.session.undo().ok());  // the whole turn is one step
  EXPECT_NEAR(glm::distance(w.all<document::Curve>()[0]->passage[0], before), 0.0, 1e-9);
}

TEST(Handles, TheScaleKnobResizesTheSelectedCurve) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.click(w.on_curve_between_points());
  const workbench::HandleKnob* k = knob(w, "scale");
  ASSERT_NE(k, nullptr);
  const glm::dvec3 c = k->centre_mm, start = k->position_mm;
  const glm::dvec3 before = w.all<document::Curve>()[0]->passage[3];
  for (int i = 0; i <= 10; ++i) w.pen(c + (1.0 + 0.5 * i / 10) * (start - c), true);
  w.pen(c + 1.5 * (start - c), false);
  const glm::dvec3 after = w.all<document::Curve>()[0]->passage[3];
  EXPECT_NEAR(glm::distance(after, c + 1.5 * (before - c)), 0.0, 1e-6);
}

TEST(Handles, ADraggedKnobStaysUnderThePen) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.click(w.on_curve_between_points());
  const glm::dvec3 c = knob(w, "rotate")->centre_mm;
  const double r = knob(w, "rotate")->ring_radius_mm;
  for (int i = 0; i <= 10; ++i) {
    const double a = 0.1 * i;
    const glm::dvec3 at =
        c + r * glm::dvec3(0, std::cos(a), std::sin(a)) + glm::dvec3(0, 3.0 * i, 0);  // off the ring too
    w.pen(at, true);
    if (i > 0) {
      EXPECT_NEAR(glm::distance(knob(w, "rotate")->position_mm, at), 0.0, 1e-9) << i;
      EXPECT_NEAR(knob(w, "rotate")->ring_radius_mm, r, 1e-9);  // a turn keeps the ring
    }
  }
  w.pen(c + r * glm::dvec3(0, 0, 1), false);
  // The scale knob: under the pen, the ring through it.
  w.pen(c + r * glm::dvec3(0, 0, 1), false);
  const glm::dvec3 s0 = knob(w, "scale")->position_mm, sc = knob(w, "scale")->centre_mm;
  for (int i = 0; i <= 10; ++i) {
    const glm::dvec3 at = sc + (1.0 + 0.05 * i) * (s0 - sc);
    w.pen(at, true);
    if (i > 0) {
      EXPECT_NEAR(glm::distance(knob(w, "scale")->position_mm, at), 0.0, 1e-9) << i;
      EXPECT_NEAR(knob(w, "scale")->ring_radius_mm, glm::length((at - sc) * glm::dvec3(0, 1, 1)), 1e-9);
    }
  }
  w.pen(sc + 1.5 * (s0 - sc), false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
}

// Where the eyes (midway) see p on the screen plane X = 0.
glm::dvec3 seen_on_screen(const glm::dvec3& p, const glm::dvec3& eye) {
  return eye + (eye.x / (eye.x - p.x)) * (p - eye);
}

TEST(Handles, AreSizedToTheViewAndKeptOnTheScreen) {
  const render::ScreenRect screen{1600.0, 1200.0, 0.0};
  const glm::dvec3 eye(700, 0, 0);
  // A small object: knobs of a constant angle at the eye, the ring just around it.
  const select::HandleLayout small = select::handle_layout({0, 0, 0}, 50.0, eye, screen);
  EXPECT_NEAR(small.knob_radius_mm, select::kKnobAngle * 700.0, 1e-9);
  EXPECT_GT(small.ring_radius_mm, 50.0);
  EXPECT_LT(small.ring_radius_mm, 50.0 + 4.0 * small.knob_radius_mm);
  // Twice as far from the eyes: twice as big, the same as seen.
  const select::HandleLayout far = select::handle_layout({-700, 0, 0}, 50.0, eye, screen);
  EXPECT_NEAR(far.knob_radius_mm, 2.0 * small.knob_radius_mm, 1e-9);
  // A large object: the ring spans at most 40% of the screen's height as seen.
  const select::HandleLayout large = select::handle_layout({300, 0, 0}, 900.0, eye, screen);
  const double seen_ring = glm::distance(seen_on_screen(large.rotate_mm, eye), seen_on_screen({300, 0, 0}, eye));
  EXPECT_NEAR(seen_ring, 0.5 * select::kMaxRingFraction * 1200.0, 1e-6);
  // An object at the screen's top right: both knobs stay inside the screen (as seen), at their depth.
  const select::HandleLayout corner = select::handle_layout({100, 680, 480}, 120.0, eye, screen);
  for (const glm::dvec3& k : {corner.rotate_mm, corner.scale_mm}) {
    const glm::dvec3 q = seen_on_screen(k, eye);
    EXPECT_LE(std::abs(q.y), 800.0 - corner.knob_radius_mm);
    EXPECT_LE(std::abs(q.z), 600.0 - corner.knob_radius_mm);
    EXPECT_NEAR(k.x, 100.0, 1e-9);
  }
}

TEST(Handles, AHugeCurvesRingStaysAFractionOfTheScreen) {
  World w;
  w.to_clean_up();
  w.click({100, -700, -500});
  w.click({100, 0, 500});
  w.double_click({100, 700, -500});
  w.click({100, 0, 500});  // on the curve's middle passage point: selects it
  const workbench::HandleKnob* k = knob(w, "rotate");
  ASSERT_NE(k, nullptr);
  ASSERT_TRUE(k->visible);
  const glm::dvec3 eye(700, 0, 0);  // the test world's eyes
  const double seen = glm::distance(seen_on_screen(k->position_mm, eye), seen_on_screen(k->centre_mm, eye));
  EXPECT_LE(seen, 0.5 * select::kMaxRingFraction * 1200.0 + 1e-6);  // was 1.15 x 860 + 10 mm: the whole screen
  for (const char* kind : {"rotate", "scale"}) {
    const glm::dvec3 q = seen_on_screen(knob(w, kind)->position_mm, eye);
    EXPECT_LE(std::abs(q.y), 800.0);
    EXPECT_LE(std::abs(q.z), 600.0);
  }
}

const select::SelectionHighlight* highlight(World& w) {
  const select::SelectionHighlight* found = nullptr;
  w.registry.view<const select::SelectionHighlight>().each([&](const select::SelectionHighlight& h) { found = &h; });
  return found;
}

TEST(Select, TheSelectedCurveIsHighlightedAndTheMarkerOnlyShowsWhileDragging) {
  World w;
  w.to_clean_up();
  w.make_curve();
  ASSERT_NE(highlight(w), nullptr);
  EXPECT_FALSE(highlight(w)->visible);
  const glm::dvec3 on = w.on_curve_between_points();
  w.pen(on, true);
  w.pen(on, true);
  // While the press holds it, the marker is at the pen.
  const select::SelectionMarker* marker = nullptr;
  w.registry.view<const select::SelectionMarker>().each([&](const select::SelectionMarker& m) { marker = &m; });
  ASSERT_NE(marker, nullptr);
  EXPECT_TRUE(marker->visible);
  w.pen(on, false);
  w.pen(on, false);
  EXPECT_FALSE(marker->visible);  // no grab marker after the release
  const select::SelectionHighlight* h = highlight(w);
  ASSERT_TRUE(h->visible);
  // The halo runs along the curve, wider than it, just behind it as the eyes see it.
  const document::Curve& c = *w.all<document::Curve>()[0];
  const glm::dvec3 eye(700, 0, 0);
  ASSERT_GE(h->outline_mm.size(), 10u);
  for (const glm::vec3& p : h->outline_mm) {
    const glm::dvec3 q(p), on = geom::closest_point(c.curve, q).point;
    EXPECT_NEAR(glm::distance(on, q), 0.5 * h->width_mm, 0.5);
    EXPECT_GT(glm::distance(q, eye), glm::distance(on, eye));
  }
  EXPECT_TRUE(h->control_points_mm.empty());  // a curve shows its passage points already
  float curve_width = 0.0f, halo_width = 0.0f;
  w.registry.view<const document::Curve, const render::LineDrawable>().each(
      [&](const document::Curve&, const render::LineDrawable& l) { curve_width = l.width_mm; });
  w.registry.view<const select::SelectionHighlight, const render::LineDrawable>().each(
      [&](const select::SelectionHighlight&, const render::LineDrawable& l) {
        if (l.visible) halo_width = l.width_mm;
      });
  EXPECT_GT(halo_width, curve_width + 2.0f);
  w.click({400, 400, 300});  // deselected: no highlight
  EXPECT_FALSE(highlight(w)->visible);
}

TEST(Select, AnUndoneObjectLeavesNoSelectionHandleOrHighlight) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.click(w.on_curve_between_points());
  ASSERT_NE(w.resources.get<select::Selection>().object, 0u);
  ASSERT_TRUE(w.session.undo().ok());  // the curve is gone
  w.pen({400, 400, 300}, false);
  w.pen({400, 400, 300}, false);
  EXPECT_EQ(w.resources.get<select::Selection>().object, 0u);
  EXPECT_FALSE(highlight(w)->visible);
  EXPECT_FALSE(knob(w, "rotate")->visible);
  EXPECT_FALSE(knob(w, "scale")->visible);
  w.click(w.icon("RED"));  // a style for nothing: the pencil only, no command on a dead object
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
}

TEST(Select, ASelectedSurfaceShowsItsControlPointsAndEvenItsCornersCanBeDragged) {
  World w;
  w.make_ruled_surface();
  document::ObjectId id = 0;
  glm::dvec3 inner(0.0), corner(0.0);
  w.registry.view<const document::Surface, const document::DocObject>().each(
      [&](const document::Surface& s, const document::DocObject& o) {
        id = o.id;
        inner = s.surface.point(1, 1);
        corner = s.surface.point(0, 0);
      });
  w.click(inner);  // selects the surface (a press and release on a control point: no change)
  ASSERT_EQ(w.resources.get<select::Selection>().object, id);
  const select::SelectionHighlight* h = highlight(w);
  ASSERT_TRUE(h->visible);
  const document::Surface& s = *w.all<document::Surface>()[0];
  EXPECT_EQ(h->control_points_mm.size(), s.surface.points.size());
  EXPECT_TRUE(h->closed);  // around the boundary
  bool shown = false;
  w.registry.view<const select::SelectionHighlight, const render::PointsDrawable>().each(
      [&](const select::SelectionHighlight&, const render::PointsDrawable& p) {
        shown = p.visible && p.points_mm.size() == s.surface.points.size();
      });
  EXPECT_TRUE(shown);
  // The corner is also the curve's end, which a press takes first when nothing is selected;
  // with the surface selected it grabs the surface's corner, live.
  w.pen(corner, true);
  for (int i = 1; i <= 10; ++i) {
    w.pen(corner + glm::dvec3(0, 0, -2.0 * i), true);
    if (i == 5) {  // mid-drag: the surface already follows
      EXPECT_NEAR(w.all<document::Surface>()[0]->surface.point(0, 0).z, corner.z - 10.0, 1e-9);
    }
  }
  w.pen(corner + glm::dvec3(0, 0, -20), false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  EXPECT_NEAR(glm::distance(w.all<document::Surface>()[0]->surface.point(0, 0), corner + glm::dvec3(0, 0, -20)), 0.0,
              1e-9);
  for (const document::Curve* c : w.all<document::Curve>()) {  // the curves stay
    for (const glm::dvec3& p : c->passage) EXPECT_GT(glm::distance(p, corner + glm::dvec3(0, 0, -20)), 1.0);
  }
  EXPECT_EQ(w.resources.get<select::Selection>().object, id);
  ASSERT_TRUE(w.session.undo().ok());  // one step
  EXPECT_NEAR(glm::distance(w.all<document::Surface>()[0]->surface.point(0, 0), corner), 0.0, 1e-9);
}

// select alone, with a DragGesture the test decides (no classifier installed) and
// PenClick set by the test (no command_switch).
struct SelectAlone {
  ecs::Registry registry;
  frame::Resources resources;
  workbench::Session session{registry};
  frame::FrameGraph graph;
  std::uint64_t frame_index = 0;
  SelectAlone() : graph(make_graph()) {}
  frame::FrameGraph make_graph() {
    resources.emplace<input::PenState>();
    resources.emplace<input::EyePoints>();
    resources.emplace<game::DragGesture>();
    frame::FrameGraphBuilder b;
    workbench::install_workbench(b, resources);
    select::install_select(b, resources);
    auto g = b.compile({.worker_threads = 0});
    SPATIAL_ASSERT(g.ok(), g.ok() ? "" : g.error().message);
    resources.get<workbench::Workbench>().mode = Mode::CleanUp;
    return std::move(g).value();
  }
  workbench::Session::Applied frame(glm::dvec3 p, bool pressed) {
    auto& pen = resources.get<input::PenState>();
    pen.position_mm = pen.raw_position_mm = p;
    pen.buttons = pressed ? input::kPenPrimary : 0u;
    pen.tracked = true;
    pen.sample_time_s = 0.01 * double(frame_index);
    graph.run_frame(registry, resources, {frame_index++, pen.sample_time_s, 0.01});
    resources.get<workbench::PenClick>() = workbench::PenClick{};  // a click lasts one frame
    return session.apply(resources);
  }
};

TEST(Select, AGestureThatFellBackToAMoveIsToldOnScreen) {
  SelectAlone w;
  w.resources.get<workbench::CommandQueue>().push(
      "curve.create", {{"points", {{100, -100, 0}, {120, 0, 40}, {100, 100, 0}}}, {"degree", 2}});
  w.frame({0, 0, 0}, false);
  document::ObjectId id = 0;
  w.registry.view<const document::Curve, const document::DocObject>().each(
      [&](const document::Curve&, const document::DocObject& o) { id = o.id; });
  ASSERT_NE(id, 0u);
  auto drag = [&](const std::string& fallback) {
    const glm::dvec3 from(110, 50, 25);  // near the curve, away from its passage points (a press there grabs one)
    auto& click = w.resources.get<workbench::PenClick>();
    click.action = game::SwitchAction::Selected;
    click.object = id;
    click.position_mm = from;
    auto& gesture = w.resources.get<game::DragGesture>();
    gesture.dragging = true;
    gesture.decision = game::Gesture::Undecided;
    gesture.fallback.clear();
    for (int i = 0; i <= 10; ++i) w.frame(from + glm::dvec3(0, 3.0 * i, 0), true);
    gesture.dragging = false;
    gesture.decision = game::Gesture::Move;
    gesture.fallback = fallback;  // as the classifier leaves it at the release
    auto applied = w.frame(from + glm::dvec3(0, 30, 0), false);
    EXPECT_TRUE(applied.errors.empty());
    EXPECT_EQ(applied.executed, 1u);  // the move
    return applied.notices;
  };
  EXPECT_EQ(drag("a loop not closed: moved"), std::vector<std::string>{"a loop not closed: moved"});
  EXPECT_TRUE(drag("").empty());  // a plain move says nothing
  // Moved twice by 30 mm.
  w.registry.view<const document::Curve>().each(
      [&](const document::Curve& c) { EXPECT_NEAR(glm::distance(c.passage[1], glm::dvec3(120, 60, 40)), 0.0, 1e-9); });
}

TEST(Mirror, DeletingOneOfALinkedPairDeletesBoth) {
  World w;
  w.pen({0, 0, 0}, false);
  w.click(w.icon("MIRROR"));
  w.to_clean_up();
  w.make_curve();
  ASSERT_EQ(w.all<document::Curve>().size(), 2u);
  w.gesture_drag(game::Gesture::Delete, w.on_curve_between_points());
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  EXPECT_TRUE(w.all<document::Curve>().empty());
  ASSERT_TRUE(w.session.undo().ok());  // one step brings both back
  EXPECT_EQ(w.all<document::Curve>().size(), 2u);
}

TEST(Mirror, TwinsStayLinkedWhileEditingUntilUnlinked) {
  World w;
  w.pen({0, 0, 0}, false);
  w.pen({0, 0, 0}, false);
  w.click(w.icon("MIRROR"));
  w.to_clean_up();
  w.make_curve({0, 0, 0});
  auto curves = w.all<document::Curve>();
  ASSERT_EQ(curves.size(), 2u);  // the curve and its mirror image about the centre plane X = -30
  auto twin_of = [&](const glm::dvec3& p) {
    const document::Curve* found = nullptr;
    for (const document::Curve* c : w.all<document::Curve>())
      if (glm::distance(c->passage[0], p) < 1e-6) found = c;
    return found;
  };
  ASSERT_NE(twin_of({-160, -100, 0}), nullptr);  // (100, -100, 0) mirrored
  // Drag a passage point of the original: the twin follows, mirrored, at once.
  const glm::dvec3 start(120, -30, 40);
  w.pen(start, true);
  for (int i = 1; i <= 10; ++i) w.pen(start + glm::dvec3(0, 0, 2.0 * i), true);
  w.pen(start + glm::dvec3(0, 0, 20), false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const document::Curve* twin = twin_of({-160, -100, 0});
  ASSERT_NE(twin, nullptr);
  EXPECT_NEAR(glm::distance(twin->passage[1], glm::dvec3(-180, -30, 60)), 0.0, 1e-9);
  // One undo step takes back the drag on both.
  ASSERT_TRUE(w.session.undo().ok());
  EXPECT_NEAR(glm::distance(twin_of({-160, -100, 0})->passage[1], glm::dvec3(-180, -30, 40)), 0.0, 1e-9);
  // Unlinked, the twin no longer follows.
  w.click(w.on_curve_between_points());
  w.click(w.icon("UNLINK"));
  w.pen(start, true);
  for (int i = 1; i <= 5; ++i) w.pen(start + glm::dvec3(0, 0, 2.0 * i), true);
  w.pen(start + glm::dvec3(0, 0, 10), false);
  EXPECT_NEAR(glm::distance(twin_of({-160, -100, 0})->passage[1], glm::dvec3(-180, -30, 40)), 0.0, 1e-9);
}

// The non-dominant hand's click (aux button at the aux sensor) for one frame, then released.
void aux_click(World& w, glm::dvec3 at) {
  auto& pen = w.resources.get<input::PenState>();
  pen.aux_position_mm = at;
  pen.aux_tracked = true;
  const glm::dvec3 tip = pen.position_mm;
  auto press = [&](bool down) {
    pen.buttons = down ? input::kAuxPrimary : 0u;
    pen.tracked = true;
    pen.sample_time_s = w.t;
    w.run(w.t);
  };
  (void)tip;
  press(true);
  press(false);
  for (int i = 0; i < 5; ++i) press(false);
}

TEST(NonDominantHand, NearItsShoulderSwitchesSketchAndEraserAndLeavesCleanUp) {
  World w;
  w.pen({0, 0, 0}, false);
  game::CommandSwitcher s;
  const glm::dvec3 left_shoulder = s.shoulder(w.resources.get<input::EyePoints>(), false);
  w.click(w.icon("RIBBON"));
  aux_click(w, left_shoulder);
  EXPECT_EQ(w.bench().tool, "eraser");
  aux_click(w, left_shoulder);
  EXPECT_EQ(w.bench().tool, "ribbon");  // back to the sketch tool it was
  w.to_clean_up();
  aux_click(w, left_shoulder);  // the paper: Clean Up is quit by the other hand's shoulder click
  EXPECT_EQ(w.bench().mode, Mode::RoughSketch);
  EXPECT_EQ(w.bench().tool, "ribbon");
  EXPECT_TRUE(w.all<document::Stroke>().empty());
}

TEST(NonDominantHand, PicksAStrokeInRoughSketchForTheMenusColourWidthAndLayer) {
  World w;
  w.pen({0, 0, 0}, false);
  for (int i = 0; i <= 40; ++i) w.pen({100.0, -100.0 + 5.0 * i, 0.0}, true);
  w.pen({100.0, 100.0, 0.0}, false);
  ASSERT_EQ(w.all<document::Stroke>().size(), 1u);
  w.click(w.icon("LAYER+"));        // Layer 1 (the stroke's) and Layer 2, now active
  aux_click(w, {100.0, 2.0, 1.0});  // the other hand on the stroke
  EXPECT_EQ(w.bench().mode, Mode::RoughSketch);
  w.click(w.icon("RED"));
  w.click(w.icon("8 MM"));
  w.click(w.icon("TO LAYER"));
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  document::ObjectId stroke_layer = 0;
  w.registry.view<const document::Stroke, const document::Style, const document::LayerRef>().each(
      [&](const document::Stroke&, const document::Style& st, const document::LayerRef& l) {
        EXPECT_NEAR(st.colour[0], 0.85f, 1e-6);
        EXPECT_EQ(st.width_mm, 8.0);
        stroke_layer = l.layer;
      });
  EXPECT_EQ(stroke_layer, w.resources.get<workbench::LayerState>().active);
  EXPECT_EQ(w.all<document::Stroke>().size(), 1u);  // nothing drawn by the clicks
  // A pick on empty space drops the selection: the next colour only sets the pencil.
  aux_click(w, {100.0, 300.0, -300.0});
  w.click(w.icon("BLUE"));
  w.registry.view<const document::Stroke, const document::Style>().each(
      [&](const document::Stroke&, const document::Style& st) { EXPECT_NEAR(st.colour[0], 0.85f, 1e-6); });
  // Three undo steps: layer, width, colour.
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(w.session.undo().ok());
  w.registry.view<const document::Stroke, const document::Style>().each(
      [&](const document::Stroke&, const document::Style& st) { EXPECT_NEAR(st.colour[0], 0.1f, 1e-6); });
}

TEST(Select, ObjectsOnHiddenLayersCannotBePicked) {
  World w;
  w.to_clean_up();
  w.make_curve();
  ASSERT_EQ(w.all<document::Curve>().size(), 1u);
  w.click(w.icon("HIDE"));
  const glm::dvec3 on = w.on_curve_between_points();
  w.click(on);  // not a selection: the first point of a new curve
  EXPECT_EQ(w.resources.get<select::Selection>().object, 0u);
  aux_click(w, on);  // nor for the other hand
  EXPECT_EQ(w.resources.get<select::Selection>().object, 0u);
  w.click(w.icon("HIDE"));  // shown again: picked
  w.click(w.shoulder());
  w.click(w.shoulder());
  w.click(on);
  EXPECT_NE(w.resources.get<select::Selection>().object, 0u);
}

TEST(Menu, IconsFloatAsEntitiesWithLabels) {
  World w;
  w.pen({0, 0, 0}, false);
  w.pen({0, 0, 0}, false);
  std::size_t icons = 0, labels = 0;
  w.registry.view<const workbench::MenuIcon, const render::LabelDrawable>().each(
      [&](const workbench::MenuIcon&, const render::LabelDrawable& l) {
        ++icons;
        labels += l.text.empty() ? 0 : 1;
      });
  // game/tools/menu/menu.cpp's default_icons: 10 rows (tests/game/tools/menu checks them), one icon per pen tool.
  EXPECT_EQ(icons, 46u + workbench::pen_tools().size());
  EXPECT_EQ(labels, icons);
}

TEST(Menu, UnchangedPreviewsAreNotRebuilt) {
  World w;
  for (int i = 0; i < 3; ++i) w.pen({0, 0, 0}, false);
  auto revisions = [&] {
    std::uint64_t sum = 0;
    w.registry.view<const workbench::MenuIcon, const render::LabelDrawable>().each(
        [&](const workbench::MenuIcon&, const render::LabelDrawable& l) { sum += l.revision; });
    return sum;
  };
  const std::uint64_t before = revisions();
  for (int i = 0; i < 5; ++i) w.pen({0, 0, 0}, false);
  EXPECT_EQ(revisions(), before);  // idle frames touch no drawable, so render.prepare re-uploads nothing
}

TEST(Menu, ColourAndWidthIconsStyleTheNextStroke) {
  World w;
  w.pen({0, 0, 0}, false);
  w.pen({0, 0, 0}, false);
  w.click(w.icon("RED"));
  w.click(w.icon("4 MM"));
  EXPECT_FLOAT_EQ(w.bench().colour.r, 0.85f);
  EXPECT_DOUBLE_EQ(w.bench().width_mm, 4.0);
  EXPECT_TRUE(w.all<document::Stroke>().empty());  // icon clicks draw nothing
  for (int i = 0; i <= 30; ++i) w.pen({0.0, -50.0 + 3.0 * i, 0.0}, true);
  w.pen({0.0, 40.0, 0.0}, false);
  ASSERT_EQ(w.all<document::Stroke>().size(), 1u);
  const document::Style* style = nullptr;
  w.registry.view<const document::Stroke, const document::Style>().each(
      [&](const document::Stroke&, const document::Style& st) { style = &st; });
  ASSERT_NE(style, nullptr);
  EXPECT_FLOAT_EQ(style->colour[0], 0.85f);
  EXPECT_DOUBLE_EQ(style->width_mm, 4.0);
}

TEST(Menu, ToolMirrorAndLayerIcons) {
  World w;
  w.pen({0, 0, 0}, false);
  w.pen({0, 0, 0}, false);
  w.click(w.icon("RIBBON"));
  EXPECT_EQ(w.bench().tool, "ribbon");
  w.click(w.icon("MIRROR"));
  EXPECT_TRUE(w.bench().mirror);
  EXPECT_TRUE(w.session.document().settings().mirror);  // recorded in the document
  w.click(w.icon("LAYER+"));
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  EXPECT_EQ(w.all<document::Layer>().size(), 2u);  // the implicit Layer 1, and Layer 2
  EXPECT_NE(w.session.document().settings().active_layer, 0u);
}

TEST(Menu, LayersAreMadeChosenHiddenAndLocked) {
  World w;
  w.pen({0, 0, 0}, false);
  w.pen({0, 0, 0}, false);
  w.click(w.icon("LAYER+"));
  w.click(w.icon("LAYER+"));
  const auto& layers = w.resources.get<workbench::LayerState>();
  ASSERT_EQ(layers.layers.size(), 3u);  // Layer 1 (made with the first new one), 2, 3
  EXPECT_EQ(layers.layers[0].name, "Layer 1");
  EXPECT_EQ(layers.layers[2].name, "Layer 3");
  EXPECT_EQ(layers.active, layers.layers[2].id);
  w.click(w.icon("LAYER>"));
  EXPECT_EQ(layers.active, layers.layers[0].id);
  // Draw on the first layer, hide it: the stroke's drawable is hidden; lock it: the eraser cannot touch it.
  for (int i = 0; i <= 20; ++i) w.pen({0.0, -50.0 + 5.0 * i, 0.0}, true);
  w.pen({0.0, 50.0, 0.0}, false);
  w.click(w.icon("HIDE"));
  bool visible = true;
  w.registry.view<const document::Stroke, const render::LineDrawable>().each(
      [&](const document::Stroke&, const render::LineDrawable& l) { visible = l.visible; });
  EXPECT_FALSE(visible);
  w.click(w.icon("HIDE"));
  w.click(w.icon("LOCK"));
  EXPECT_TRUE(layers.layers[0].locked);
  w.click(w.icon("ERASE"));
  w.pen({0.0, 0.0, 0.0}, true);
  w.pen({0.0, 0.0, 0.0}, false);
  EXPECT_EQ(w.all<document::Stroke>().size(), 1u);  // untouched: out of the eraser's reach
  EXPECT_EQ(w.all<document::Stroke>()[0]->samples.size(), 21u);
  EXPECT_TRUE(w.errors.empty()) << w.errors[0];
}

TEST(Menu, WorkspaceScalePresets) {
  World w;
  w.pen({0, 0, 0}, false);
  w.pen({0, 0, 0}, false);
  w.click(w.icon("1:2"));
  EXPECT_NEAR(w.resources.get<workbench::Workspace>().scale, 0.5, 1e-12);
  // The pivot (the working space's middle) stays where it is.
  EXPECT_NEAR(glm::distance(w.resources.get<workbench::Workspace>().screen_point({150, 0, 0}), glm::dvec3(150, 0, 0)),
              0.0, 1e-9);
  w.click(w.icon("1:1"));
  EXPECT_NEAR(w.resources.get<workbench::Workspace>().scale, 1.0, 1e-12);
  ASSERT_TRUE(w.session.undo().ok());  // back to 1:2; the Workspace follows the document at the next apply
  w.pen({0, 0, 0}, false);
  EXPECT_NEAR(w.resources.get<workbench::Workspace>().scale, 0.5, 1e-12);
}

TEST(Menu, TheSecondaryButtonCallsTheMenuToThePen) {
  World w;
  w.pen({0, 0, 0}, false);
  w.pen({0, 0, 0}, false);
  const glm::dvec3 pen(120, -200, -50);
  auto& s = w.resources.get<input::PenState>();
  s.buttons = input::kPenSecondary;
  s.position_mm = pen;
  w.graph.run_frame(w.registry, w.resources, {w.frame_index++, w.t, 1.0 / 120});
  w.pen(pen, false);
  const auto& layout = w.resources.get<menu::MenuLayout>();
  EXPECT_NEAR(glm::distance(w.icon("LINE"), pen + layout.call_offset_mm), 0.0, 1e-9);
}

TEST(SurfaceBuild, RuledFromTwoPickedCurves) {
  World w;
  w.to_clean_up();
  w.make_curve();
  w.make_curve({0, 0, 120});
  ASSERT_EQ(w.all<document::Curve>().size(), 2u);
  w.click(w.icon("RULED"));
  EXPECT_EQ(w.resources.get<surface_build::SurfaceBuild>().function, "ruled");
  w.click(glm::dvec3(120, -30, 40));
  w.click(glm::dvec3(120, -30, 160));
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const auto surfaces = w.all<document::Surface>();
  ASSERT_EQ(surfaces.size(), 1u);
  EXPECT_EQ(surfaces[0]->construction, "ruled");
  EXPECT_EQ(w.all<document::Curve>().size(), 2u);  // the curves stay
  ASSERT_TRUE(w.session.undo().ok());
  EXPECT_TRUE(w.all<document::Surface>().empty());
}

TEST(SurfaceBuild, SweepByDraggingTheBasisCurve) {
  World w;
  w.to_clean_up();
  w.make_curve();
  ASSERT_EQ(w.all<document::Curve>().size(), 1u);
  const document::Curve profile = *w.all<document::Curve>()[0];
  w.click(w.icon("SWEEP"));
  // Press on the basis curve and drag it 120 mm toward the viewer and 30 mm up (the paper's sweep).
  const glm::dvec3 from = w.on_curve_between_points();
  for (int i = 0; i <= 40; ++i) w.pen(from + glm::dvec3(3.0 * i, 0.0, 30.0 * std::sin(0.0392699 * i)), true);
  w.pen(from + glm::dvec3(120.0, 0.0, 30.0), false);
  for (int i = 0; i < 5; ++i) w.pen(from + glm::dvec3(120.0, 0.0, 30.0), false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  ASSERT_EQ(w.all<document::Surface>().size(), 1u);
  ASSERT_EQ(w.all<document::Curve>().size(), 2u);  // the basis and the path, now a curve
  const document::Surface& s = *w.all<document::Surface>()[0];
  EXPECT_EQ(s.construction, "sweep");
  // The basis did not move (select stays out of the way while a function is armed).
  int unmoved = 0;
  for (const document::Curve* c : w.all<document::Curve>())
    if (c->passage.size() == profile.passage.size() && glm::distance(c->passage[0], profile.passage[0]) < 1e-9)
      ++unmoved;
  EXPECT_EQ(unmoved, 1);
  // The path runs from the press to the release.
  const document::Curve* path = nullptr;
  for (const document::Curve* c : w.all<document::Curve>())
    if (glm::distance(c->passage.front(), from) < 1e-6) path = c;
  ASSERT_NE(path, nullptr);
  EXPECT_LT(glm::distance(path->passage.back(), from + glm::dvec3(120.0, 0.0, 30.0)), 1e-6);
  EXPECT_GE(path->passage.size(), 4u);
  // One undo step takes back the path and the surface.
  ASSERT_TRUE(w.session.undo().ok());
  EXPECT_TRUE(w.all<document::Surface>().empty());
  EXPECT_EQ(w.all<document::Curve>().size(), 1u);
}

TEST(SurfaceBuild, SweepResampledPathKeepsItsEnds) {
  std::vector<glm::dvec3> drag;
  for (int i = 0; i <= 100; ++i) drag.push_back({double(i), 0.0, 0.0});
  const auto pts = surface_build::resample_path(drag, 25.0);
  ASSERT_EQ(pts.size(), 5u);
  EXPECT_EQ(pts.front(), drag.front());
  EXPECT_NEAR(glm::distance(pts.back(), drag.back()), 0.0, 1e-12);
  EXPECT_NEAR(pts[2].x, 50.0, 1e-9);
}

TEST(SurfaceBuild, LoftIsFinishedByPickingACurveAgain) {
  World w;
  w.to_clean_up();
  for (int k = 0; k < 3; ++k) w.make_curve({0, 0, 100.0 * k});
  w.click(w.icon("LOFT"));
  for (int k = 0; k < 3; ++k) w.click(glm::dvec3(120, -30, 40 + 100.0 * k));
  EXPECT_TRUE(w.all<document::Surface>().empty());
  w.click(glm::dvec3(120, -30, 240));  // the last one again
  ASSERT_EQ(w.all<document::Surface>().size(), 1u);
  EXPECT_EQ(w.all<document::Surface>()[0]->construction, "loft");
}

TEST(Guides, TheCarPackageFromTheMenuAndSnappingOntoIt) {
  World w;
  w.pen({0, 0, 0}, false);
  w.pen({0, 0, 0}, false);
  w.click(w.icon("GUIDES"));
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  ASSERT_EQ(w.all<document::Guide>().size(), 6u);  // ground, wheelbase, 2 wheels, 2 centre marks
  ASSERT_TRUE(w.session.undo().ok());              // one undo step
  EXPECT_TRUE(w.all<document::Guide>().empty());
  ASSERT_TRUE(w.session.redo().ok());
  w.click(w.icon("SNAP"));
  EXPECT_TRUE(w.bench().snapping);
  // A curve point clicked 6 mm above the ground line lands on it.
  const workbench::CarPackage car;
  w.to_clean_up();
  w.click({car.x_mm, -100.0, car.ground_z_mm + 6.0});
  w.click({car.x_mm + 50.0, 0.0, 0.0});
  w.double_click({car.x_mm + 20.0, 100.0, 50.0});
  const auto curves = w.all<document::Curve>();
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_NEAR(curves[0]->passage[0].z, car.ground_z_mm, 1e-9);
  EXPECT_NEAR(curves[0]->passage[1].x, car.x_mm + 50.0, 1e-9);  // far from any guide: unchanged
}

// A view of one guide, for snap_to_guides.
struct OneGuide {
  const document::Guide& g;
  template <class F>
  void each(F f) const {
    f(g);
  }
};

TEST(Guides, SnappingOntoTheSurfacesOfKnownStructures) {
  using workbench::closest_on_triangle;
  const glm::dvec3 a(0, 0, 0), b(100, 0, 0), c(0, 100, 0);
  EXPECT_EQ(closest_on_triangle({20, 20, 7}, a, b, c), glm::dvec3(20, 20, 0));                       // over the face
  EXPECT_EQ(closest_on_triangle({50, -9, 3}, a, b, c), glm::dvec3(50, 0, 0));                        // beside an edge
  EXPECT_EQ(closest_on_triangle({-5, -5, 1}, a, b, c), a);                                           // past a corner
  EXPECT_LT(glm::distance(closest_on_triangle({80, 80, 0}, a, b, c), glm::dvec3(50, 50, 0)), 1e-9);  // the long edge
  document::Guide box{"box", {{0, 0, 0}, {100, 50, 40}}, {}};
  EXPECT_EQ(workbench::closest_on_guide(box, {50, 25, 45}), glm::dvec3(50, 25, 40));  // above the top face
  EXPECT_EQ(workbench::closest_on_guide(box, {50, 3, 20}), glm::dvec3(50, 0, 20));    // inside: the nearest face
  document::Guide mesh{"mesh", {a, b, c}, {}};
  // A point drawn 6 mm above the middle of a face snaps onto the face, not onto an edge 20+ mm away.
  EXPECT_EQ(workbench::snap_to_guides(glm::dvec3(25, 25, 6), 10.0, OneGuide{mesh}), glm::dvec3(25, 25, 0));
  EXPECT_EQ(workbench::snap_to_guides(glm::dvec3(25, 25, 16), 10.0, OneGuide{mesh}),
            glm::dvec3(25, 25, 16));  // too far
}

TEST(CleanUpCurve, WithSnappingACurveStartsOnAnothersEndAndClosesACoonsLoop) {
  World w;
  w.to_clean_up();
  w.click(w.icon("SNAP"));
  ASSERT_TRUE(w.bench().snapping);
  // Four edges of a loop; every curve after the first starts on (or near) an end of another.
  const glm::dvec3 p00(100, -100, 0), p10(100, 100, 0), p11(100, 100, 150), p01(100, -100, 150);
  auto edge = [&](glm::dvec3 from, glm::dvec3 mid, glm::dvec3 to) {
    w.click(from + glm::dvec3(0, 2, -2));  // a little off: snapping puts it on the end
    w.click(mid);
    w.double_click(to + glm::dvec3(0, -2, 2));
  };
  w.click(p00);
  w.click({110, 0, -5});
  w.double_click(p10);
  edge(p10, {110, 105, 75}, p11);
  edge(p11, {110, 0, 155}, p01);
  edge(p01, {110, -105, 75}, p00);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const auto curves = w.all<document::Curve>();
  ASSERT_EQ(curves.size(), 4u);  // none of the first clicks selected a curve
  w.click(w.icon("COONS"));
  // Pick the four edges by their middles.
  w.click({110, 0, -5});
  w.click({110, 105, 75});
  w.click({110, 0, 155});
  w.click({110, -105, 75});
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  ASSERT_EQ(w.all<document::Surface>().size(), 1u);
  EXPECT_EQ(w.all<document::Surface>()[0]->construction, "coons");
}

TEST(Guides, KnownStructuresFromObjFilesAreSemiTransparent) {
  World w;
  workbench::CommandQueue& q = w.resources.get<workbench::CommandQueue>();
  q.push("guide.import_obj", {{"file", std::string(SPATIAL_ASSETS_DIR) + "/guides/hvac_unit.obj"},
                              {"scale", 0.2},
                              {"offset", {150, 0, -100}}});
  w.pen({0, 0, 0}, false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const auto guides = w.all<document::Guide>();
  ASSERT_EQ(guides.size(), 1u);
  EXPECT_EQ(guides[0]->shape, "mesh");
  EXPECT_EQ(guides[0]->points.size() % 3, 0u);
  EXPECT_GE(guides[0]->points.size(), 36u);  // a box: 12 triangles at least
  bool transparent = false;
  w.registry.view<const document::Guide, const render::MeshDrawable>().each(
      [&](const document::Guide&, const render::MeshDrawable& m) {
        transparent = m.layer == render::DrawLayer::Transparent && m.color.a < 1.0f;
      });
  EXPECT_TRUE(transparent);
  // A bad file: a clear error, nothing changed.
  q.push("guide.import_obj", {{"file", "/nonexistent/unit.obj"}});
  w.pen({0, 0, 0}, false);
  ASSERT_EQ(w.errors.size(), 1u);
  EXPECT_NE(w.errors[0].find("/nonexistent/unit.obj"), std::string::npos);
  EXPECT_EQ(w.all<document::Guide>().size(), 1u);
}

TEST(ViewCues, ZebraSwitchesTheSurfacesInTheApplication) {
  World w;
  w.make_ruled_surface();
  auto surface_material = [&] {
    render::Material m = render::Material::Unlit;
    w.registry.view<const document::Surface, const render::MeshDrawable>().each(
        [&](const document::Surface&, const render::MeshDrawable& d) { m = d.material; });
    return m;
  };
  EXPECT_EQ(surface_material(), render::Material::Shaded);
  w.bench().view.zebra = true;
  w.pen({0, 0, 0}, false);
  EXPECT_EQ(surface_material(), render::Material::Zebra);
  w.bench().view.zebra = false;
  w.pen({0, 0, 0}, false);
  EXPECT_EQ(surface_material(), render::Material::Shaded);
}

TEST(ViewCues, TheFloorGridThePensDropAndTheMirrorPlane) {
  World w;
  w.pen({150, 40, 60}, false);
  w.pen({150, 40, 60}, false);
  const workbench::CarPackage car;
  auto cue = [&](depth_cues::DepthCues::Part part) {
    const depth_cues::DepthCues* found = nullptr;
    w.registry.view<const depth_cues::DepthCues>().each([&](const depth_cues::DepthCues& c) {
      if (c.part == part) found = &c;
    });
    return found;
  };
  using Part = depth_cues::DepthCues::Part;
  ASSERT_NE(cue(Part::Grid), nullptr);
  EXPECT_TRUE(cue(Part::Grid)->visible);
  for (const glm::vec3& p : cue(Part::Grid)->points_mm) ASSERT_NEAR(p.z, car.ground_z_mm, 1e-3);
  // The drop: from the pen's tip straight down onto the floor.
  const depth_cues::DepthCues* drop = cue(Part::Drop);
  ASSERT_NE(drop, nullptr);
  ASSERT_EQ(drop->points_mm.size(), 2u);
  EXPECT_NEAR(glm::distance(glm::dvec3(drop->points_mm[0]), glm::dvec3(150, 40, 60)), 0.0, 1e-3);
  EXPECT_NEAR(glm::distance(glm::dvec3(drop->points_mm[1]), glm::dvec3(150, 40, car.ground_z_mm)), 0.0, 1e-3);
  EXPECT_TRUE(drop->visible);
  // The mirror plane only while mirror drawing is on.
  EXPECT_FALSE(cue(Part::MirrorPlane)->visible);
  w.bench().mirror = true;
  w.pen({150, 40, 60}, false);
  EXPECT_TRUE(cue(Part::MirrorPlane)->visible);
  for (const glm::vec3& p : cue(Part::MirrorPlane)->points_mm) EXPECT_NEAR(p.x, car.x_mm - car.half_width_mm, 1e-3);
  // At half scale the grid follows the workspace like the model.
  w.click(w.icon("1:2"));
  w.pen({150, 40, 60}, false);
  const workbench::Workspace& ws = w.resources.get<workbench::Workspace>();
  for (const glm::vec3& p : cue(Part::Grid)->points_mm)
    ASSERT_NEAR(ws.document_point(glm::dvec3(p)).z, car.ground_z_mm, 1e-2);
  // Each switched off by the view cues.
  w.bench().view.floor_grid = w.bench().view.pen_shadow = w.bench().view.mirror_plane = false;
  w.pen({150, 40, 60}, false);
  EXPECT_FALSE(cue(Part::Grid)->visible);
  EXPECT_FALSE(cue(Part::Drop)->visible);
  EXPECT_FALSE(cue(Part::MirrorPlane)->visible);
}

}  // namespace
}  // namespace spatial::tools

namespace spatial::tools {
namespace {

// Merge keys restart in every process (the tools count their drags from 1):
// a session's edit never merges into the step an earlier session ended with.
TEST(SessionMergeKeys, AnEarlierSessionsLastStepIsNeverMergedInto) {
  const nlohmann::json identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  nlohmann::json moved = identity;
  moved[13] = 50.0;
  ecs::Registry first_registry;
  workbench::Session first(first_registry);
  workbench::CommandOutbox box;
  box.push("workspace.set", {{"matrix", moved}}, "workspace-1");
  ASSERT_TRUE(first.apply(box).errors.empty());
  box.push("workspace.set", {{"matrix", identity}}, "workspace-1");  // the same movement: merged
  ASSERT_TRUE(first.apply(box).errors.empty());
  ASSERT_EQ(first.editor().history().size(), 1u);
  // The next process, on the saved history: its first movement has the same tool key.
  ecs::Registry second_registry;
  workbench::Session second(second_registry);
  second.editor().history() = first.editor().history();
  box.push("workspace.set", {{"matrix", moved}}, "workspace-1");
  ASSERT_TRUE(second.apply(box).errors.empty());
  EXPECT_EQ(second.editor().history().size(), 2u) << "a step of its own, undone on its own";
}

// A desktop mouse under a loaded frame rate (250 ms frames): the four button
// transitions of a double-click all arrive in one slow frame and come out one
// per frame (gpu::Window). Each is stamped when it happened, so the two
// presses stay 0.1 s apart and finish the curve; stamped with the frames'
// times they were 0.5 s apart and the double-click was taken for two clicks.
TEST(CleanUpCurve, ADoubleClickQueuedBehindSlowFramesStillFinishesTheCurve) {
  struct Event {
    double x, y;
    bool pressed;
    double at_s;  // when the user did it
  };
  std::deque<Event> queue;
  input::DesktopInput now_in{.cursor_x = 500, .cursor_y = 500, .window_width = 1000, .window_height = 1000};
  double frame_t = 0.0;
  auto source = input::make_desktop_source([&] {
    input::DesktopInput in = now_in;
    in.event_age_s = 0.0;
    // The window's queue: what happened before this frame, one transition per frame.
    if (!queue.empty() && queue.front().at_s <= frame_t) {
      const Event e = queue.front();
      queue.pop_front();
      in.cursor_x = e.x, in.cursor_y = e.y, in.primary = e.pressed;
      in.event_age_s = frame_t - e.at_s;
      now_in.primary = e.pressed, now_in.cursor_x = e.x, now_in.cursor_y = e.y;
    }
    return in;
  });
  World w(std::shared_ptr<input::TrackerSource>(std::move(source)));
  w.bench().mode = Mode::CleanUp;
  w.bench().tool = "select";
  auto frames_until_drained = [&] {
    for (int k = 0; k < 12; ++k) {
      frame_t += 0.25;
      w.run(frame_t);
    }
  };
  auto click_at = [&](double x, double y, double at) {
    queue.push_back({x, y, true, at});
    queue.push_back({x, y, false, at + 0.05});
  };
  w.run(0.0);
  click_at(300, 500, 0.1);
  frames_until_drained();
  click_at(500, 400, frame_t + 0.1);
  frames_until_drained();
  // The double-click: presses at +0.1 s and +0.2 s, all four inside the next frame.
  click_at(700, 500, frame_t + 0.02);
  click_at(700, 500, frame_t + 0.12);
  frames_until_drained();
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const auto curves = w.all<document::Curve>();
  ASSERT_EQ(curves.size(), 1u) << "the double-click was not recognised";
  EXPECT_EQ(curves[0]->passage.size(), 3u);
}

}  // namespace
}  // namespace spatial::tools
