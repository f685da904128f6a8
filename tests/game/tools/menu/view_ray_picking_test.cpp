// Picking what you see at the desktop (Workbench::Picking::ViewRay): objects
// along the ray from the eye through the pen tip within a few pixels, at any
// pen depth, the nearest along the ray first; menu icons the ray passes
// through; and at the wall (Proximity) the 3D distance as before.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"
#include "game/workbench/click.h"
#include "game/workbench/menu.h"
#include "game/workbench/picking.h"
#include "game/workbench/workbench.h"
#include "tests/game/tools/tool_world.h"

namespace spatial::workbench {
namespace {

using Mode = Workbench::Picking::Mode;

// The ToolWorld's eyes: the cyclopean eye at (700, 0, 0), 700 mm from the screen.
input::EyePoints eyes() {
  input::EyePoints e;
  e.left_mm = {700, -32, 0};
  e.right_mm = {700, 32, 0};
  e.tracked = true;
  return e;
}
const glm::dvec3 kEye(700, 0, 0);
constexpr double kPixels = 5.0, kMmPerPixel = 0.5;

// Where the ray from the eye through `through` is at depth X = x (mm in front of the screen).
glm::dvec3 on_ray_at(const glm::dvec3& through, double x) {
  return kEye + (through - kEye) * ((kEye.x - x) / (kEye.x - through.x));
}

// `pixels` screen pixels to the side (+Y) of `p`, as seen from the eye.
glm::dvec3 pixels_aside(const glm::dvec3& p, double pixels) {
  const double mm_at_p = pixels * kMmPerPixel * (kEye.x - p.x) / kEye.x;  // a screen pixel seen at p's depth
  return p + glm::dvec3(0.0, mm_at_p, 0.0);
}

document::Curve curve_at(double x, double z = 0.0) {  // straight along Y at depth X = x, |Y| <= 100
  document::Curve c;
  c.passage = {{x, -100, z}, {x, -30, z}, {x, 40, z}, {x, 100, z}};
  c.curve = geom::make_clamped_curve(3, c.passage);
  return c;
}

PickRay ray_through_tip(const glm::dvec3& tip) {
  return ray_through(cyclopean_eye(eyes()), tip, view_ray_tolerance(eyes(), kPixels, kMmPerPixel));
}

// A view of (shape, DocObject) for pick_along_ray / pick_object.
template <class Shape>
struct Shapes {
  std::vector<std::pair<Shape, document::DocObject>> items;
  template <class F>
  void each(F f) const {
    for (const auto& [s, o] : items) f(s, o);
  }
};
template <class Shape>
Shapes<Shape> one(Shape s, document::ObjectId id) {
  Shapes<Shape> v;
  document::DocObject o;
  o.id = id;
  v.items.push_back({std::move(s), o});
  return v;
}

TEST(ViewRay, ToleranceIsAFewPixelsSeenFromTheEye) {
  EXPECT_DOUBLE_EQ(view_ray_tolerance(eyes(), 5.0, 0.5), 2.5 / 700.0);
  const PickRay ray = ray_through(kEye, {0, 0, 0}, 0.01);
  EXPECT_NEAR(glm::distance(ray.direction, glm::dvec3(-1, 0, 0)), 0.0, 1e-12);
  const RayHit h = ray_hit(glm::dvec3(200, 10, 0), ray);  // 500 mm along, 10 mm off
  EXPECT_NEAR(h.depth, 500.0, 1e-9);
  EXPECT_NEAR(h.angle, 10.0 / 500.0, 1e-12);
  EXPECT_FALSE(ray_hit(glm::dvec3(800, 0, 0), ray).within(ray));  // behind the eye
  // A segment crossing the ray: angle 0 where it crosses, at that depth.
  const RayHit s = ray_hit(glm::dvec3(300, -50, 0), glm::dvec3(300, 50, 0), ray);
  EXPECT_NEAR(s.angle, 0.0, 1e-12);
  EXPECT_NEAR(s.depth, 400.0, 1e-9);
  // A slanted segment: the point of it seen nearest the ray, found exactly (against a fine sampling).
  const glm::dvec3 a(100, -60, 20), b(500, 60, 20);
  const RayHit t = ray_hit(a, b, ray);
  RayHit sampled{1e9, 0.0};
  for (int i = 0; i <= 100000; ++i) {
    const RayHit h = ray_hit(glm::mix(a, b, i / 100000.0), ray);
    if (h.angle < sampled.angle) sampled = h;
  }
  EXPECT_NEAR(t.angle, sampled.angle, 1e-9);
  EXPECT_NEAR(t.depth, sampled.depth, 0.01);
  EXPECT_GT(t.depth, 200.0);  // inside the segment, not at an end
  EXPECT_LT(t.depth, 600.0);
}

TEST(ViewRay, TheRayInDocumentCoordinatesKeepsItsAngle) {
  // A workspace at 1:2 moved 40 mm: document = 2 x (screen - (0, 40, 0)).
  glm::dmat4 to_document(2.0);
  to_document[3] = glm::dvec4(0.0, -80.0, 0.0, 1.0);
  const glm::dvec3 tip(100, 60, 30);
  const PickRay screen = view_ray(eyes(), tip, kPixels, kMmPerPixel);
  const PickRay doc = view_ray(eyes(), tip, kPixels, kMmPerPixel, to_document);
  EXPECT_NEAR(glm::distance(screen.origin, kEye), 0.0, 1e-12);
  EXPECT_NEAR(glm::distance(doc.origin, glm::dvec3(1400, -80, 0)), 0.0, 1e-9);
  EXPECT_NEAR(glm::distance(doc.direction, screen.direction), 0.0, 1e-12);  // a uniform scale keeps directions
  EXPECT_DOUBLE_EQ(doc.tolerance, screen.tolerance);
  // A point on the screen ray, mapped to the document, is on the document ray.
  const glm::dvec3 on = kEye + 250.0 * screen.direction;
  EXPECT_NEAR(ray_hit(glm::dvec3(to_document * glm::dvec4(on, 1.0)), doc).angle, 0.0, 1e-12);
}

TEST(ViewRay, ACurveAt400IsPickedByAPenAt100OnTheSameEyeRay) {
  const document::Curve curve = curve_at(400.0);
  const glm::dvec3 on_curve(400, 40, 0);  // a passage point
  const glm::dvec3 tip = on_ray_at(on_curve, 100.0);
  ASSERT_NEAR(tip.x, 100.0, 1e-9);
  const Pick p = pick_along_ray(ray_through_tip(tip), 3.0, one(curve, 7));
  EXPECT_EQ(p.object, 7u);
  EXPECT_NEAR(p.depth_mm, glm::distance(kEye, on_curve), 1e-6);  // at the curve
  // And a pen in front of the curve (depth 600) on the ray through a point between passage points.
  const glm::dvec3 mid = geom::evaluate(curve.curve, 0.37);
  EXPECT_EQ(pick_along_ray(ray_through_tip(on_ray_at(mid, 600.0)), 3.0, one(curve, 7)).object, 7u);
  // At the wall the same tip is 300 mm from the curve: nothing.
  EXPECT_EQ(pick_object(tip, 12.0, one(curve, 7)).object, 0u);
  EXPECT_EQ(pick_object(on_curve + glm::dvec3(5, 0, 0), 12.0, one(curve, 7)).object, 7u);
}

TEST(ViewRay, NothingIsPickedAFewPixelsBesideButWithinThemItIs) {
  const document::Curve curve = curve_at(400.0);
  const glm::dvec3 on_curve(400, 40, 0);
  // Y runs along the curve here; step off it in Z (across the curve), in pixels seen from the eye.
  auto beside = [&](double pixels) {
    const double mm_at_curve = pixels * kMmPerPixel * (kEye.x - on_curve.x) / kEye.x;
    return on_ray_at(on_curve + glm::dvec3(0, 0, mm_at_curve), 100.0);
  };
  EXPECT_EQ(pick_along_ray(ray_through_tip(beside(3.0)), 3.0, one(curve, 7)).object, 7u);
  EXPECT_EQ(pick_along_ray(ray_through_tip(beside(8.0)), 3.0, one(curve, 7)).object, 0u);
  EXPECT_EQ(pick_along_ray(ray_through_tip(beside(-8.0)), 3.0, one(curve, 7)).object, 0u);
  // Far beyond the curve's end (along Y) too.
  EXPECT_EQ(pick_along_ray(ray_through_tip(on_ray_at({400, 100, 0}, 100.0) + glm::dvec3(0, 10, 0)), 3.0, one(curve, 7))
                .object,
            0u);
}

TEST(ViewRay, TheNearestAlongTheRayWins) {
  Shapes<document::Curve> curves;
  document::DocObject far, near;
  far.id = 1;
  near.id = 2;
  curves.items.push_back({curve_at(100.0), far});
  curves.items.push_back({curve_at(450.0), near});
  const glm::dvec3 tip = on_ray_at({100, 40, 0}, 300.0);  // both pass through this ray at (., 40 * ..., 0)
  const Pick p = pick_along_ray(ray_through_tip(tip), 3.0, curves);
  EXPECT_EQ(p.object, 2u);
  EXPECT_NEAR(p.depth_mm, glm::distance(kEye, on_ray_at(tip, 450.0)), 1.0);  // the nearest part within the cone
}

document::Surface patch_at(double x) {  // a flat patch facing the viewer, |Y|, |Z| <= 100
  std::vector<geom::Vec3> pts;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) pts.push_back({x, -100.0 + 200.0 * i / 3.0, -100.0 + 200.0 * j / 3.0});
  document::Surface s;
  s.surface = geom::make_clamped_surface(3, 3, 4, 4, pts);
  return s;
}

TEST(ViewRay, ASurfaceIsHitWhereTheRayPassesThroughIt) {
  const document::Surface s = patch_at(300.0);
  const glm::dvec3 inside(300, 25, -35);  // not on a sample or control point
  const RayHit h = ray_hit(s, ray_through_tip(on_ray_at(inside, 100.0)));
  EXPECT_NEAR(h.angle, 0.0, 1e-12);
  EXPECT_NEAR(h.depth, glm::distance(kEye, inside), 1e-6);
  EXPECT_EQ(pick_along_ray(ray_through_tip(on_ray_at(inside, 100.0)), 3.0, one(s, 9)).object, 9u);
  EXPECT_EQ(pick_along_ray(ray_through_tip(on_ray_at({300, 140, 0}, 100.0)), 3.0, one(s, 9)).object, 0u);
}

TEST(ViewRay, ACurveOnASurfacesEdgeWinsAndASurfaceInFrontOfACurveWins) {
  const document::Surface s = patch_at(300.0);
  document::Curve edge;  // along the patch's edge Z = 100
  edge.passage = {{300, -100, 100}, {300, 0, 100}, {300, 100, 100}};
  edge.curve = geom::make_clamped_curve(2, edge.passage);
  const glm::dvec3 tip = on_ray_at({300, 20, 99.5}, 100.0);  // just inside the edge
  EXPECT_EQ(pick_along_ray(ray_through_tip(tip), 3.0, one(edge, 1), one(s, 2)).object, 1u);
  // A curve behind the surface, seen through it: the surface is what is seen.
  const document::Curve behind = curve_at(100.0);
  const glm::dvec3 through = on_ray_at({100, 40, 0}, 300.0);
  EXPECT_EQ(pick_along_ray(ray_through_tip(on_ray_at(through, 50.0)), 3.0, one(behind, 1), one(s, 2)).object, 2u);
}

TEST(ViewRay, StrokesAndRibbonsArePickedAlongTheRayToo) {
  document::Stroke stroke;
  for (int i = 0; i <= 20; ++i) stroke.samples.push_back({0.01 * i, {350.0, -50.0 + 5.0 * i, 30.0}});
  const glm::dvec3 tip = on_ray_at({350, 2.5, 30}, 100.0);  // between two samples
  EXPECT_EQ(pick_along_ray(ray_through_tip(tip), 3.0, one(stroke, 4)).object, 4u);
  EXPECT_EQ(
      pick_along_ray(ray_through_tip(pixels_aside(on_ray_at({350, 50, 30}, 100.0), 30.0)), 3.0, one(stroke, 4)).object,
      0u);
  document::Ribbon ribbon;
  const int n = 5;
  for (int i = 0; i < n; ++i) ribbon.samples.push_back({0.01 * i, {250.0, -40.0 + 20.0 * i, 0.0}});
  for (int row = 0; row < 2; ++row)
    for (int i = 0; i < n; ++i) ribbon.cage.push_back({250.0, -40.0 + 20.0 * i, row == 0 ? -15.0 : 15.0});
  EXPECT_EQ(pick_along_ray(ray_through_tip(on_ray_at({250, 10, 9}, 100.0)), 3.0, one(ribbon, 5)).object,
            5u);  // its band
}

TEST(ViewRay, NearestPointOnRayGrabsThePointUnderTheCursor) {
  const std::vector<glm::dvec3> points = {{300, 0, 0}, {300, 30, 0}, {500, 30, 0}};
  // Points 1 and 2 lie on one eye ray only if aligned; here the ray through point 1 misses point 2.
  EXPECT_EQ(nearest_point_on_ray(points, ray_through_tip(on_ray_at(points[1], 100.0))), 1);
  EXPECT_EQ(nearest_point_on_ray(points, ray_through_tip(on_ray_at(points[2], 100.0))), 2);
  EXPECT_EQ(nearest_point_on_ray(points, ray_through_tip(on_ray_at({300, 15, 0}, 100.0))), -1);
  // Within a radius in mm at the point's depth (a knob's size).
  EXPECT_EQ(nearest_point_on_ray(points, ray_through_tip(on_ray_at({300, 15, 0}, 100.0)), 16.0), 0);
  // Two on the same ray: the nearer the eye.
  const std::vector<glm::dvec3> aligned = {{200, 0, 50}, on_ray_at({200, 0, 50}, 450.0)};
  EXPECT_EQ(nearest_point_on_ray(aligned, ray_through_tip(on_ray_at({200, 0, 50}, 100.0))), 1);
}

// --- in the world the tools run in -----------------------------------------------

struct World : tools::test::ToolWorld {
  World() {
    for (int i = 0; i < 3; ++i) pen({0, 0, 0}, false);
  }
  void desktop() {
    bench().picking.mode = Mode::ViewRay;
    bench().picking.pixels = kPixels;
    bench().picking.screen_mm_per_pixel = kMmPerPixel;
  }
  // Presses at p; returns what the press meant.
  PenClick press(glm::dvec3 p) {
    pen(p, true);
    const PenClick click = resources.get<PenClick>();
    pen(p, false);
    for (int i = 0; i < 60; ++i) pen(p, false);  // 0.5 s: no double-click with the next
    return click;
  }
  const MenuIcon& icon(const std::string& label) {
    const MenuIcon* found = nullptr;
    registry.view<const MenuIcon>().each([&](const MenuIcon& i) {
      if (i.label == label) found = &i;
    });
    SPATIAL_ASSERT(found, "no menu icon " + label);
    return *found;
  }
  document::ObjectId add_curve(const document::Curve& c) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : c.passage) points.push_back({p.x, p.y, p.z});
    auto& queue = resources.get<CommandQueue>();
    queue.push("curve.create", {{"points", points}});
    const auto applied = session.apply(queue);
    SPATIAL_ASSERT(applied.errors.empty() && applied.created.size() == 1, "curve.create failed");
    return applied.created[0];
  }
};

