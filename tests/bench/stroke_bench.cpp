// A frame's cost while one stroke is held, at stroke lengths of 1k to 20k
// samples (issue 19, item 12: a designer may hold the pen for two minutes at
// 120 Hz). BM_FrameWhileDrawing: the frame graph as the application runs it,
// less input and the GPU: the workbench, every tool, the previews and
// render.prepare (the drawables' sync into the GPU-shaped pools), then
// Session::apply. BM_ToolFrameWhileDrawing: the same with only the drawing
// tool installed (the other tools' constant per-frame work, the menu's
// most, left out). The stroke is drawn to
// its length untimed; each timed iteration is one more frame with one more
// sample (1.5 mm on), so the length grows by the iteration count (fixed, 300)
// during the measurement. The figure to read is the ratio of the 20k row to
// the 1k row (docs/PERFORMANCE.md, "Long strokes"): near 1 when a frame's work
// does not depend on the stroke's length.
#include <benchmark/benchmark.h>

#include <cmath>

#include "engine/render/render_prep.h"
#include "game/core/tool_registry.h"
#include "game/tools/line_sketch/line_sketch.h"
#include "game/tools/ribbon_sketch/ribbon_sketch.h"
#include "game/workbench/session.h"
#include "game/workbench/workbench.h"

namespace {

using namespace spatial;

struct HeldStroke {
  ecs::Registry registry;
  frame::Resources resources;
  workbench::Session session{registry};
  frame::FrameGraph graph;
  std::uint64_t frame = 0;

  // `only`: just that tool (else every registered tool).
  explicit HeldStroke(void (*only)(frame::FrameGraphBuilder&, frame::Resources&) = nullptr) : graph(make_graph(only)) {}
  frame::FrameGraph make_graph(void (*only)(frame::FrameGraphBuilder&, frame::Resources&)) {
    resources.emplace<input::PenState>();
    frame::FrameGraphBuilder b;
    workbench::install_workbench(b, resources);
    if (only) {
      only(b, resources);
    } else {
      game::install_all_tools(b, resources);
    }
    render::install_render_prep(b, resources);
    return std::move(b.compile({.worker_threads = 0})).value();
  }
  static glm::dvec3 at(std::uint64_t i) {
    const double a = 0.015 * static_cast<double>(i);
    return {100.0 + 10.0 * std::sin(7.0 * a), 100.0 * std::cos(a), 100.0 * std::sin(a)};
  }
  // One frame with the pen pressed at its next sample.
  void step() {
    auto& pen = resources.get<input::PenState>();
    const double t = static_cast<double>(frame) / 120.0;
    pen.position_mm = pen.raw_position_mm = at(frame);
    pen.buttons = input::kPenPrimary;
    pen.tracked = true;
    pen.sample_time_s = t;
    graph.run_frame(registry, resources, {frame, t, 1.0 / 120.0});
    (void)session.apply(resources);
    ++frame;
  }
};

// The drawing tool a benchmark holds the pen with.
enum class Tool { Line, Ribbon };

void draw(benchmark::State& state, HeldStroke& world, Tool tool) {
  world.resources.get<workbench::Workbench>().tool = tool == Tool::Line ? "line" : "ribbon";
  const auto length = static_cast<std::uint64_t>(state.range(0));
  while (world.frame < length) world.step();
  for (auto _ : state) world.step();
  state.counters["samples_at_start"] = static_cast<double>(length);
}

template <Tool kTool>
void BM_FrameWhileDrawing(benchmark::State& state) {
  HeldStroke world;
  draw(state, world, kTool);
}

template <Tool kTool>
void BM_ToolFrameWhileDrawing(benchmark::State& state) {
  HeldStroke world(kTool == Tool::Line ? tools::line_sketch::install_line_sketch
                                                  : tools::ribbon_sketch::install_ribbon_sketch);
  draw(state, world, kTool);
}

#define SPATIAL_STROKE_LENGTHS \
  ->Arg(1000)->Arg(2000)->Arg(5000)->Arg(10000)->Arg(20000)->Iterations(300)->Unit(benchmark::kMicrosecond)
BENCHMARK_TEMPLATE(BM_ToolFrameWhileDrawing, Tool::Line) SPATIAL_STROKE_LENGTHS;
BENCHMARK_TEMPLATE(BM_FrameWhileDrawing, Tool::Line) SPATIAL_STROKE_LENGTHS;
BENCHMARK_TEMPLATE(BM_ToolFrameWhileDrawing, Tool::Ribbon) SPATIAL_STROKE_LENGTHS;
BENCHMARK_TEMPLATE(BM_FrameWhileDrawing, Tool::Ribbon) SPATIAL_STROKE_LENGTHS;

}  // namespace
