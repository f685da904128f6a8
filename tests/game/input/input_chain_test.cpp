// The whole input chain on a replayed trace with injected faults: the
// sample guards, registration and a drawing tool (pen_trail). A stroke must
// never streak to a bad point and must end cleanly where tracking is lost.
#include <gtest/gtest.h>

#include <sstream>

#include "engine/ecs/registry.h"
#include "engine/input/tracker_source.h"
#include "game/gesture/drag_gesture_system.h"
#include "game/gesture/gesture_generator.h"
#include "game/registration/registration_system.h"
#include "game/tools/pen_trail/pen_trail.h"

namespace spatial::game {
namespace {

std::string faulty_trace() {
  std::ostringstream t;
  t << "# frame: screen\nt,sensor,x,y,z,qw,qx,qy,qz,buttons\n";
  for (int k = 0; k <= 120; ++k) {
    const double time = k / 120.0;
    double x = 300.0, y = -100.0 + 2.0 * k, z = 0.0;
    std::string qw = "1";
    if (k == 20) y = NAN;             // a non-finite value
    if (k == 30) y = 5000.0;          // a jump no hand can make
    if (k == 40) qw = "1.4";          // a broken quaternion
    if (k >= 60 && k < 90) continue;  // a 0.25 s dropout in the middle of the stroke
    t << time << ",pen," << x << "," << y << "," << z << "," << qw << ",0,0,0,1\n";
  }
  return t.str();
}

TEST(InputChain, FaultsNeverReachTheStrokeAndADropoutEndsIt) {
  auto trace = input::parse_trace(faulty_trace(), "faulty.csv");
  ASSERT_TRUE(trace) << trace.error().message;
  ecs::Registry registry;
  frame::Resources resources;
  frame::FrameGraphBuilder builder;
  auto source = std::shared_ptr<input::TrackerSource>(input::make_replay_source(std::move(*trace), true));
  input::install_tracker_input(builder, resources, source);
  install_registration(builder, resources);
  install_drag_gesture(builder, resources);
  resources.emplace<tools::pen_trail::PenTrailSettings>(tools::pen_trail::PenTrailSettings{1.0, 100.0});
  tools::pen_trail::install_pen_trail(builder, resources);
  auto graph = builder.compile();
  ASSERT_TRUE(graph) << graph.error().message;
  std::uint64_t frame = 0;
  bool saw_lost = false;
  double t = 0.0;
  while (!source->finished()) {
    graph->run_frame(registry, resources, {frame++, t, 1.0 / 120});
    t = resources.get<input::RawTrackerFrame>().time_s;
    // The dropout is reported while it lasts (the guard's timeout is 0.1 s).
    if (!resources.get<input::PenState>().tracked) saw_lost = true;
  }
  EXPECT_EQ(resources.get<input::TrackerInput>().rejected, 3);  // NaN, jump, quaternion
  EXPECT_TRUE(saw_lost);
  // Every trail point lies on the true path (y in [-100, 140], x = 300).
  int points = 0;
  registry.view<const tools::pen_trail::TrailPoint>().each([&](ecs::Entity, const tools::pen_trail::TrailPoint& p) {
    ++points;
    EXPECT_NEAR(p.position_mm.x, 300.0, 1e-6);
    EXPECT_GE(p.position_mm.y, -100.5);
    EXPECT_LE(p.position_mm.y, 140.5);
  });
  EXPECT_GT(points, 50);
  // The dropout ended the first drag; a new one began when the pen came back
  // (still held at the end of the trace), instead of one drag streaking across.
  EXPECT_EQ(resources.get<DragGesture>().history.size(), 1u);
  EXPECT_TRUE(resources.get<DragGesture>().dragging);
}

TEST(InputChain, GeneratedDragsThroughTheWholeChainKeepTheirClass) {
  // Replayed through input, registration (with its drawing smoothing) and
  // the drag gesture system, exactly as the application runs.
  const auto drags = generate_dataset(31, 10, 1);
  int right = 0;
  for (const LabelledDrag& d : drags) {
    ecs::Registry registry;
    frame::Resources resources;
    frame::FrameGraphBuilder builder;
    auto source = std::shared_ptr<input::TrackerSource>(input::make_replay_source(drag_trace(d), true));
    input::install_tracker_input(builder, resources, source);
    install_registration(builder, resources);
    install_drag_gesture(builder, resources);
    auto graph = builder.compile();
    ASSERT_TRUE(graph);
    std::uint64_t frame = 0;
    while (!source->finished()) graph->run_frame(registry, resources, {frame++, 0.0, 0.0});
    const auto& history = resources.get<DragGesture>().history;
    ASSERT_EQ(history.size(), 1u);
    right += history[0].gesture == d.label;
  }
  EXPECT_GE(right, 29) << "of " << drags.size();
}

}  // namespace
}  // namespace spatial::game
