// `spatial-sketch replay TRACE`: runs the frame graph headless on a trace
// file — input (with the sample guards), registration (with the given
// calibration files), every tool and the drag gesture classifier — and
// prints what happened. With --record, everything the sources delivered is
// written back as a trace (it replays to the same result).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "engine/cli/subcommand.h"
#include "game/app/calibration_files.h"
#include "engine/ecs/registry.h"
#include "engine/frame/frame_graph.h"
#include "engine/input/tracker_source.h"
#include "game/core/tool_registry.h"
#include "game/gesture/drag_gesture_system.h"
#include "game/registration/registration_system.h"

namespace spatial::game {
namespace {

class ReplayCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("TRACE", trace_, "Trace file (t,sensor,x,y,z,qw,qx,qy,qz,buttons)")->required();
    app.add_flag("--fast", fast_, "As fast as possible (one frame per sample time) instead of real time at --rate");
    app.add_option("--rate", rate_hz_, "Frame rate for real-time replay, Hz")->check(CLI::Range(1.0, 10000.0));
    app.add_option("--record", record_, "Write what the sources delivered as a trace");
    files_.add_options(app);
  }

  int run() override {
    auto trace = input::read_trace(trace_);
    if (!trace) return fail(trace.error().message);
    auto registration = files_.load();
    if (!registration) return fail(registration.error().message);
    const double duration = trace->samples.empty() ? 0.0 : trace->samples.back().t - trace->samples.front().t;
    std::shared_ptr<input::TrackerSource> source = input::make_replay_source(std::move(*trace), fast_);

    ecs::Registry registry;
    frame::Resources resources;
    resources.emplace<RegistrationSettings>(
        RegistrationSettings{std::make_shared<calib::Registration>(std::move(*registration))});
    frame::FrameGraphBuilder builder;
    input::install_tracker_input(builder, resources, source);
    install_registration(builder, resources);
    install_drag_gesture(builder, resources);
    install_all_tools(builder, resources);
    auto graph = builder.compile();
    if (!graph) return fail(graph.error().message);

    std::ofstream record_file;
    std::unique_ptr<input::TraceRecorder> recorder;  // made after the first frame, which tells the frame
    if (!record_.empty()) {
      record_file.open(record_);
      if (!record_file) return fail("cannot write '" + record_ + "'");
    }
    std::uint64_t frames = 0;
    int lost = 0;
    bool was_tracked = false;
    double t = 0.0;
    const double dt = 1.0 / rate_hz_;
    while (!source->finished() || frames == 0) {
      graph->run_frame(registry, resources, {frames, t, frames == 0 ? 0.0 : dt});
      const auto& raw = resources.get<input::RawTrackerFrame>();
      if (record_file.is_open() && !recorder)
        recorder = std::make_unique<input::TraceRecorder>(record_file, raw.screen_frame);
      if (recorder) recorder->record(raw, nullptr, raw.time_s);
      const bool tracked = resources.get<input::PenState>().tracked;
      if (was_tracked && !tracked) ++lost;
      was_tracked = tracked;
      ++frames;
      t = fast_ ? raw.time_s : t + dt;
      if (!fast_ && t > duration + 1.0) break;
    }
    if (recorder) recorder->flush();
    const auto& drag = resources.get<DragGesture>();
    std::printf("replayed %s: %llu frames (%s), %d readings rejected by the guards, pen lost %d time(s)\n",
                trace_.c_str(), static_cast<unsigned long long>(frames), fast_ ? "as fast as possible" : "real time",
                resources.get<input::TrackerInput>().rejected, lost);
    for (const auto& d : drag.history)
      std::printf("  drag %.3f-%.3f s: %s (decided after %.3f s)\n", d.started_s, d.ended_s, gesture_name(d.gesture),
                  d.decided_after_s);
    std::printf("entities: %zu\n", registry.alive_count());
    return cli::kExitOk;
  }

 private:
  int fail(const std::string& message) {
    std::cerr << "spatial-sketch replay: error: " << message << "\n";
    return cli::kExitFailure;
  }
  std::string trace_, record_;
  CalibrationFiles files_;
  bool fast_ = false;
  double rate_hz_ = 90.0;
};

}  // namespace
}  // namespace spatial::game

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "replay",
                            "Run the frame graph headless on a trace file (input, registration, tools, gestures)",
                            spatial::game::ReplayCommand)
