// `spatial-sketch track --tracker SPEC [--nav hid|none]`: runs the input and
// registration phases live (on the wall clock) and prints the registered pen,
// eye points and 3D mouse once a second: the lab's check that trackers,
// calibration files and the 3D mouse work, before the designer starts.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "engine/cli/subcommand.h"
#include "game/app/calibration_files.h"
#include "engine/ecs/registry.h"
#include "engine/frame/frame_graph.h"
#include "engine/input/trace.h"
#include "engine/input/tracker_source.h"
#include "game/registration/registration_system.h"

namespace spatial::game {
namespace {

class TrackCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--tracker", tracker_, "replay:FILE, replay-fast:FILE, dtrack:PORT or desktop")->required();
    app.add_option("--nav", nav_, "hid or none (the 3D mouse)");
    app.add_option("--seconds", seconds_, "How long to run")->check(CLI::Range(0.1, 86400.0));
    app.add_option("--rate", rate_hz_, "Frame rate, Hz")->check(CLI::Range(1.0, 1000.0));
    app.add_option("--record", record_, "Record everything the sources deliver as a trace");
    files_.add_options(app);
  }

  int run() override {
    auto spec = input::parse_tracker_spec(tracker_);
    if (!spec) return fail(spec.error().message);
    // Never record over the trace being replayed (symlinks and hard links included), before anything runs.
    if (!record_.empty() && !spec->file.empty())
      if (Status s = input::check_record_target(record_, {{spec->file, "the replayed trace"}}); !s)
        return fail(s.error().message);
    auto use_hid = input::parse_nav_spec(nav_);
    if (!use_hid) return fail(use_hid.error().message);
    auto source = input::make_tracker_source(*spec);
    if (!source) return fail(source.error().message);
    auto registration = files_.load();
    if (!registration) return fail(registration.error().message);
    std::shared_ptr<input::HidBackend> hid;
    std::shared_ptr<input::NavDevice> nav;
    if (*use_hid) {
      hid = input::make_hidapi_backend();
      nav = std::make_shared<input::NavDevice>(*hid);
    }
    std::shared_ptr<input::TrackerSource> src = std::move(*source);
    std::printf("tracker: %s; 3D mouse: %s\n", src->describe().c_str(), nav ? "HID" : "none");

    ecs::Registry registry;
    frame::Resources resources;
    resources.emplace<RegistrationSettings>(
        RegistrationSettings{std::make_shared<calib::Registration>(std::move(*registration))});
    frame::FrameGraphBuilder builder;
    input::install_tracker_input(builder, resources, src, nav);
    install_registration(builder, resources);
    auto graph = builder.compile();
    if (!graph) return fail(graph.error().message);

    std::ofstream record_file;
    std::unique_ptr<input::TraceRecorder> recorder;
    if (!record_.empty()) {
      record_file.open(record_);
      if (!record_file) return fail("cannot write '" + record_ + "'");
    }
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const auto period = std::chrono::duration<double>(1.0 / rate_hz_);
    double next_report = 0.0;
    for (std::uint64_t frame = 0;; ++frame) {
      const double t = std::chrono::duration<double>(clock::now() - start).count();
      if (t > seconds_ || (src->finished() && frame > 0)) break;
      graph->run_frame(registry, resources, {frame, t, 1.0 / rate_hz_});
      // What the source delivered, before the guards: a recording keeps the glitches.
      const auto& raw = resources.get<input::TrackerInput>().delivered;
      if (record_file.is_open() && !recorder)
        recorder = std::make_unique<input::TraceRecorder>(record_file, raw.screen_frame);
      if (recorder) recorder->record(raw, nav ? &resources.get<input::NavInput>().state : nullptr, t);
      if (nav)
        if (auto hint = nav->take_hint()) std::fprintf(stderr, "3D mouse: %s\n", hint->c_str());
      if (t >= next_report) {
        next_report += 1.0;
        const auto& pen = resources.get<input::PenState>();
        const auto& eyes = resources.get<input::EyePoints>();
        const auto& ns = resources.get<input::NavInput>().state;
        std::printf("%6.1f s  pen %s (%.1f, %.1f, %.1f) buttons %u  eyes %s  nav %s  rejected %d\n", t,
                    pen.tracked ? "tracked" : "LOST   ", pen.position_mm.x, pen.position_mm.y, pen.position_mm.z,
                    pen.buttons, eyes.tracked ? "tracked" : "LOST", ns.connected ? "connected" : "-",
                    resources.get<input::TrackerInput>().rejected);
        std::fflush(stdout);
      }
      std::this_thread::sleep_until(
          start + std::chrono::duration_cast<clock::duration>(period * static_cast<double>(frame + 1)));
    }
    if (recorder) recorder->flush();
    return cli::kExitOk;
  }

 private:
  int fail(const std::string& message) {
    std::cerr << "spatial-sketch track: error: " << message << "\n";
    return cli::kExitFailure;
  }
  std::string tracker_, nav_ = "none", record_;
  CalibrationFiles files_;
  double seconds_ = 10.0, rate_hz_ = 90.0;
};

}  // namespace
}  // namespace spatial::game

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "track",
                            "Run input and registration live and print the registered poses (a lab check)",
                            spatial::game::TrackCommand)
