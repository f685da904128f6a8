// Rough Sketch tools (line_sketch, eraser) driven the way the application
// drives them: a frame graph with the workbench and every registered tool,
// the document on the frame's registry, queued commands applied between
// frames; once through a replayed trace (input -> registration -> tools).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "engine/geom/curve_query.h"
#include "engine/geom/fit.h"
#include "engine/geom/subdivision_surface.h"
#include "engine/geom/tessellate.h"
#include "engine/input/trace.h"
#include "engine/input/tracker_source.h"
#include "game/core/tool_registry.h"
#include "game/registration/registration_system.h"
#include "game/tools/depth_cues/depth_cues.h"
#include "game/tools/eraser/eraser.h"
#include "game/tools/line_sketch/line_sketch.h"
#include "game/tools/pen_cursor/pen_cursor.h"
#include "game/tools/ribbon_sketch/ribbon_sketch.h"
#include "game/tools/workspace/workspace.h"
#include "game/workbench/menu.h"
#include "game/workbench/workbench.h"
#include "tests/game/tools/tool_world.h"

namespace spatial::tools {
namespace {

using workbench::Mode;

struct World : test::ToolWorld {
  using ToolWorld::ToolWorld;
  // A drag along f(u), u in [0, 1], over `frames` frames at 120 Hz, then a release.
  template <class F>
  double drag(double t0, int frames, F f) {
    for (int i = 0; i <= frames; ++i) pen(t0 + i / 120.0, f(double(i) / frames), true);
    const double t = t0 + (frames + 1) / 120.0;
    pen(t, f(1.0), false);
    return t + 1.0 / 120.0;
  }
  std::vector<const document::Stroke*> strokes() {
    std::vector<const document::Stroke*> out;
    registry.view<const document::Stroke>().each([&](const document::Stroke& s) { out.push_back(&s); });
    return out;
  }
  // Visible lines other than the menu's highlight frames.
  std::size_t visible_lines() {
    std::size_t n = 0;
    registry.view<const render::LineDrawable>().each([&](ecs::Entity e, const render::LineDrawable& l) {
      // Not the menu's frames, the pen cursor's ring or the depth cues (the pen's drop line).
      n += l.visible && registry.try_get<workbench::MenuIcon>(e) == nullptr &&
                   registry.try_get<pen_cursor::PenCursor>(e) == nullptr &&
                   registry.try_get<depth_cues::DepthCues>(e) == nullptr
               ? 1
               : 0;
    });
    return n;
  }
  template <class T>
  std::size_t count() {
    std::size_t n = 0;
    registry.view<const T>().each([&](const T&) { ++n; });
    return n;
  }
};

glm::dvec3 wave(double u) { return {100.0 + 20.0 * std::sin(3.0 * u), -150.0 + 300.0 * u, 40.0 * std::sin(6.0 * u)}; }

double max_distance_to_curve(const geom::NurbsCurve& c, const std::vector<document::PenSample>& samples) {
  double worst = 0.0;
  for (const auto& s : samples)
    worst = std::max(worst, glm::distance(geom::closest_point(c, s.position).point, s.position));
  return worst;
}

TEST(LineSketch, ADragBecomesOneFittedStrokeShownLiveWhileDrawing) {
  World w;
  ASSERT_EQ(w.bench().tool, "line");
  for (int i = 0; i <= 30; ++i) w.pen(i / 120.0, wave(i / 60.0), true);
  // While drawing: a live stroke with drawables, nothing in the document yet.
  EXPECT_EQ(w.count<line_sketch::LiveStroke>(), 1u);
  EXPECT_EQ(w.visible_lines(), 1u);
  EXPECT_TRUE(w.strokes().empty());
  for (int i = 31; i <= 60; ++i) w.pen(i / 120.0, wave(i / 60.0), true);
  w.pen(61 / 120.0, wave(1.0), false);
  EXPECT_EQ(w.count<line_sketch::LiveStroke>(), 0u);
  ASSERT_EQ(w.strokes().size(), 1u);
  const document::Stroke& s = *w.strokes()[0];
  EXPECT_EQ(s.samples.size(), 61u);
  EXPECT_LE(max_distance_to_curve(s.curve, s.samples), w.bench().fit_tolerance_mm + 1e-6);
  EXPECT_TRUE(w.errors.empty());
  // The document's stroke is drawn (game/view), with the workbench's width.
  bool drawn = false;
  w.registry.view<const document::Stroke, const render::LineDrawable>().each(
      [&](const document::Stroke&, const render::LineDrawable& l) {
        drawn = l.points_mm.size() > 10 && l.width_mm == 2.0f;
      });
  EXPECT_TRUE(drawn);
}

TEST(LineSketch, FastSparseStrokesAreShownSmooth) {
  World w;
  // 12 samples over 300 mm: 27 mm apart.
  for (int i = 0; i <= 11; ++i) w.pen(i / 120.0, wave(i / 11.0), true);
  std::size_t shown = 0;
  w.registry.view<const line_sketch::LiveStroke>().each(
      [&](const line_sketch::LiveStroke& l) { shown = l.shown_mm.size(); });
  EXPECT_GT(shown, 40u);  // the B-spline, tessellated, not the 12 corners
}

// Issue 19, item 12: a frame's work must not grow with the stroke being drawn.
// Counted, not timed: the spans tessellated and the points re-made per frame
// stay within the fitter's window, the finished parts' drawables are made
// once, and together they are the fitted curve.
TEST(LineSketch, ALongStrokeCostsTheSameEveryFrameAndShowsTheFittedCurve) {
  World w;
  auto at = [](int i) {
    const double a = 0.015 * i;  // 1.5 mm a sample: 4.5 m in all, 375 knot spans
    return glm::dvec3(100.0 + 10.0 * std::sin(7.0 * a), 100.0 * std::cos(a), 100.0 * std::sin(a));
  };
  constexpr int kSamples = 3000;
  geom::StrokeFitter reference;  // fed what the tool's fitter is fed
  std::size_t most_spans = 0, most_shown = 0;
  for (int i = 0; i < kSamples; ++i) {
    w.pen(i / 120.0, at(i), true);
    reference.add_sample(at(i));
    w.registry.view<const line_sketch::LiveStroke>().each([&](const line_sketch::LiveStroke& l) {
      most_spans = std::max(most_spans, l.spans_tessellated);
      most_shown = std::max(most_shown, l.shown_mm.size());
    });
  }
  const geom::StrokeFitterOptions fitter;
  EXPECT_LE(most_spans, static_cast<std::size_t>(fitter.window_spans + fitter.degree + 2));
  EXPECT_LT(most_shown, line_sketch::kPartPoints + 200);
  // The parts, in the order they were made, then the changing end: the fitted curve's tessellation.
  std::vector<glm::vec3> drawn;
  std::size_t parts = 0;
  w.registry.view<const line_sketch::LiveStrokePart, const render::LineDrawable>().each(
      [&](const line_sketch::LiveStrokePart& part, const render::LineDrawable& d) {
        EXPECT_EQ(d.revision, 1u) << "part " << parts << ": its drawable was made more than once";
        EXPECT_EQ(d.points_mm, part.points_mm) << "part " << parts;
        drawn.insert(drawn.end(), part.points_mm.begin() + (parts > 0 ? 1 : 0), part.points_mm.end());
        ++parts;
      });
  EXPECT_GE(parts, 4u);
  w.registry.view<const line_sketch::LiveStroke>().each([&](const line_sketch::LiveStroke& l) {
    drawn.insert(drawn.end(), l.shown_mm.begin() + (parts > 0 ? 1 : 0), l.shown_mm.end());
  });
  const std::vector<geom::Vec3> full = geom::tessellate(reference.curve(), {.chord = 0.2}).points;
  ASSERT_EQ(drawn.size(), full.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < full.size(); ++k) worst = std::max(worst, glm::distance(glm::dvec3(drawn[k]), full[k]));
  EXPECT_LT(worst, 1e-3) << "mm between the preview and the fitted curve's tessellation";
  // On release: one stroke of every sample, fitted once; the preview's entities are gone.
  w.pen(kSamples / 120.0, at(kSamples - 1), false);
  ASSERT_EQ(w.strokes().size(), 1u);
  EXPECT_EQ(w.strokes()[0]->samples.size(), static_cast<std::size_t>(kSamples));
  EXPECT_LE(max_distance_to_curve(w.strokes()[0]->curve, w.strokes()[0]->samples), w.bench().fit_tolerance_mm + 1e-6);
  EXPECT_EQ(w.count<line_sketch::LiveStroke>() + w.count<line_sketch::LiveStrokePart>(), 0u);
  EXPECT_TRUE(w.errors.empty());
}

TEST(LineSketch, UndoAndRedoTheStroke) {
  World w;
  w.drag(0.0, 40, wave);
  ASSERT_EQ(w.strokes().size(), 1u);
  ASSERT_TRUE(w.session.undo().ok());
  EXPECT_TRUE(w.strokes().empty());
  EXPECT_EQ(w.visible_lines(), 0u);
  ASSERT_TRUE(w.session.redo().ok());
  EXPECT_EQ(w.strokes().size(), 1u);
  EXPECT_EQ(w.visible_lines(), 1u);
}

TEST(LineSketch, MirrorDrawsTheTwinInTheSameUndoStep) {
  World w;
  w.bench().mirror = true;
  w.drag(0.0, 40, [](double u) { return glm::dvec3(50.0, 40.0 + 100.0 * u, 30.0 * u); });
  const auto strokes = w.strokes();
  ASSERT_EQ(strokes.size(), 2u);
  const glm::dvec3 a = strokes[0]->samples[10].position, b = strokes[1]->samples[10].position;
  // Mirrored about the car's centre plane X = d (the package's near side minus its half width).
  const double d = workbench::CarPackage{}.centre_plane().w;
  EXPECT_NEAR(a.x, 2.0 * d - b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
  EXPECT_NEAR(a.z, b.z, 1e-9);
  ASSERT_TRUE(w.session.undo().ok());
  EXPECT_TRUE(w.strokes().empty());
}

TEST(LineSketch, OnlyInRoughSketchWithTheLineTool) {
  World w;
  w.bench().tool = "eraser";
  w.drag(0.0, 20, wave);
  w.bench().tool = "line";
  w.bench().mode = Mode::CleanUp;
  w.drag(1.0, 20, wave);
  EXPECT_TRUE(w.strokes().empty());
}

TEST(Eraser, RubbingTheMiddleSplitsTheStrokeAndUndoRestoresIt) {
  World w;
  // A straight stroke, a sample every 2 mm from y = -100 to 100.
  double t = w.drag(0.0, 100, [](double u) { return glm::dvec3(50.0, -100.0 + 200.0 * u, 0.0); });
  ASSERT_EQ(w.strokes().size(), 1u);
  w.bench().tool = "eraser";
  w.bench().eraser_radius_mm = 8.0;
  // Rub across y = -5 .. 5 at the stroke.
  for (int i = 0; i <= 10; ++i) w.pen(t + i / 120.0, {50.0, -5.0 + i, 1.0}, true);
  w.pen(t + 11 / 120.0, {50.0, 5.0, 30.0}, false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const auto pieces = w.strokes();
  ASSERT_EQ(pieces.size(), 2u);
  for (const document::Stroke* s : pieces)
    for (const auto& sample : s->samples)
      EXPECT_GT(std::abs(sample.position.y), 12.0 - 1e-6);  // 5 mm + 8 mm radius, less a sample
  // One rub, one undo step.
  ASSERT_TRUE(w.session.undo().ok());
  ASSERT_EQ(w.strokes().size(), 1u);
  EXPECT_EQ(w.strokes()[0]->samples.size(), 101u);
}

TEST(Eraser, RubbingOneSideOfAMirroredStrokeSplitsBothSidesInOneStep) {
  World w;
  w.bench().mirror = true;
  double t = w.drag(0.0, 100, [](double u) { return glm::dvec3(50.0, -100.0 + 200.0 * u, 0.0); });
  ASSERT_EQ(w.strokes().size(), 2u);
  w.bench().mirror = false;  // the twins stay linked without it
  w.bench().tool = "eraser";
  for (int i = 0; i <= 10; ++i) w.pen(t + i / 120.0, {50.0, -5.0 + i, 1.0}, true);
  w.pen(t + 11 / 120.0, {50.0, 5.0, 30.0}, false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  // Two pieces on each side, each linked to its mirror image.
  ASSERT_EQ(w.strokes().size(), 4u);
  std::size_t linked = 0;
  w.registry.view<const document::Stroke, const document::MirrorTwin>().each(
      [&](const document::Stroke&, const document::MirrorTwin&) { ++linked; });
  EXPECT_EQ(linked, 4u);
  ASSERT_TRUE(w.session.undo().ok());
  EXPECT_EQ(w.strokes().size(), 2u);
}

TEST(Eraser, RubbingAnEndShortensTheStroke) {
  World w;
  double t = w.drag(0.0, 50, [](double u) { return glm::dvec3(50.0, 100.0 * u, 0.0); });
  w.bench().tool = "eraser";
  w.pen(t, {50.0, 100.0, 0.0}, true);
  w.pen(t + 1 / 120.0, {50.0, 100.0, 0.0}, false);
  ASSERT_EQ(w.strokes().size(), 1u);
  EXPECT_LT(w.strokes()[0]->samples.size(), 51u);
  EXPECT_GT(w.strokes()[0]->samples.size(), 40u);
}

TEST(Eraser, CannotSlipBetweenTheSamplesOfASparseStroke) {
  World w;
  // Samples 30 mm apart: the tip halfway between two of them is 15 mm from each, but on the line.
  double t = w.drag(0.0, 6, [](double u) { return glm::dvec3(50.0, 180.0 * u, 0.0); });
  w.bench().tool = "eraser";
  w.pen(t, {50.0, 75.0, 0.0}, true);
  w.pen(t + 1 / 120.0, {50.0, 75.0, 0.0}, false);
  ASSERT_EQ(w.strokes().size(), 2u);  // split where it was rubbed
}

TEST(Eraser, ShowsItsCursorOnlyWhenChosen) {
  World w;
  w.pen(0.0, {0, 0, 0}, false);
  w.pen(0.01, {0, 0, 0}, false);
  bool visible = true;
  w.registry.view<const eraser::EraserCursor, const render::PointsDrawable>().each(
      [&](const eraser::EraserCursor&, const render::PointsDrawable& d) { visible = d.visible; });
  EXPECT_FALSE(visible);
  w.bench().tool = "eraser";
  w.pen(0.02, {0, 0, 0}, false);
  w.pen(0.03, {0, 0, 0}, false);
  w.registry.view<const eraser::EraserCursor, const render::PointsDrawable>().each(
      [&](const eraser::EraserCursor&, const render::PointsDrawable& d) { visible = d.visible; });
  EXPECT_TRUE(visible);
}

TEST(RibbonSketch, WidthFollowsSpeedAndDirectionFollowsThePen) {
  World w;
  w.bench().tool = "ribbon";
  // Up along Z: slowly (1 mm per frame, 120 mm/s) for 40 frames, then fast (6 mm per frame, 720 mm/s).
  double z = 0.0, t = 0.0;
  for (int i = 0; i < 80; ++i) {
    z += i < 40 ? 1.0 : 6.0;
    w.pen(t, {50.0, 0.0, z}, true);
    t += 1.0 / 120;
  }
  w.pen(t, {50.0, 0.0, z}, false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  std::vector<const document::Ribbon*> ribbons;
  w.registry.view<const document::Ribbon>().each([&](const document::Ribbon& r) { ribbons.push_back(&r); });
  ASSERT_EQ(ribbons.size(), 1u);
  const document::Ribbon& r = *ribbons[0];
  const std::size_t n = r.samples.size();
  ASSERT_EQ(r.widths_mm.size(), n);
  ASSERT_EQ(r.cage.size(), 2 * n);
  const auto& b = w.bench();
  EXPECT_NEAR(r.widths_mm[35], ribbon_sketch::ribbon_width(b, 120.0), 1.0);  // settled at the slow speed
  // The width follows a change of pace within about a third of a second (two cascaded lags).
  EXPECT_NEAR(r.widths_mm[n - 2], ribbon_sketch::ribbon_width(b, 720.0), 3.0);
  // Across = the pen's +Y (identity orientation), the cage rows a width apart.
  for (std::size_t i = 0; i < n; i += 10) {
    const glm::dvec3 d = r.cage[n + i] - r.cage[i];
    EXPECT_NEAR(d.y, r.widths_mm[i], 1e-6);
    EXPECT_NEAR(d.x, 0.0, 1e-6);
  }
  // Drawn as a surface (the cage's limit surface).
  std::size_t meshes = 0;
  w.registry.view<const document::Ribbon, const render::MeshDrawable>().each(
      [&](const document::Ribbon&, const render::MeshDrawable& m) { meshes += m.indices.empty() ? 0 : 1; });
  EXPECT_EQ(meshes, 1u);
  ASSERT_TRUE(w.session.undo().ok());
  std::size_t left = 0;
  w.registry.view<const document::Ribbon>().each([&](const document::Ribbon&) { ++left; });
  EXPECT_EQ(left, 0u);
}

// Issue 19, item 12, for ribbons: each frame evaluates a bounded number of the
// limit surface's faces; the finished parts' drawables are made once; parts
// and live end together are the limit surface of the cage that is stored.
TEST(RibbonSketch, ALongRibbonCostsTheSameEveryFrameAndIsTheStoredSurface) {
  World w;
  w.bench().tool = "ribbon";
  auto at = [](int i) {
    const double a = 0.015 * i;
    return glm::dvec3(100.0 + 10.0 * std::sin(7.0 * a), 100.0 * std::cos(a), 100.0 * std::sin(a));
  };
  constexpr int kSamples = 1500;
  constexpr std::size_t kPerFace =
      std::size_t(ribbon_sketch::kRibbonSegments + 1) * (ribbon_sketch::kRibbonSegments + 1);
  std::size_t most_faces = 0, most_shown = 0;
  for (int i = 0; i < kSamples; ++i) {
    w.pen(i / 120.0, at(i), true);
    w.registry.view<const ribbon_sketch::LiveRibbon>().each([&](const ribbon_sketch::LiveRibbon& r) {
      most_faces = std::max(most_faces, r.faces_evaluated);
      most_shown = std::max(most_shown, r.positions_mm.size() / kPerFace);
    });
  }
  EXPECT_LE(most_faces, static_cast<std::size_t>(ribbon_sketch::kRibbonTailFaces + 1));
  EXPECT_LE(most_shown, ribbon_sketch::kRibbonPartFaces + ribbon_sketch::kRibbonTailFaces + 1);
  std::vector<glm::vec3> drawn;
  std::size_t parts = 0;
  w.registry.view<const ribbon_sketch::LiveRibbonPart, const render::MeshDrawable>().each(
      [&](const ribbon_sketch::LiveRibbonPart& part, const render::MeshDrawable& m) {
        EXPECT_EQ(m.revision, 1u) << "part " << parts << ": its drawable was made more than once";
        EXPECT_EQ(m.positions_mm, part.positions_mm) << "part " << parts;
        drawn.insert(drawn.end(), part.positions_mm.begin(), part.positions_mm.end());
        ++parts;
      });
  EXPECT_GE(parts, 10u);
  w.registry.view<const ribbon_sketch::LiveRibbon>().each([&](const ribbon_sketch::LiveRibbon& r) {
    drawn.insert(drawn.end(), r.positions_mm.begin(), r.positions_mm.end());
  });
  w.pen(kSamples / 120.0, at(kSamples - 1), false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  const auto ribbons = w.all<document::Ribbon>();
  ASSERT_EQ(ribbons.size(), 1u);
  const int columns = static_cast<int>(ribbons[0]->cage.size() / 2);
  EXPECT_EQ(columns, kSamples);
  auto whole = geom::SubdivisionSurface::create(geom::grid_cage(2, columns, ribbons[0]->cage));
  ASSERT_TRUE(whole) << whole.error().message;
  const geom::SurfaceMesh mesh = whole->tessellate(ribbon_sketch::kRibbonSegments);
  ASSERT_EQ(drawn.size(), mesh.positions.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < drawn.size(); ++k)
    worst = std::max(worst, glm::distance(glm::dvec3(drawn[k]), mesh.positions[k]));
  EXPECT_LT(worst, 1e-3) << "mm between the preview and the stored ribbon's limit surface";
  EXPECT_EQ(w.count<ribbon_sketch::LiveRibbon>() + w.count<ribbon_sketch::LiveRibbonPart>(), 0u);
}

TEST(RibbonSketch, TurningThePenTurnsTheRibbon) {
  World w;
  w.bench().tool = "ribbon";
  auto& pen = w.resources.get<input::PenState>();
  pen.orientation = glm::angleAxis(1.5707963267948966, glm::dvec3(0, 0, 1));  // +Y turns to -X
  double t = 0.0;
  for (int i = 0; i < 30; ++i, t += 1.0 / 120) w.pen(t, {50.0, 0.0, 2.0 * i}, true);
  w.pen(t, {50.0, 0.0, 60.0}, false);
  std::vector<const document::Ribbon*> ribbons;
  w.registry.view<const document::Ribbon>().each([&](const document::Ribbon& r) { ribbons.push_back(&r); });
  ASSERT_EQ(ribbons.size(), 1u);
  const std::size_t n = ribbons[0]->samples.size();
  const glm::dvec3 d = ribbons[0]->cage[n + 5] - ribbons[0]->cage[5];
  EXPECT_NEAR(std::abs(d.x), ribbons[0]->widths_mm[5], 1e-6);
  EXPECT_NEAR(d.y, 0.0, 1e-6);
}

TEST(Eraser, RubsOutThePartOfARibbonItTouches) {
  World w;
  w.bench().tool = "ribbon";
  double t = 0.0;
  for (int i = 0; i <= 60; ++i, t += 1.0 / 120) w.pen(t, {50.0, 0.0, 2.0 * i}, true);
  w.pen(t, {50.0, 0.0, 120.0}, false);
  w.bench().tool = "eraser";
  w.pen(t + 0.01, {50.0, 0.0, 60.0}, true);
  w.pen(t + 0.02, {50.0, 0.0, 60.0}, false);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
  std::vector<const document::Ribbon*> pieces;
  w.registry.view<const document::Ribbon>().each([&](const document::Ribbon& r) { pieces.push_back(&r); });
  ASSERT_EQ(pieces.size(), 2u);
  for (const document::Ribbon* r : pieces) {
    EXPECT_EQ(r->cage.size(), 2 * r->samples.size());
    for (const auto& s : r->samples) EXPECT_GT(std::abs(s.position.z - 60.0), 8.0 - 1e-9);
  }
}

TEST(Workspace, TheThreeDMouseScalesTheWorkspaceAndDrawingStaysInDocumentCoordinates) {
  World w;
  auto& nav = w.resources.get<input::NavInput>().state;
  nav.connected = true;
  // Push the cap down for 1 s at full deflection, then let go: eased in (0.2 s)
  // and out (0.08 s), the scale falls to e^-0.7 x (0.88 s) (about 1/2).
  nav.translation = {0, 0, 1};
  double t = 0.0;
  for (int i = 0; i < 120; ++i, t += 1.0 / 120) w.pen(t, {0, 0, 0}, false);
  nav.translation = {0, 0, 0};
  for (int i = 0; i < 240; ++i, t += 1.0 / 120) w.pen(t, {0, 0, 0}, false);
  const auto& ws = w.resources.get<workbench::Workspace>();
  EXPECT_NEAR(ws.scale, std::exp(-0.7 * 0.88), 0.02);
  EXPECT_EQ(w.session.document().settings().workspace, ws.to_screen);  // recorded in the document
  // A stroke drawn now is stored in document coordinates and shown where the pen was.
  const double scale = ws.scale;
  t = w.drag(t + 0.01, 30, [](double u) { return glm::dvec3(150.0, 100.0 * u, 20.0); });
  ASSERT_EQ(w.strokes().size(), 1u);
  const glm::dvec3 stored = w.strokes()[0]->samples.back().position;
  const glm::dvec3 pivot = w.resources.get<workspace::NavigationSettings>().pivot_mm;
  EXPECT_NEAR(glm::distance(stored, pivot + (glm::dvec3(150.0, 100.0, 20.0) - pivot) / scale), 0.0, 1e-6);
  bool shown_at_pen = false;
  w.registry.view<const document::Stroke, const render::LineDrawable>().each(
      [&](const document::Stroke&, const render::LineDrawable& l) {
        shown_at_pen = glm::distance(glm::dvec3(l.points_mm.back()), glm::dvec3(150.0, 100.0, 20.0)) < 0.5;
      });
  EXPECT_TRUE(shown_at_pen);
  // Undo (the 3D mouse's first button) takes the stroke back, then the whole scaling movement.
  nav.buttons = 1u;
  w.pen(t, {0, 0, 0}, false);
  nav.buttons = 0u;
  w.pen(t + 0.01, {0, 0, 0}, false);
  EXPECT_TRUE(w.strokes().empty());
  nav.buttons = 1u;
  w.pen(t + 0.02, {0, 0, 0}, false);
  nav.buttons = 0u;
  w.pen(t + 0.03, {0, 0, 0}, false);
  EXPECT_NEAR(w.resources.get<workbench::Workspace>().scale, 1.0, 1e-12);
  // Redo (the second button) brings the scaling back.
  nav.buttons = 2u;
  w.pen(t + 0.04, {0, 0, 0}, false);
  EXPECT_NEAR(w.resources.get<workbench::Workspace>().scale, scale, 1e-9);
}

// Issue 15, item 4: the keys (0.6 deflection) held for a third of a second
// turn the model by a bounded, eased angle (it was about 90 degrees), about the
// model's centre, which stays where it is on the screen.
// Issue 15, item 5: drawing on a hidden or locked layer draws nothing (no
// invisible objects, no work refused only at release) and says why on the HUD.
TEST(LineSketch, ALockedOrHiddenLayerRefusesThePressAndSaysWhy) {
  World w;
  auto layer = w.session.editor().execute("layer.create", {{"name", "Wheels"}, {"activate", true}});
  ASSERT_TRUE(layer) << layer.error().message;
  const document::ObjectId id = w.session.document().settings().active_layer;
  ASSERT_TRUE(w.session.editor().execute("layer.set_locked", {{"layer", id}, {"locked", true}}));
  w.session.apply(w.resources);  // the LayerState mirror
  for (const char* tool : {"line", "ribbon"}) {
    w.bench().tool = tool;
    w.notices.clear();
    double t = w.drag(w.t, 30, [](double u) { return glm::dvec3(150.0, 100.0 * u, 20.0); });
    EXPECT_TRUE(w.strokes().empty());
    EXPECT_EQ(w.count<document::Ribbon>(), 0u);
    ASSERT_EQ(w.notices.size(), 1u);  // once per press, not every frame
    EXPECT_EQ(w.notices[0], "layer 'Wheels' is locked: unlock it to draw");
    EXPECT_EQ(w.visible_lines(), 0u);  // no preview either
    w.t = t;
  }
  w.bench().tool = "line";
  ASSERT_TRUE(w.session.editor().execute("layer.set_locked", {{"layer", id}, {"locked", false}}));
  ASSERT_TRUE(w.session.editor().execute("layer.set_visible", {{"layer", id}, {"visible", false}}));
  w.session.apply(w.resources);
  w.notices.clear();
  double t = w.drag(w.t, 30, [](double u) { return glm::dvec3(150.0, 100.0 * u, 20.0); });
  EXPECT_TRUE(w.strokes().empty());
  ASSERT_EQ(w.notices.size(), 1u);
  EXPECT_EQ(w.notices[0], "layer 'Wheels' is hidden: show it to draw");
  // Shown again: the next press draws.
  ASSERT_TRUE(w.session.editor().execute("layer.set_visible", {{"layer", id}, {"visible", true}}));
  w.session.apply(w.resources);
  w.drag(t, 30, [](double u) { return glm::dvec3(150.0, 100.0 * u, 20.0); });
  EXPECT_EQ(w.strokes().size(), 1u);
}

TEST(Workspace, TurnsAreBoundedEasedAndAboutTheModel) {
  World w;
  // A stroke far from the pen's working space (whose middle was the pivot).
  double t = w.drag(0.0, 30, [](double u) { return glm::dvec3(100.0, 500.0 + 200.0 * u, 300.0); });
  ASSERT_EQ(w.strokes().size(), 1u);
  const auto& ws = w.resources.get<workbench::Workspace>();
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const auto& p : w.strokes()[0]->curve.points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::dvec3 centre_doc = 0.5 * (lo + hi);
  const glm::dvec3 centre_before = ws.screen_point(centre_doc);
  auto& nav = w.resources.get<input::NavInput>().state;
  nav.rotation = {0.0, 0.6, 0.0};  // Shift+Right, for a third of a second (the world runs at 120 Hz)
  for (int i = 0; i < 40; ++i, t += 1.0 / 120) w.pen(t, {0, 0, 0}, false);
  nav.rotation = {0.0, 0.0, 0.0};
  for (int i = 0; i < 120; ++i, t += 1.0 / 120) w.pen(t, {0, 0, 0}, false);
  const glm::dvec3 x = glm::dvec3(ws.to_screen * glm::dvec4(1, 0, 0, 0));
  const double turned = glm::degrees(std::acos(std::clamp(x.x / glm::length(x), -1.0, 1.0)));
  EXPECT_GT(turned, 8.0);  // it did turn: 0.6 x 75 deg/s for 1/3 s, eased in and out, is about 10.6 degrees
  EXPECT_LT(turned, 13.0);
  EXPECT_LT(glm::distance(ws.screen_point(centre_doc), centre_before), 1e-6);  // the model stays put
  // The turn is one undo step, and a tap (one frame) only nudges.
  ASSERT_TRUE(w.session.undo());
  w.session.apply(w.resources);
  EXPECT_NEAR(w.resources.get<workbench::Workspace>().to_screen[0][0], 1.0, 1e-12);
  nav.rotation = {0.0, 1.0, 0.0};
  w.pen(t, {0, 0, 0}, false);
  t += 1.0 / 120;
  nav.rotation = {0.0, 0.0, 0.0};
  for (int i = 0; i < 120; ++i, t += 1.0 / 120) w.pen(t, {0, 0, 0}, false);
  const glm::dvec3 x2 = glm::dvec3(w.resources.get<workbench::Workspace>().to_screen * glm::dvec4(1, 0, 0, 0));
  EXPECT_LT(glm::degrees(std::acos(std::clamp(x2.x / glm::length(x2), -1.0, 1.0))), 1.5);
}

TEST(Workspace, TheThreeDMouseButtonsAskForFrameAllAndResetView) {
  World w;
  auto& nav = w.resources.get<input::NavInput>().state;
  auto& view = w.resources.get<workspace::ViewCommands>();
  nav.buttons = 1u << 2;
  w.pen(0.0, {0, 0, 0}, false);
  EXPECT_EQ(view.request, workbench::Workbench::ViewRequest::FrameAll);
  view.request = workbench::Workbench::ViewRequest::None;
  w.pen(0.01, {0, 0, 0}, false);  // held: asked once
  EXPECT_EQ(view.request, workbench::Workbench::ViewRequest::None);
  nav.buttons = 1u << 3;
  w.pen(0.02, {0, 0, 0}, false);
  EXPECT_EQ(view.request, workbench::Workbench::ViewRequest::ResetView);
}

TEST(LineSketch, FromAReplayedTraceThroughInputAndRegistration) {
  // A screen-frame trace at 120 Hz: press, a 0.5 s wave, release.
  std::ostringstream text;
  input::TraceWriter writer(text, /*screen_frame=*/true);
  for (int i = 0; i <= 80; ++i) {
    const double t = i / 120.0;
    input::TraceSample head{t, input::TraceSensor::Head, {700.0, 0.0, 0.0}, {1, 0, 0, 0}, 0};
    writer.write(head);
    const bool down = i >= 5 && i <= 65;
    input::TraceSample pen{t,
                           input::TraceSensor::Pen,
                           wave(std::clamp((i - 5) / 60.0, 0.0, 1.0)),
                           {1, 0, 0, 0},
                           down ? std::uint32_t(input::kPenPrimary) : 0u};
    writer.write(pen);
  }
  writer.flush();
  auto trace = input::parse_trace(text.str(), "test trace");
  ASSERT_TRUE(trace.ok()) << trace.error().message;
  World w(input::make_replay_source(*trace, /*as_fast_as_possible=*/false));
  for (int i = 0; i <= 80; ++i) w.run(i / 120.0);
  ASSERT_EQ(w.strokes().size(), 1u);
  const document::Stroke& s = *w.strokes()[0];
  EXPECT_GE(s.samples.size(), 55u);
  // The 1€-smoothed pen lags a little behind the raw wave; the stroke follows the wave within a few mm.
  double worst = 0.0;
  for (int k = 0; k <= 20; ++k) {
    const glm::dvec3 target = wave(0.1 + 0.8 * k / 20.0);
    worst = std::max(worst, glm::distance(geom::closest_point(s.curve, target).point, target));
  }
  EXPECT_LT(worst, 5.0);
}

TEST(RibbonWidthFilter, ASteadyHandWithTrackerNoiseGivesACleanEdge) {
  // 300 mm/s with +-0.4 mm of tracker noise at 120 Hz: sample-to-sample speeds
  // swing by about +-100 mm/s, which the speed window and the lags smooth out.
  workbench::Workbench bench;
  ribbon_sketch::RibbonWidthFilter filter;
  filter.reset(bench.ribbon_min_width_mm);
  std::vector<double> widths;
  std::uint32_t seed = 12345;
  auto noise = [&] {
    seed = seed * 1664525u + 1013904223u;
    return (static_cast<double>(seed >> 8) / double(1u << 24) - 0.5) * 0.8;
  };
  for (int i = 0; i < 240; ++i) {
    const double t = i / 120.0;
    widths.push_back(filter.update(bench, t, {noise(), 300.0 * t + noise(), noise()}));
  }
  const double target = ribbon_sketch::ribbon_width(bench, 300.0);
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 60; i < widths.size(); ++i) {  // after the first half second
    lo = std::min(lo, widths[i]);
    hi = std::max(hi, widths[i]);
  }
  EXPECT_NEAR(0.5 * (lo + hi), target, 1.5);
  EXPECT_LT(hi - lo, 1.5) << "the edge wobbles";
  // And it starts at the minimum width, without a jump.
  EXPECT_NEAR(widths[0], bench.ribbon_min_width_mm, 1e-9);
  for (std::size_t i = 1; i < 20; ++i) EXPECT_LT(std::abs(widths[i] - widths[i - 1]), 3.0) << i;
}

}  // namespace
}  // namespace spatial::tools

namespace spatial::tools {
namespace {

// One rule for widths (workbench::style_params): WIDTH is what a line looks
// like when drawn, stored in document mm (width / scale), drawn at stored x
// scale. Lines and Clean Up curves at 1:1, 1:2 and 1:10.
TEST(Widths, AreWhatTheDesignerChoseAtEveryWorkspaceScale) {
  for (double scale : {1.0, 0.5, 0.1}) {
    World w;
    w.pen({0, 0, 0}, false);
    nlohmann::json m = nlohmann::json::array();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m.push_back(c == r ? (c == 3 ? 1.0 : scale) : 0.0);
    w.resources.get<workbench::CommandQueue>().push("workspace.set", {{"matrix", m}});
    w.pen({0, 0, 0}, false);
    ASSERT_NEAR(w.resources.get<workbench::Workspace>().scale, scale, 1e-12);
    w.bench().width_mm = 2.0;
    for (int i = 0; i <= 40; ++i) w.pen(wave(i / 40.0), true);
    w.pen(wave(1.0), false);
    ASSERT_EQ(w.strokes().size(), 1u) << scale;
    // Stored on the model in document mm; drawn as chosen.
    double stored = 0.0;
    float drawn = 0.0f;
    w.registry.view<const document::Stroke, const document::Style>().each(
        [&](ecs::Entity e, const document::Stroke&, const document::Style& s) {
          stored = s.width_mm;
          drawn = w.registry.get<render::LineDrawable>(e).width_mm;
        });
    EXPECT_NEAR(stored, 2.0 / scale, 1e-9) << scale;
    EXPECT_NEAR(drawn, 2.0f, 1e-4f) << scale;
    // Zoomed back to 1:1 the line keeps its thickness on the model: 2 / scale mm on the screen.
    nlohmann::json one = nlohmann::json::array();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) one.push_back(c == r ? 1.0 : 0.0);
    w.resources.get<workbench::CommandQueue>().push("workspace.set", {{"matrix", one}});
    w.pen({0, 0, 0}, false);
    w.registry.view<const document::Stroke, const render::LineDrawable>().each(
        [&](const document::Stroke&, const render::LineDrawable& l) { drawn = l.width_mm; });
    EXPECT_NEAR(drawn, 2.0f / float(scale), 1e-3f) << scale;
  }
}

// The same rule through the wall's path: a recorded pen trace replayed
// through input and registration at 1:1, 1:2 and 1:10.
TEST(Widths, AreWhatTheDesignerChoseThroughAReplayedTraceAtEveryScale) {
  std::ostringstream text;
  input::TraceWriter writer(text, /*screen_frame=*/true);
  for (int i = 0; i <= 80; ++i) {
    const double t = i / 120.0;
    writer.write({t, input::TraceSensor::Head, {700.0, 0.0, 0.0}, {1, 0, 0, 0}, 0});
    const bool down = i >= 5 && i <= 65;
    writer.write({t,
                  input::TraceSensor::Pen,
                  wave(std::clamp((i - 5) / 60.0, 0.0, 1.0)),
                  {1, 0, 0, 0},
                  down ? std::uint32_t(input::kPenPrimary) : 0u});
  }
  writer.flush();
  auto trace = input::parse_trace(text.str(), "test trace");
  ASSERT_TRUE(trace.ok()) << trace.error().message;
  for (double scale : {1.0, 0.5, 0.1}) {
    World w(input::make_replay_source(*trace, /*as_fast_as_possible=*/false));
    nlohmann::json m = nlohmann::json::array();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m.push_back(c == r ? (c == 3 ? 1.0 : scale) : 0.0);
    ASSERT_TRUE(w.session.editor().execute("workspace.set", {{"matrix", m}}));
    w.bench().width_mm = 2.0;
    for (int i = 0; i <= 80; ++i) w.run(i / 120.0);
    ASSERT_EQ(w.strokes().size(), 1u) << scale;
    w.registry.view<const document::Stroke, const document::Style>().each(
        [&](ecs::Entity e, const document::Stroke&, const document::Style& st) {
          EXPECT_NEAR(st.width_mm, 2.0 / scale, 1e-9) << scale;
          EXPECT_NEAR(w.registry.get<render::LineDrawable>(e).width_mm, 2.0f, 1e-4f) << scale;
        });
  }
}

}  // namespace
}  // namespace spatial::tools