TEST(ViewRayInTheWorld, MenuIconsAnswerAtAnyPenDepthAtTheDesktopOnly) {
  World w;
  const glm::dvec3 grid = w.icon("GRID").centre_mm;  // at X = 150
  const glm::dvec3 tip = on_ray_at(grid, 400.0);     // in front of it, on the eye's ray through it
  ASSERT_TRUE(w.bench().view.floor_grid);
  // At the wall the tip is 250 mm from the icon: not a menu click (it draws).
  w.press(tip);
  EXPECT_TRUE(w.bench().view.floor_grid);
  w.desktop();
  PenClick click = w.press(tip);
  EXPECT_EQ(click.menu_action, "view.grid");
  EXPECT_FALSE(w.bench().view.floor_grid);
  click = w.press(on_ray_at(grid, 20.0));  // behind it
  EXPECT_EQ(click.menu_action, "view.grid");
  EXPECT_TRUE(w.bench().view.floor_grid);
  // Beside the square: nothing.
  const double half = 0.5 * w.icon("GRID").size_mm;
  click = w.press(on_ray_at(grid + glm::dvec3(0, 0, -(half + 3.0)), 400.0));  // in the gap below it
  EXPECT_TRUE(click.menu_action.empty());
}

TEST(ViewRayInTheWorld, TheCustomColourStripReadsWhereTheRayCrossesIt) {
  World w;
  w.desktop();
  const MenuIcon& hue = w.icon("HUE");
  // A third of the way along the strip, seen through a pen 250 mm in front of it.
  const double across = (2.0 / 3.0 - 1.0) * kStripSpan * 0.5 * hue.size_mm;
  w.press(on_ray_at(hue.centre_mm + glm::dvec3(0, across, 0), 400.0));
  const glm::vec3 hsl = rgb_to_hsl(glm::vec3(w.bench().colour));
  EXPECT_NEAR(hsl.x, 1.0f / 3.0f, 1e-3f);  // green
  EXPECT_NEAR(hsl.z, 0.5f, 1e-3f);
}

