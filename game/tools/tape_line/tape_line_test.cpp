// The tape line tool through the tools' world (every tool, the workbench and
// the document, as the application runs them), and once through a replayed
// tracker trace (input -> registration -> tools).
#include "game/tools/tape_line/tape_line.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <sstream>

#include "engine/geom/curve_query.h"
#include "engine/input/trace.h"
#include "game/workbench/menu.h"
#include "game/workbench/pen_tools.h"
#include "tests/game/tools/tool_world.h"

namespace spatial::tools::tape_line {
namespace {

struct World : test::ToolWorld {
  using ToolWorld::ToolWorld;
  World() { EXPECT_TRUE(workbench::choose_tool(bench(), "tape")); }
  explicit World(std::shared_ptr<input::TrackerSource> source) : ToolWorld(std::move(source)) {}
  void click(glm::dvec3 p, double gap_s = 0.6) { click_and_rest(p, gap_s); }
  void double_click(glm::dvec3 p) {
    click(p, 0.15);
    click(p, 0.6);
  }
  // A press at the path's start, held along it over `frames` frames, released at its end.
  template <class F>
  void drag(int frames, F f) {
    const double t0 = t;
    for (int i = 0; i <= frames; ++i) pen(t0 + i / 120.0, f(double(i) / frames), true);
    pen(t0 + (frames + 1) / 120.0, f(1.0), false);
    pen(t0 + (frames + 1) / 120.0 + 0.6, f(1.0), false);
  }
  std::vector<const document::Curve*> curves() { return all<document::Curve>(); }
  TapeDraft& draft() { return resources.get<TapeDraft>(); }
  const TapePreview& preview() { return *all<TapePreview>().at(0); }
};

double distance_to_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double u = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::distance(p, a + u * ab);
}

double distance_to_curve(const geom::NurbsCurve& c, const glm::dvec3& p) {
  return glm::distance(geom::closest_point(c, p).point, p);
}

TEST(TapeLine, DescribesItselfToTheMenuTheKeysAndTheHud) {
  EXPECT_TRUE(workbench::check_pen_tools().empty()) << workbench::check_pen_tools().front();
  const workbench::PenToolDescriptor* tape = workbench::find_pen_tool("tape");
  ASSERT_NE(tape, nullptr);
  EXPECT_EQ(workbench::pen_tool_for_key('5'), tape);
  EXPECT_EQ(tape->mode, workbench::Mode::RoughSketch);
  EXPECT_FALSE(tape->glyph.empty());
  // The menu's tool row has its icon, after the built-in tools (whose places recorded traces click).
  World w;
  w.run(0.0);
  std::vector<std::string> row;
  w.registry.view<const workbench::MenuIcon>().each([&](const workbench::MenuIcon& icon) {
    if (icon.action == "tool") row.push_back(icon.value.get<std::string>());
  });
  ASSERT_EQ(row.size(), workbench::pen_tools().size());
  const auto order = workbench::pen_tools();
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_NE(std::find(row.begin(), row.end(), order[i]->id), row.end());
  for (const char* builtin : {"line", "ribbon", "eraser", "select"})
    EXPECT_LT(std::find(order.begin(), order.end(), workbench::find_pen_tool(builtin)),
              std::find(order.begin(), order.end(), tape))
        << builtin;
}

TEST(TapeLine, ClicksLayAStraightTapeAndTheDoubleClickMakesOneDegreeOneCurve) {
  World w;
  const glm::dvec3 a{120, -100, 0}, b{120, 0, 40}, c{140, 80, 40};
  w.click(a);
  EXPECT_EQ(w.draft().pins_mm.size(), 1u);
  // Between the pin and the pen a straight piece follows the pen.
  w.pen(w.t, b, false);
  ASSERT_EQ(w.preview().live_mm.size(), 2u);
  EXPECT_LT(glm::distance(glm::dvec3(w.preview().live_mm[1]), b), 1e-3);
  w.click(b);
  w.double_click(c);
  EXPECT_TRUE(w.errors.empty()) << w.errors.front();
  EXPECT_TRUE(w.draft().empty());
  ASSERT_EQ(w.curves().size(), 1u);
  const document::Curve& curve = *w.curves()[0];
  EXPECT_EQ(curve.degree.value_or(3), 1);
  ASSERT_EQ(curve.passage.size(), 3u);
  EXPECT_LT(glm::distance(curve.passage[1], b), 1e-9);
  // Straight between the pins: every point of the curve lies on one of the two segments.
  for (int i = 0; i <= 40; ++i) {
    const glm::dvec3 p = geom::evaluate(curve.curve, i / 40.0);
    EXPECT_LT(std::min(distance_to_segment(p, a, b), distance_to_segment(p, b, c)), 1e-6) << i;
  }
  // The tape is one undo step.
  ASSERT_TRUE(w.session.undo());
  EXPECT_TRUE(w.curves().empty());
}

TEST(TapeLine, DraggingBendsThePieceIntoASmoothCurveThroughThePath) {
  World w;
  const glm::dvec3 a{120, -150, 0};
  w.click(a);
  // Press at the first point of an arc and drag along it; the piece from the pin bends through it.
  auto arc = [](double u) {
    const double angle = 3.14159265 * (0.15 + 0.7 * u);
    return glm::dvec3(120, -60 - 80 * std::cos(angle), 80 * std::sin(angle));
  };
  w.drag(60, arc);
  EXPECT_EQ(w.draft().pins_mm.size(), 2u);
  ASSERT_EQ(w.draft().bends_mm.size(), 1u);
  EXPECT_GE(w.draft().bends_mm[0].size(), 3u);
  EXPECT_LE(w.draft().bends_mm[0].size(), kMaxBendPoints);
  const glm::dvec3 c{120, 100, 20};
  w.double_click(c);
  ASSERT_TRUE(w.errors.empty()) << w.errors.front();
  const auto curves = w.curves();
  ASSERT_EQ(curves.size(), 2u);  // the bend (a cubic), then the straight piece to c
  const document::Curve* bend = curves[0]->degree.value_or(3) == 3 ? curves[0] : curves[1];
  const document::Curve* straight = bend == curves[0] ? curves[1] : curves[0];
  EXPECT_EQ(straight->degree.value_or(3), 1);
  EXPECT_LT(glm::distance(bend->passage.front(), a), 1e-9);
  EXPECT_LT(glm::distance(straight->passage.back(), c), 1e-9);
  // The bend follows the arc the pen drew (within 2 mm of every point of it).
  double worst = 0.0;
  for (int k = 0; k <= 20; ++k) worst = std::max(worst, distance_to_curve(bend->curve, arc(k / 20.0)));
  EXPECT_LT(worst, 2.0);
  // And the two pieces meet.
  EXPECT_LT(glm::distance(bend->passage.back(), straight->passage.front()), 1e-9);
}

TEST(TapeLine, SnapsPinsToGuidesAndStraightPiecesAlongTheCarsAxes) {
  World w;
  ASSERT_TRUE(w.session.editor().execute(
      "guide.create", {{"shape", "line"}, {"points", {{100, -200, -50}, {100, 200, -50}}}}));
  w.bench().snapping = true;
  w.click({104, -120, -46});  // 5.7 mm from the guide: onto it
  ASSERT_EQ(w.draft().pins_mm.size(), 1u);
  EXPECT_LT(glm::distance(w.draft().pins_mm[0], glm::dvec3(100, -120, -50)), 1e-9);
  // Nowhere near a guide, 2 degrees off the height axis: straight up.
  const glm::dvec3 up = w.draft().pins_mm[0] + glm::dvec3(0.0, 100.0 * std::tan(0.035), 100.0);
  w.click(up);
  ASSERT_EQ(w.draft().pins_mm.size(), 2u);
  EXPECT_LT(glm::distance(w.draft().pins_mm[1], glm::dvec3(100, -120, 50)), 1e-9);
  // 30 degrees off every axis: where the pen was.
  const glm::dvec3 slant = w.draft().pins_mm[1] + glm::dvec3(0.0, 80.0, 46.0);
  w.click(slant);
  EXPECT_LT(glm::distance(w.draft().pins_mm[2], slant), 1e-9);
  w.bench().snapping = false;
  const glm::dvec3 loose = w.draft().pins_mm[2] + glm::dvec3(0.0, 0.5, 60.0);
  w.click(loose);
  EXPECT_LT(glm::distance(w.draft().pins_mm[3], loose), 1e-9);  // snapping off: no axis either
}

TEST(TapeLine, MirrorDrawingMakesLinkedTwinsInTheSameUndoStep) {
  World w;
  w.bench().mirror = true;
  w.click({120, 60, 0});
  w.double_click({120, 160, 30});
  ASSERT_TRUE(w.errors.empty()) << w.errors.front();
  ASSERT_EQ(w.curves().size(), 2u);
  EXPECT_EQ(w.all<document::MirrorTwin>().size(), 2u);
  // The twin is the tape's mirror image about the workbench's mirror plane (the car's centre plane).
  const glm::dvec4 plane = w.bench().mirror_plane;
  const glm::dvec3 n(plane);
  auto mirrored = [&](const glm::dvec3& p) { return p - 2.0 * (glm::dot(n, p) - plane.w) * n; };
  const auto curves = w.curves();
  EXPECT_LT(glm::distance(mirrored(curves[0]->passage.front()), curves[1]->passage.front()), 1e-6);
  EXPECT_LT(glm::distance(mirrored(curves[0]->passage.back()), curves[1]->passage.back()), 1e-6);
  EXPECT_GT(glm::distance(curves[0]->passage.front(), curves[1]->passage.front()), 1.0);
  ASSERT_TRUE(w.session.undo());
  EXPECT_TRUE(w.curves().empty());
}

TEST(TapeLine, IsKeptWhileAnotherToolIsChosenAndDroppedByEsc) {
  World w;
  w.click({120, -100, 0});
  w.click({120, 0, 0});
  ASSERT_TRUE(workbench::choose_tool(w.bench(), "line"));
  w.run(w.t);
  EXPECT_EQ(w.draft().pins_mm.size(), 2u);
  EXPECT_FALSE(w.preview().chosen);  // drawn fainter
  EXPECT_TRUE(w.preview().live_mm.empty());
  ASSERT_TRUE(workbench::choose_tool(w.bench(), "tape"));
  w.click({120, 80, 0});
  EXPECT_EQ(w.draft().pins_mm.size(), 3u);
  const char* said = workbench::cancel_pen_tools(w.resources);
  ASSERT_NE(said, nullptr);
  EXPECT_STREQ(said, "tape dropped");
  EXPECT_TRUE(w.draft().empty());
  EXPECT_EQ(workbench::cancel_pen_tools(w.resources), nullptr);  // nothing left to drop
  EXPECT_TRUE(w.curves().empty());
}

TEST(TapeLine, ALockedLayerRefusesTheFirstPinAndSaysWhy) {
  World w;
  ASSERT_TRUE(w.session.editor().execute("layer.create", {{"name", "Wheels"}, {"activate", true}}));
  const document::ObjectId id = w.session.document().settings().active_layer;
  ASSERT_TRUE(w.session.editor().execute("layer.set_locked", {{"layer", id}, {"locked", true}}));
  w.session.apply(w.resources);
  w.click({120, 0, 0});
  EXPECT_TRUE(w.draft().empty());
  ASSERT_EQ(w.notices.size(), 1u);
  EXPECT_EQ(w.notices[0], "layer 'Wheels' is locked: unlock it to draw");
}

TEST(TapeLine, ALayerLockedMidTapeRefusesPinsAndTheEndAndKeepsTheTape) {
  World w;
  ASSERT_TRUE(w.session.editor().execute("layer.create", {{"name", "Body"}, {"activate", true}}));
  w.session.apply(w.resources);
  w.click({120, -100, 0});
  w.click({120, 0, 0});
  const document::ObjectId id = w.session.document().settings().active_layer;
  ASSERT_TRUE(w.session.editor().execute("layer.set_locked", {{"layer", id}, {"locked", true}}));
  w.session.apply(w.resources);
  w.notices.clear();
  w.click({120, 80, 0});
  w.double_click({120, 80, 0});
  EXPECT_EQ(w.draft().pins_mm.size(), 2u);  // kept, nothing added
  EXPECT_TRUE(w.curves().empty());
  EXPECT_TRUE(w.errors.empty());  // told on the HUD, not refused as a command
  ASSERT_GE(w.notices.size(), 1u);
  EXPECT_NE(w.notices[0].find("is locked: unlock it to draw (the tape is kept)"), std::string::npos) << w.notices[0];
  ASSERT_TRUE(w.session.editor().execute("layer.set_locked", {{"layer", id}, {"locked", false}}));
  w.session.apply(w.resources);
  w.double_click({120, 80, 0});
  EXPECT_EQ(w.curves().size(), 1u);  // unlocked: the kept tape ends
}

TEST(TapeLine, EscWhileThePenIsHeldDropsTheTapeAndTheReleaseLaysNothing) {
  World w;
  w.click({120, -100, 0});
  const double t0 = w.t;
  for (int i = 0; i <= 10; ++i) w.pen(t0 + i / 120.0, {120.0, -90.0 + 8.0 * i, 10.0}, true);
  ASSERT_STREQ(workbench::cancel_pen_tools(w.resources), "tape dropped");
  for (int i = 11; i <= 20; ++i) w.pen(t0 + i / 120.0, {120.0, -90.0 + 8.0 * i, 10.0}, true);
  w.pen(t0 + 21 / 120.0, {120.0, 80.0, 10.0}, false);
  EXPECT_TRUE(w.draft().empty());
  EXPECT_TRUE(w.preview().live_mm.empty());
}

TEST(TapeLine, ADoubleClickWithOnePinDropsTheTapeAndSaysSo) {
  World w;
  w.double_click({120, 0, 0});
  EXPECT_TRUE(w.draft().empty());
  EXPECT_TRUE(w.curves().empty());
  ASSERT_EQ(w.notices.size(), 1u);
  EXPECT_EQ(w.notices[0], "a tape needs two points: tape dropped");
}

TEST(TapeLine, PinsAreInDocumentCoordinatesAtAnyWorkspaceScale) {
  World w;
  ASSERT_TRUE(w.session.editor().execute(
      "workspace.set", {{"matrix", {0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1}}}));
  w.session.apply(w.resources);
  ASSERT_NEAR(w.resources.get<workbench::Workspace>().scale, 0.5, 1e-12);
  w.click({120, -50, 0});
  w.double_click({120, 50, 0});
  ASSERT_EQ(w.curves().size(), 1u);
  EXPECT_LT(glm::distance(w.curves()[0]->passage.front(), glm::dvec3(240, -100, 0)), 1e-9);
  EXPECT_LT(glm::distance(w.curves()[0]->passage.back(), glm::dvec3(240, 100, 0)), 1e-9);
}

TEST(TapeLine, FromAReplayedTraceThroughInputAndRegistration) {
  // Three clicks and a double-click at 120 Hz, the pen resting between them.
  const glm::dvec3 pins[] = {{120, -120, 0}, {120, 0, 60}, {120, 120, 0}};
  std::ostringstream text;
  input::TraceWriter writer(text, /*screen_frame=*/true);
  std::vector<std::pair<double, bool>> presses;  // (time, down) edges
  auto at = [&](double t) {  // where the pen is, and whether it is down, at t
    const int k = std::clamp(int(t / 0.7), 0, 2);
    const double local = t - 0.7 * k;
    const bool last = k == 2;
    const bool down = (local > 0.2 && local < 0.23) || (last && local > 0.3 && local < 0.33);
    return std::pair{pins[k], down};
  };
  const int frames = int(2.4 * 120);
  for (int i = 0; i <= frames; ++i) {
    const double t = i / 120.0;
    writer.write({t, input::TraceSensor::Head, {700.0, 0.0, 0.0}, {1, 0, 0, 0}, 0});
    const auto [p, down] = at(t);
    writer.write({t, input::TraceSensor::Pen, p, {1, 0, 0, 0}, down ? std::uint32_t(input::kPenPrimary) : 0u});
  }
  writer.flush();
  auto trace = input::parse_trace(text.str(), "tape trace");
  ASSERT_TRUE(trace.ok()) << trace.error().message;
  World w(input::make_replay_source(*trace, /*as_fast_as_possible=*/false));
  ASSERT_TRUE(workbench::choose_tool(w.bench(), "tape"));
  for (int i = 0; i <= frames; ++i) w.run(i / 120.0);
  ASSERT_TRUE(w.errors.empty()) << w.errors.front();
  ASSERT_EQ(w.curves().size(), 1u);
  const document::Curve& c = *w.curves()[0];
  EXPECT_EQ(c.degree.value_or(3), 1);
  ASSERT_EQ(c.passage.size(), 3u);
  // The pen at rest is smoothed onto its place: the pins within a millimetre of where it rested.
  for (int k = 0; k < 3; ++k) EXPECT_LT(glm::distance(c.passage[std::size_t(k)], pins[k]), 1.0) << k;
}

TEST(TapeBend, ThinningKeepsAFewEvenlySpacedPointsAwayFromTheEnds) {
  std::vector<glm::dvec3> path;
  for (int i = 0; i <= 200; ++i) path.push_back({0.0, double(i), 0.0});
  const auto kept = thin_bend({0, -5, 0}, path, {0, 205, 0}, 2.0);
  ASSERT_EQ(kept.size(), kMaxBendPoints);
  EXPECT_LT(glm::distance(kept.front(), glm::dvec3(0, 0, 0)), 1e-9);  // the pressed point
  for (std::size_t i = 1; i < kept.size(); ++i) EXPECT_NEAR(kept[i].y - kept[i - 1].y, 205.0 / double(kMaxBendPoints), 1e-9);
  // A short path near the start and the end keeps nothing of it.
  EXPECT_TRUE(thin_bend({0, 0, 0}, {{0, 0.5, 0}, {0, 1, 0}}, {0, 2, 0}, 2.0).empty());
  EXPECT_TRUE(thin_bend({0, 0, 0}, {}, {0, 2, 0}, 2.0).empty());
}

TEST(TapeBend, AxisSnappingOnlyWithinItsAngle) {
  const glm::dvec3 o{10, 20, 30};
  EXPECT_EQ(snap_along_axis(o, o + glm::dvec3(100, 3, -2)), o + glm::dvec3(100, 0, 0));
  EXPECT_EQ(snap_along_axis(o, o + glm::dvec3(0, -100, 5)), o + glm::dvec3(0, -100, 0));
  const glm::dvec3 off = o + glm::dvec3(100, 10, 0);  // 5.7 degrees
  EXPECT_EQ(snap_along_axis(o, off), off);
  EXPECT_EQ(snap_along_axis(o, o), o);
}

}  // namespace
}  // namespace spatial::tools::tape_line
