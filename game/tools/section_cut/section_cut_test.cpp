// The section plane through the tools' world: a lofted surface and a curve,
// cut across the car's axes and along the pen; the section checked against
// the exact NURBS, kept as curves, following a change of the model.
#include "game/tools/section_cut/section_cut.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <sstream>

#include "engine/geom/curve_query.h"
#include "engine/input/trace.h"
#include "game/workbench/pen_tools.h"
#include "tests/game/tools/tool_world.h"

namespace spatial::tools::section_cut {
namespace {

struct World : test::ToolWorld {
  using ToolWorld::ToolWorld;
  World() { EXPECT_TRUE(workbench::choose_tool(bench(), "section")); }
  explicit World(std::shared_ptr<input::TrackerSource> source) : ToolWorld(std::move(source)) {}
  void click(glm::dvec3 p, double gap_s = 0.6) { click_and_rest(p, gap_s); }
  document::ObjectId make(const std::string& command, nlohmann::json params) {
    auto done = session.editor().execute(command, params);
    EXPECT_TRUE(done) << (done ? "" : done.error().message);
    session.refresh_all();  // the drawables (the editor's own execute refreshes none)
    return done ? done->created.at(0) : 0;
  }
  // A loft through three arcs across Y (a hood-like patch): x = 100 + 30 sin, over y in [-150, 150], z in [-60, 60].
  document::ObjectId hood() {
    std::vector<document::ObjectId> arcs;
    for (const double y : {-150.0, 0.0, 150.0}) {
      nlohmann::json points = nlohmann::json::array();
      for (int i = 0; i <= 6; ++i) {
        const double z = -60.0 + 20.0 * i;
        points.push_back({100.0 + 30.0 * std::cos(z / 60.0 * 1.3) + 0.05 * y, y, z});
      }
      arcs.push_back(make("curve.create", {{"points", points}}));
    }
    return make("surface.create_loft", {{"curves", arcs}});
  }
  SectionPlane& plane() { return resources.get<SectionPlane>(); }
  const geom::NurbsSurface& surface(document::ObjectId id) {
    return session.document().registry().get<document::Surface>(session.document().entity(id)).surface;
  }
};

double plane_distance(const SectionPlane& plane, const glm::vec3& p) {
  return std::abs(glm::dot(plane.normal, glm::dvec3(p) - plane.point_mm));
}

TEST(SectionCut, AClickCutsTheSurfaceAcrossTheCarsLengthWhereTheExactSurfaceCrossesThePlane) {
  World w;
  const document::ObjectId hood = w.hood();
  w.click({120, 40, 0});
  ASSERT_TRUE(w.plane().active);
  EXPECT_EQ(w.plane().normal, glm::dvec3(0, 1, 0));  // the first click: across the length
  ASSERT_EQ(w.plane().lines_mm.size(), 1u);
  const auto& line = w.plane().lines_mm[0];
  EXPECT_GE(line.size(), 8u);
  // Every point of the section is on the plane and on the exact surface (within the tessellation's tolerance).
  double worst = 0.0, lo = 1e9, hi = -1e9;
  for (const glm::vec3& p : line) {
    EXPECT_LT(plane_distance(w.plane(), p), 1e-3);
    worst = std::max(worst, glm::distance(geom::closest_point(w.surface(hood), glm::dvec3(p)).point, glm::dvec3(p)));
    lo = std::min(lo, double(p.z));
    hi = std::max(hi, double(p.z));
  }
  EXPECT_LT(worst, 0.5);
  // From edge to edge of the patch.
  EXPECT_NEAR(lo, -60.0, 0.5);
  EXPECT_NEAR(hi, 60.0, 0.5);
  // Drawn: the first line of the pool, the plane's square.
  std::size_t drawn = 0;
  w.registry.view<const SectionLine, const render::LineDrawable>().each(
      [&](const SectionLine&, const render::LineDrawable& l) { drawn += l.visible ? 1 : 0; });
  EXPECT_EQ(drawn, 1u);
}

TEST(SectionCut, FurtherClicksTurnThePlaneAcrossTheNextAxisAndCurvesCrossItAtPoints) {
  World w;
  w.hood();
  w.click({120, 40, 0});
  w.click({120, 40, 10});
  EXPECT_EQ(w.plane().normal, glm::dvec3(1, 0, 0));  // across the width
  w.click({120, 40, 10});
  EXPECT_EQ(w.plane().normal, glm::dvec3(0, 0, 1));  // across the height: a waterline at z = 10
  ASSERT_FALSE(w.plane().lines_mm.empty());
  for (const glm::vec3& p : w.plane().lines_mm[0]) EXPECT_NEAR(p.z, 10.0, 1e-3);
  // The three arcs cross the waterline once each.
  EXPECT_EQ(w.plane().crossings_mm.size(), 3u);
  for (const glm::vec3& p : w.plane().crossings_mm) EXPECT_NEAR(p.z, 10.0, 1e-3);
}

TEST(SectionCut, ADragHoldsThePlaneOnThePenAndSnappingLaysItOnAnAxis) {
  World w;
  w.hood();
  auto& pen = w.resources.get<input::PenState>();
  // The pen tilted 10 degrees about Z: its axis (local +X) 10 degrees off the width axis.
  const glm::dquat tilt = glm::angleAxis(glm::radians(10.0), glm::dvec3(0, 0, 1));
  auto drag = [&] {
    const double t0 = w.t;
    for (int i = 0; i <= 20; ++i) {
      pen.orientation = tilt;
      w.pen(t0 + i / 120.0, {110.0, 20.0 + i, 0.0}, true);
    }
    pen.orientation = tilt;
    w.pen(t0 + 21 / 120.0, {110.0, 40.0, 0.0}, false);
  };
  drag();
  ASSERT_TRUE(w.plane().active);
  EXPECT_NEAR(glm::dot(w.plane().normal, tilt * glm::dvec3(1, 0, 0)), 1.0, 1e-9);
  EXPECT_LT(glm::distance(w.plane().point_mm, glm::dvec3(110, 40, 0)), 1e-9);
  EXPECT_FALSE(w.plane().lines_mm.empty());
  w.bench().snapping = true;
  w.pen(w.t + 0.6, {110, 40, 0}, false);
  drag();
  EXPECT_EQ(w.plane().normal, glm::dvec3(1, 0, 0));
}

TEST(SectionCut, ADoubleClickKeepsTheSectionAsCurvesInOneUndoStep) {
  World w;
  w.hood();
  w.click({120, 40, 0}, 0.15);
  w.click({120, 40, 0});  // the second click of the double-click
  EXPECT_EQ(w.plane().normal, glm::dvec3(0, 1, 0));  // the double-click did not turn the plane
  ASSERT_TRUE(w.errors.empty()) << w.errors.front();
  const auto curves = w.all<document::Curve>();
  ASSERT_EQ(curves.size(), 4u);  // the three arcs and the kept section
  const document::Curve* kept = nullptr;
  for (const document::Curve* c : curves)
    if (std::abs(c->passage.front().y - 40.0) < 1e-3 && c->passage.size() > 7) kept = c;
  ASSERT_NE(kept, nullptr);
  EXPECT_LE(kept->passage.size(), kKeptCurvePoints);
  for (int i = 0; i <= 20; ++i) EXPECT_NEAR(geom::evaluate(kept->curve, i / 20.0).y, 40.0, 1e-6);
  ASSERT_EQ(w.notices.size(), 1u);
  EXPECT_EQ(w.notices[0], "kept 1 section curve");
  ASSERT_TRUE(w.session.undo());
  EXPECT_EQ(w.all<document::Curve>().size(), 3u);
}

TEST(SectionCut, FollowsAChangeOfTheModelAndStaysWhileAnotherToolIsChosen) {
  World w;
  const document::ObjectId hood = w.hood();
  w.click({120, 40, 0});
  const auto before = w.plane().lines_mm.at(0);
  ASSERT_TRUE(workbench::choose_tool(w.bench(), "select"));
  // The surface moved 25 mm toward the viewer: the section follows.
  ASSERT_TRUE(w.session.editor().execute("object.move", {{"objects", {hood}}, {"offset", {25, 0, 0}}}));
  w.session.refresh_all();
  w.run(w.t);
  ASSERT_TRUE(w.plane().active);
  ASSERT_EQ(w.plane().lines_mm.size(), 1u);
  EXPECT_NEAR(w.plane().lines_mm[0].front().x, before.front().x + 25.0, 1e-3);
  // Esc takes it away.
  EXPECT_STREQ(workbench::cancel_pen_tools(w.resources), "section removed");
  w.run(w.t);
  EXPECT_TRUE(w.plane().lines_mm.empty());
  std::size_t drawn = 0;
  w.registry.view<const SectionLine, const render::LineDrawable>().each(
      [&](const SectionLine&, const render::LineDrawable& l) { drawn += l.visible ? 1 : 0; });
  EXPECT_EQ(drawn, 0u);
}

TEST(SectionCut, FromAReplayedTraceThroughInputAndRegistration) {
  std::ostringstream text;
  input::TraceWriter writer(text, /*screen_frame=*/true);
  const int frames = 120;
  for (int i = 0; i <= frames; ++i) {
    const double t = i / 120.0;
    writer.write({t, input::TraceSensor::Head, {700.0, 0.0, 0.0}, {1, 0, 0, 0}, 0});
    const bool down = i >= 40 && i <= 43;
    writer.write({t, input::TraceSensor::Pen, {120.0, -30.0, 0.0}, {1, 0, 0, 0},
                  down ? std::uint32_t(input::kPenPrimary) : 0u});
  }
  writer.flush();
  auto trace = input::parse_trace(text.str(), "section trace");
  ASSERT_TRUE(trace.ok()) << trace.error().message;
  World w(input::make_replay_source(*trace, /*as_fast_as_possible=*/false));
  w.hood();
  ASSERT_TRUE(workbench::choose_tool(w.bench(), "section"));
  for (int i = 0; i <= frames; ++i) w.run(i / 120.0);
  ASSERT_TRUE(w.plane().active);
  EXPECT_NEAR(w.plane().point_mm.y, -30.0, 0.5);
  EXPECT_EQ(w.plane().lines_mm.size(), 1u);
}

TEST(SectionOfMesh, ChainsAcrossSeamsAndClosesLoops) {
  // A cube's six faces as separate quads (every vertex copied per face): cut across Z, one closed square.
  std::vector<glm::vec3> p;
  std::vector<std::uint32_t> idx;
  auto quad = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const auto base = std::uint32_t(p.size());
    p.insert(p.end(), {a, b, c, d});
    idx.insert(idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  };
  const float s = 10.0f;
  quad({-s, -s, -s}, {s, -s, -s}, {s, -s, s}, {-s, -s, s});
  quad({s, -s, -s}, {s, s, -s}, {s, s, s}, {s, -s, s});
  quad({s, s, -s}, {-s, s, -s}, {-s, s, s}, {s, s, s});
  quad({-s, s, -s}, {-s, -s, -s}, {-s, -s, s}, {-s, s, s});
  const auto lines = section_of_mesh(p, idx, {0, 0, 1}, 3.0);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_LT(glm::distance(lines[0].front(), lines[0].back()), 1e-4);  // closed
  for (const glm::vec3& q : lines[0]) {
    EXPECT_NEAR(q.z, 3.0f, 1e-5);
    EXPECT_NEAR(std::max(std::abs(q.x), std::abs(q.y)), s, 1e-4);  // on the square's sides
  }
  EXPECT_TRUE(section_of_mesh(p, idx, {0, 0, 1}, 30.0).empty());
}

TEST(SectionOfMesh, ResamplingKeepsTheEndsAndEvenSpacing) {
  const std::vector<glm::vec3> line = {{0, 0, 0}, {10, 0, 0}, {10, 30, 0}};
  const auto r = resample(line, 5);
  ASSERT_EQ(r.size(), 3u);  // never more points than the polyline has
  const auto many = resample(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {40, 0, 0}}, 5);
  ASSERT_EQ(many.size(), 5u);
  EXPECT_NEAR(many[1].x, 10.0, 1e-9);
  EXPECT_NEAR(many.back().x, 40.0, 1e-9);
  EXPECT_EQ(snap_normal(glm::normalize(glm::dvec3(0.2, 0, -1)), 20.0), glm::dvec3(0, 0, -1));
  const glm::dvec3 off = glm::normalize(glm::dvec3(1, 1, 0));
  EXPECT_EQ(snap_normal(off, 20.0), off);
}

}  // namespace
}  // namespace spatial::tools::section_cut