TEST(ViewRayInTheWorld, AClickOnACurveAtAnotherDepthSelectsItAndStartsNoCurve) {
  World w;
  const document::ObjectId id = w.add_curve(curve_at(400.0));
  w.bench().mode = workbench::Mode::CleanUp;
  w.bench().tool = "select";
  const glm::dvec3 tip = on_ray_at({400, 40, 0}, 100.0);
  // At the desktop it is the curve under the cursor.
  w.desktop();
  PenClick click = w.press(tip);
  EXPECT_EQ(click.action, game::SwitchAction::Selected);
  EXPECT_EQ(click.object, id);
  EXPECT_EQ(w.all<document::Curve>().size(), 1u);
  // Off it (6 pixels, seen from the eye): empty space, where a Clean Up click starts a curve.
  const double six_pixels_at_curve = 6.0 * kMmPerPixel * (kEye.x - 400.0) / kEye.x;
  click = w.press(on_ray_at({400, 40, six_pixels_at_curve}, 100.0));
  EXPECT_EQ(click.action, game::SwitchAction::StartedCurve);
  // At the wall the same press on the curve's ray, 300 mm in front of it, is empty space too.
  World wall;
  wall.add_curve(curve_at(400.0));
  wall.bench().mode = workbench::Mode::CleanUp;
  wall.bench().tool = "select";
  EXPECT_EQ(wall.press(tip).action, game::SwitchAction::StartedCurve);
  EXPECT_EQ(wall.press(glm::dvec3(403, 40, 0)).action, game::SwitchAction::AddedCurvePoint);  // a draft is open
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
}

