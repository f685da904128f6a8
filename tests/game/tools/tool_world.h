#pragma once
// A world the way the application runs the tools: a frame graph with the
// workbench and every registered tool (optionally fed by a tracker source
// through input and registration), the document on the same registry, and
// Session::apply() after each frame. Shared by the tools' tests.
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "engine/input/pen_state.h"
#include "engine/input/tracker_source.h"
#include "game/core/tool_registry.h"
#include "game/registration/registration_system.h"
#include "game/workbench/session.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::test {

struct ToolWorld {
  ecs::Registry registry;
  frame::Resources resources;
  workbench::Session session{registry};
  frame::FrameGraph graph;
  std::uint64_t frame_index = 0;
  double t = 0.0;  // the clock of the next frame
  std::vector<std::string> errors;
  std::vector<std::string> notices;  // what the HUD would say (Session::Applied::notices)

  explicit ToolWorld(std::shared_ptr<input::TrackerSource> source = nullptr) : graph(make_graph(std::move(source))) {}

  frame::FrameGraph make_graph(std::shared_ptr<input::TrackerSource> source) {
    resources.emplace<input::PenState>();
    auto& eyes = resources.emplace<input::EyePoints>();
    eyes.left_mm = {700, -32, 0};
    eyes.right_mm = {700, 32, 0};
    eyes.tracked = true;
    frame::FrameGraphBuilder b;
    if (source) {
      input::install_tracker_input(b, resources, source);
      game::install_registration(b, resources);
    }
    workbench::install_workbench(b, resources);
    game::install_all_tools(b, resources);
    // Serial unless SPATIAL_WORKER_THREADS says otherwise (the ThreadSanitizer run: tests/sanitizers/tsan_test.sh).
    const char* workers = std::getenv("SPATIAL_WORKER_THREADS");
    auto g = b.compile({.worker_threads = workers ? unsigned(std::strtoul(workers, nullptr, 10)) : 0u,
                        .min_parallel_phase_us = workers ? 0.0 : 50.0});
    SPATIAL_ASSERT(g.ok(), g.ok() ? "" : g.error().message);
    return std::move(g).value();
  }
  workbench::Workbench& bench() { return resources.get<workbench::Workbench>(); }
  // One frame at time `at` (the pen as it is), then the queued commands.
  void run(double at) {
    graph.run_frame(registry, resources, {frame_index++, at, 1.0 / 120});
    auto applied = session.apply(resources);
    errors.insert(errors.end(), applied.errors.begin(), applied.errors.end());
    notices.insert(notices.end(), applied.notices.begin(), applied.notices.end());
    t = at + 1.0 / 120;
  }
  // The pen at p (pressed or not) for one frame at time `at`, or at the next frame's time.
  void pen(double at, glm::dvec3 p, bool pressed) {
    auto& s = resources.get<input::PenState>();
    s.position_mm = s.raw_position_mm = p;
    s.buttons = pressed ? input::kPenPrimary : 0u;
    s.tracked = true;
    s.sample_time_s = at;
    run(at);
  }
  void pen(glm::dvec3 p, bool pressed) { pen(t, p, pressed); }
  // A click at p (press, release a frame later), then the pen rests there until `gap_s` after the press.
  void click_and_rest(glm::dvec3 p, double gap_s = 0.6) {
    const double t0 = t;
    pen(t0, p, true);
    pen(t0 + 1.0 / 120, p, false);
    pen(t0 + gap_s, p, false);
  }
  template <class T>
  std::vector<const T*> all() {
    std::vector<const T*> out;
    registry.view<const T>().each([&](const T& x) { out.push_back(&x); });
    return out;
  }
};

}  // namespace spatial::tools::test
