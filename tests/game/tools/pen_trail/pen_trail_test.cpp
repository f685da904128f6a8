#include "game/tools/pen_trail/pen_trail.h"

#include <gtest/gtest.h>

#include "engine/ecs/registry.h"
#include "game/core/tool_registry.h"

namespace spatial::tools::pen_trail {
namespace {

// Drives the tool the way the application does: a frame graph with the tool
// installed through the registry, and the pen resource set per frame.
struct World {
  ecs::Registry registry;
  frame::Resources resources;
  frame::FrameGraph graph = make_graph(resources);

  static frame::FrameGraph make_graph(frame::Resources& res) {
    res.emplace<input::PenState>();
    frame::FrameGraphBuilder b;
    game::install_all_tools(b, res);
    auto g = b.compile({.worker_threads = 0});
    SPATIAL_ASSERT(g.ok(), "graph compiles");
    return std::move(g).value();
  }
  void frame(double t, glm::dvec3 pen_mm, bool pressed, bool tracked = true) {
    auto& pen = resources.get<input::PenState>();
    pen.position_mm = pen_mm;
    pen.buttons = pressed ? input::kPenPrimary : 0u;
    pen.tracked = tracked;
    graph.run_frame(registry, resources, {frame_index++, t, 0.01});
  }
  std::size_t points() {
    std::size_t n = 0;
    registry.view<const TrailPoint>().each([&](const TrailPoint&) { ++n; });
    return n;
  }
  std::uint64_t frame_index = 0;
};

TEST(PenTrail, IsRegisteredAsATool) {
  bool found = false;
  for (const game::ToolInfo* t : game::registered_tools()) found = found || t->name == "pen_trail";
  EXPECT_TRUE(found);
}

TEST(PenTrail, DropsPointsEverySpacingWhilePressed) {
  World w;
  // 10 mm per frame with 5 mm spacing: one point per frame.
  for (int i = 0; i < 10; ++i) w.frame(i * 0.01, {0, i * 10.0, 0}, true);
  EXPECT_EQ(w.points(), 10u);
  // 1 mm per frame: one point every 5 frames.
  for (int i = 1; i <= 10; ++i) w.frame(0.1 + i * 0.01, {0, 90.0 + i, 0}, true);
  EXPECT_EQ(w.points(), 12u);
}

TEST(PenTrail, NothingWhenReleasedOrUntracked) {
  World w;
  for (int i = 0; i < 5; ++i) w.frame(i * 0.01, {0, i * 10.0, 0}, false);
  for (int i = 0; i < 5; ++i) w.frame(0.05 + i * 0.01, {0, i * 10.0, 0}, true, /*tracked=*/false);
  EXPECT_EQ(w.points(), 0u);
}

TEST(PenTrail, PointsFadeAndExpire) {
  World w;
  w.frame(0.0, {0, 0, 0}, true);
  w.frame(0.75, {0, 0, 0}, false);
  double intensity = -1;
  w.registry.view<const TrailPoint>().each([&](const TrailPoint& p) { intensity = p.intensity; });
  EXPECT_NEAR(intensity, 0.5, 1e-12);
  w.frame(1.5, {0, 0, 0}, false);
  EXPECT_EQ(w.points(), 0u);
  EXPECT_EQ(w.registry.alive_count(), 0u) << "expired points are destroyed, not just hidden";
}

TEST(PenTrail, SettingsAreRespected) {
  World w;
  w.resources.get<PenTrailSettings>().spacing_mm = 50.0;
  for (int i = 0; i < 10; ++i) w.frame(i * 0.01, {0, i * 10.0, 0}, true);
  EXPECT_EQ(w.points(), 2u);  // at 0 and 50 mm
}

}  // namespace
}  // namespace spatial::tools::pen_trail
