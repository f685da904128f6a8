// `spatial-sketch smoke`: a headless run of the frame graph with every
// registered tool and the scripted pen, on a virtual clock. The main job of
// scripts/demo.sh until the real application exists.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "engine/cli/subcommand.h"
#include "engine/ecs/registry.h"
#include "engine/frame/frame_graph.h"
#include "game/app/scripted_pen.h"
#include "game/core/tool_registry.h"

namespace spatial::game {
namespace {

class SmokeCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--frames", frames_, "Frames to run")->check(CLI::Range(1, 10'000'000));
    app.add_option("--rate", rate_hz_, "Virtual frame rate in Hz")->check(CLI::Range(1.0, 10'000.0));
    app.add_option("--threads", threads_, "Worker threads besides the main one (0 = serial)")->check(CLI::Range(0, 64));
    app.add_option("--dump-frame-graph", dot_path_, "Write the compiled frame graph as Graphviz DOT");
    app.add_option("--timings", timings_path_, "Write per-system timings as JSON");
  }

  int run() override {
    ecs::Registry registry;
    frame::Resources resources;
    resources.emplace<input::PenState>();
    frame::FrameGraphBuilder builder;
    builder.add(ScriptedPenSystem{});
    install_all_tools(builder, resources);
    auto graph = builder.compile({.worker_threads = threads_});
    if (!graph) {
      std::cerr << "spatial-sketch smoke: error: " << graph.error().message << "\n";
      return cli::kExitFailure;
    }
    if (!dot_path_.empty() && !write_file(dot_path_, [&](std::ostream& o) { graph->write_dot(o); })) {
      return cli::kExitFailure;
    }

    const double dt = 1.0 / rate_hz_;
    std::size_t peak_entities = 0;
    for (int i = 0; i < frames_; ++i) {
      const frame::FrameInfo info{static_cast<std::uint64_t>(i), i * dt, i == 0 ? 0.0 : dt};
      graph->run_frame(registry, resources, info);
      peak_entities = std::max(peak_entities, registry.alive_count());
    }

    std::cout << "frames: " << frames_ << " at " << rate_hz_ << " Hz (virtual clock)\n";
    std::cout << "systems (" << graph->system_count() << ", serial order):";
    for (const std::string& name : graph->execution_order()) std::cout << " " << name;
    std::cout << "\ntools:";
    for (const ToolInfo* tool : registered_tools()) std::cout << " " << tool->name;
    std::cout << "\nentities: " << registry.alive_count() << " alive, " << peak_entities << " at peak\n";
    for (const frame::SystemTimingStats& s : graph->timing_stats()) {
      std::printf("  %-24s %-12s mean %8.2f us  p95 %8.2f us\n", s.name.c_str(),
                  std::string(frame::phase_name(s.phase)).c_str(), s.mean_us, s.p95_us);
    }
    if (!timings_path_.empty() && !write_file(timings_path_, [&](std::ostream& o) { graph->write_timings_json(o); })) {
      return cli::kExitFailure;
    }
    return cli::kExitOk;
  }

 private:
  template <class F>
  static bool write_file(const std::string& path, F&& write) {
    std::ofstream out(path);
    if (out) write(out);
    if (!out) {
      std::cerr << "spatial-sketch smoke: error: cannot write '" << path << "'\n";
      return false;
    }
    return true;
  }

  int frames_ = 240;
  double rate_hz_ = 90.0;
  unsigned threads_ = 1;
  std::string dot_path_;
  std::string timings_path_;
};

}  // namespace
}  // namespace spatial::game

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "smoke",
                            "Run the frame graph headless with the scripted pen and every tool",
                            spatial::game::SmokeCommand)