// The selected curve's passage point under the cursor is grabbed at any pen
// depth too (select's grab), and dragged.
TEST(ViewRayInTheWorld, ThePassagePointUnderTheCursorIsGrabbedAtAnotherDepth) {
  World w;
  const document::ObjectId id = w.add_curve(curve_at(400.0));
  w.bench().mode = workbench::Mode::CleanUp;
  w.bench().tool = "select";
  w.desktop();
  ASSERT_EQ(w.press(on_ray_at({400, 5, 0}, 100.0)).object, id);  // selected (on the curve, between points)
  // Press on the ray through the passage point (400, -30, 0), 300 mm in front of it, and drag up.
  const glm::dvec3 at = on_ray_at({400, -30, 0}, 100.0);
  for (int i = 0; i <= 20; ++i) w.pen(at + glm::dvec3(0, 0, 1.0 * i), true);
  w.pen(at + glm::dvec3(0, 0, 20.0), false);
  const auto curves = w.all<document::Curve>();
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_GT(curves[0]->passage[1].z, 5.0);            // the point moved with the pen (half as far: twice as deep),
  EXPECT_NEAR(curves[0]->passage[1].x, 400.0, 1e-6);  // at its own depth,
  const glm::dvec3 under = on_ray_at(at + glm::dvec3(0, 0, 20.0), 400.0);  // under the cursor
  EXPECT_NEAR(glm::distance(curves[0]->passage[1], under), 0.0, 1e-6);
  EXPECT_NEAR(curves[0]->passage[0].z, 0.0, 1e-9);  // and only that point
  EXPECT_NEAR(curves[0]->passage[2].z, 0.0, 1e-9);
  EXPECT_TRUE(w.errors.empty()) << (w.errors.empty() ? "" : w.errors[0]);
}

}  // namespace
}  // namespace spatial::workbench
