// `spatial-sketch replay TRACE`: runs the frame graph headless on a trace
// file — input (with the sample guards), registration (with the given
// calibration files), the workbench and every tool, the drag gesture
// classifier — applying the tools' commands to a design document after each
// frame, and prints what happened. With --record, everything the sources
// delivered, before the guards (glitches included), is written back as a
// trace (it replays to the same result); it may not be TRACE itself. A gap of
// more than 2 s with no sample is reported, and real-time replay shortens it
// to 2 s (input::GapCompressedClock).
// With --out DIR it also writes DIR/document.ssk, DIR/model.igs, the last
// frame drawn in the chosen stereo layout (DIR/final.png; every N frames with
// --frames-every N) and DIR/summary.json (entities by kind, commands, frames,
// per-system time percentiles, input-to-frame latency percentiles: the pen
// sample's age when its frame started, on the virtual clock, plus the frame's
// measured CPU time; the GPU's time is not in it, as headless replay draws only
// the PNGs).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <tuple>

#include "engine/cli/parse_size.h"
#include "engine/cli/subcommand.h"
#include "engine/core/atomic_file.h"
#include "engine/core/json_text.h"
#include "engine/ecs/registry.h"
#include "engine/frame/frame_graph.h"
#include "engine/gpu/device.h"
#include "engine/input/tracker_source.h"
#include "engine/render/render_prep.h"
#include "engine/render/scene_renderer.h"
#include "game/app/calibration_files.h"
#include "game/app/desktop_view.h"
#include "game/app/plugin_options.h"
#include "game/app/workbench_options.h"
#include "game/core/tool_registry.h"
#include "game/document/document_file.h"
#include "game/document/document_open.h"
#include "game/document/guide_import.h"
#include "game/document/iges_export.h"
#include "game/gesture/drag_gesture_system.h"
#include "game/registration/registration_system.h"
#include "game/workbench/session.h"
#include "game/workbench/workbench.h"

namespace spatial::game {
namespace {

class ReplayCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("TRACE", trace_, "Trace file (t,sensor,x,y,z,qw,qx,qy,qz,buttons)")->required();
    app.add_flag("--fast", fast_, "As fast as possible (one frame per sample time) instead of real time at --rate");
    app.add_option("--rate", rate_hz_, "Frame rate for real-time replay, Hz")->check(CLI::Range(1.0, 10000.0));
    app.add_option("--record", record_,
                   "Write what the sources delivered (before the guards) as a trace; never the TRACE file itself");
    app.add_option("--out", out_, "Write the document, model.igs, final.png and summary.json into this folder");
    app.add_option("--stereo", stereo_, "Stereo layout of the PNGs (see `render --help`)");
    app.add_option("--size", size_, "PNG size WxH");
    app.add_option("--aa", aa_,
                   "Anti-aliasing: off, 2, 4 or 8 samples per pixel (default 4; the device's largest supported count "
                   "not above it)");
    app.add_option("--screen-mm", screen_, "The screen's size WxH in mm (for the PNGs)");
    app.add_option("--frames-every", frames_every_, "Also write DIR/frame_NNNNN.png every N frames (0: none)");
    files_.add_options(app);
    settings_.add_options(app);
    plugins_.add_options(app);
  }

  int run() override {
    // Never record over the trace being replayed (symlinks and hard links included), before anything runs.
    if (!record_.empty())
      if (Status s = input::check_record_target(record_, {{trace_, "the replayed trace"}}); !s)
        return usage(s.error().message);
    auto trace = input::read_trace(trace_);
    if (!trace) return fail(trace.error().message);
    auto registration = files_.load();
    if (!registration) return fail(registration.error().message);
    const double duration = trace->samples.empty() ? 0.0 : trace->samples.back().t - trace->samples.front().t;
    // Long gaps (no sample at all for kLongTraceGapS) are named; real-time replay shortens them.
    const input::GapCompressedClock replay_clock(*trace);
    const double replay_length = fast_ ? duration : replay_clock.replay_length_s();
    for (const input::TraceGap& g : replay_clock.gaps())
      std::fprintf(stderr, "spatial-sketch replay: warning: %s %s\n", trace_.c_str(),
                   input::describe_gap(g, fast_ ? 0.0 : replay_clock.max_gap_s()).c_str());
    // Recorded at the desktop: the new document opens at the desktop's home view and picks along
    // the eye's ray, as the recorded session did (game/app/desktop_view.h).
    std::optional<DesktopSetup> desktop;
    if (const auto it = trace->directives.find(kDesktopDirective); it != trace->directives.end()) {
      auto d = parse_desktop_directive(it->second);
      if (!d) return fail(trace_ + ": " + d.error().message);
      desktop = *d;
    }
    std::shared_ptr<input::TrackerSource> source = input::make_replay_source(std::move(*trace), fast_);

    ecs::Registry registry;
    frame::Resources resources;
    resources.emplace<RegistrationSettings>(
        RegistrationSettings{std::make_shared<calib::Registration>(std::move(*registration))});
    frame::FrameGraphBuilder builder;
    input::install_tracker_input(builder, resources, source);
    install_registration(builder, resources);
    install_drag_gesture(builder, resources);
    plugin_report_ = plugins_.load();  // before the tools are installed; a refusal is said on stderr
    if (const auto problems = workbench::check_pen_tools(); !problems.empty()) return fail("the pen tools: " + problems.front());
    workbench::install_workbench(builder, resources);
    install_all_tools(builder, resources);
    render::install_render_prep(builder, resources);
    workbench::Session session(registry);
    // The same trace gives the same document, its ids included (random otherwise: document.h, "Object ids").
    if (auto bytes = core::read_text_file(trace_)) session.document().seed_ids(std::hash<std::string>{}(*bytes));
    if (Status s = settings_.check(); !s) return usage(s.error().message);
    // A --guide the import would refuse (a bad line, over a limit) fails here, with its message.
    for (const std::string& g : settings_.guides)
      if (auto guide = document::read_obj_triangles(g); !guide) return fail(guide.error().message);
    settings_.apply(resources.get<workbench::Workbench>());
    if (desktop) {
      auto& picking = resources.get<workbench::Workbench>().picking;
      picking.mode = workbench::Workbench::Picking::Mode::ViewRay;
      picking.screen_mm_per_pixel = desktop->mm_per_pixel;
      picking.pixels = desktop->pick_pixels;
      const glm::dmat4 home = home_workspace(true, desktop->screen_width_mm, desktop->screen_height_mm);
      if (Status s = open_new_document_at(session.document(), home); !s) return fail(s.error().message);
      resources.get<workbench::Workspace>().set(home);
      place_menu_in_view(resources.get<tools::menu::MenuLayout>(), desktop->screen_width_mm, desktop->screen_height_mm);
    }
    settings_.queue_guides(resources.get<workbench::CommandQueue>(), session.document());
    // Per-system percentiles over the whole replay (up to 65,536 frames, then the latest).
    auto graph = builder.compile({.timing_window = 65536});
    if (!graph) return fail(graph.error().message);
    // What --out needs, checked before the work starts.
    render::StereoOutput output = render::StereoOutput::SideBySide;
    auto aa = render::parse_antialiasing(aa_);
    if (!aa) return usage(aa.error().message);
    const std::uint32_t samples = *aa;
    std::uint32_t width = 0, height = 0;
    double screen_w = 0, screen_h = 0;
    if (!out_.empty()) {
      auto o = render::parse_stereo_output(stereo_);
      if (!o) return usage(o.error().message);
      output = *o;
      const auto size = cli::parse_size(size_);
      if (!size || size->first < 16 || size->second < 16 || size->first > 8192 || size->second > 8192)
        return usage("--size '" + size_ + "' is not WxH in pixels (16..8192)");
      width = static_cast<std::uint32_t>(size->first);
      height = static_cast<std::uint32_t>(size->second);
      const auto screen = cli::parse_size(screen_);
      if (!screen || screen->first <= 0 || screen->second <= 0)
        return usage("--screen-mm '" + screen_ + "' is not WxH in mm");
      std::tie(screen_w, screen_h) = *screen;
      std::error_code ec;
      std::filesystem::create_directories(out_, ec);
      if (ec) return fail("cannot make the folder " + out_ + ": " + ec.message());
      resources.get<render::ViewSetup>().screen = {screen_w, screen_h, 0.0};
    }
    std::unique_ptr<gpu::Device> device;
    std::unique_ptr<render::SceneRenderer> renderer;
    auto draw = [&](const std::string& file) -> Result<void> {
      if (!renderer) {
        auto d = gpu::Device::create({});
        if (!d) return d.error();
        device = std::move(*d);
        render::RendererOptions ro;
        ro.samples = samples;
        auto r = render::SceneRenderer::create(*device, ro);
        if (!r) return r.error();
        renderer = std::move(*r);
      }
      const render::EyeSize eye = render::eye_size_for(output, width, height, /*layers_stacked=*/true);
      auto image = renderer->render_image(resources.get<render::SceneGeometry>().store,
                                          resources.get<render::RenderViews>().views, output, eye.width, eye.height);
      if (!image) return image.error();
      return render::write_png(file, *image);
    };
    std::vector<double> latency_ms;
    std::vector<std::string> command_errors;
    std::vector<std::string> notices;  // what the HUD would have said (a gesture taken as a move, ...)
    std::size_t executed = 0;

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
      const auto frame_start = std::chrono::steady_clock::now();
      graph->run_frame(registry, resources, {frames, t, frames == 0 ? 0.0 : dt});
      const auto applied = session.apply(resources);
      const double frame_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
      executed += applied.executed;
      for (const std::string& e : applied.errors)
        if (command_errors.size() < 50) command_errors.push_back(e);
      for (const std::string& n : applied.notices)
        if (notices.size() < 50) notices.push_back(n);
      const auto& raw = resources.get<input::RawTrackerFrame>();
      // What the source delivered, before the guards: a recording keeps the glitches.
      const auto& delivered = resources.get<input::TrackerInput>().delivered;
      if (record_file.is_open() && !recorder)
        recorder = std::make_unique<input::TraceRecorder>(
            record_file, delivered.screen_frame,
            desktop ? std::map<std::string, std::string>{{kDesktopDirective, desktop_directive(*desktop)}}
                    : std::map<std::string, std::string>{});
      if (recorder) recorder->record(delivered, nullptr, delivered.time_s);
      const bool tracked = resources.get<input::PenState>().tracked;
      // Input to frame: how old the pen sample was when the frame started (virtual clock), plus
      // the CPU time the frame took to use it (measured).
      if (tracked)
        latency_ms.push_back(
            1000.0 * std::max(0.0, (fast_ ? t : raw.time_s) - resources.get<input::PenState>().sample_time_s) +
            frame_ms);  // real time: raw.time_s is the frame's time on the trace's clock (gaps shortened)
      if (!out_.empty() && frames_every_ > 0 && frames % frames_every_ == 0) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05llu.png", static_cast<unsigned long long>(frames));
        if (auto ok = draw(out_ + "/" + name); !ok) return fail(ok.error().message);
      }
      if (frames % 600 == 0 && frames > 0 && replay_length > 20.0)  // a long replay says how far it is
        std::fprintf(stderr, "  ... %llu frames, %.1f s of %.1f s\n", static_cast<unsigned long long>(frames), t,
                     replay_length);
      if (was_tracked && !tracked) ++lost;
      was_tracked = tracked;
      ++frames;
      t = fast_ ? raw.time_s : t + dt;
      if (!fast_ && t > replay_length + 1.0) break;
    }
    if (recorder) recorder->flush();
    const auto& drag = resources.get<DragGesture>();
    std::printf("replayed %s: %llu frames (%s), %d readings rejected by the guards, pen lost %d time(s)\n",
                trace_.c_str(), static_cast<unsigned long long>(frames), fast_ ? "as fast as possible" : "real time",
                resources.get<input::TrackerInput>().rejected, lost);
    if (const auto non_finite = resources.get<RegistrationReport>().non_finite; non_finite > 0)
      std::printf("%llu reading(s) not finite after registration (reported untracked)\n",
                  static_cast<unsigned long long>(non_finite));
    for (const auto& d : drag.history)
      std::printf("  drag %.3f-%.3f s: %s (decided after %.3f s)\n", d.started_s, d.ended_s, gesture_name(d.gesture),
                  d.decided_after_s);
    std::printf("entities: %zu\n", registry.alive_count());
    std::printf("commands: %zu executed, %zu refused\n", executed, command_errors.size());
    for (const std::string& e : command_errors) std::printf("  refused: %s\n", e.c_str());
    for (const std::string& n : notices) std::printf("  notice: %s\n", n.c_str());
    if (out_.empty()) return cli::kExitOk;
    return write_outputs(session, *graph, frames, duration, executed, command_errors, latency_ms, draw);
  }

 private:
  int fail(const std::string& message) {
    std::cerr << "spatial-sketch replay: error: " << message << "\n";
    return cli::kExitFailure;
  }
  template <class Draw>
  int write_outputs(workbench::Session& session, frame::FrameGraph& graph, std::uint64_t frames, double duration,
                    std::size_t executed, const std::vector<std::string>& errors, std::vector<double> latency,
                    Draw& draw) {
    document::Document& doc = session.document();
    if (Status s = document::write_database(out_ + "/document.ssk", doc, session.editor().history()); !s)
      return fail(s.error().message);
    auto iges = document::export_iges(doc, {.file_name = "model.igs"});
    if (!iges) return fail(iges.error().message);
    if (Status s = core::write_file_atomically(out_ + "/model.igs", *iges, {.backups = 0}); !s)
      return fail(s.error().message);
    if (auto ok = draw(out_ + "/final.png"); !ok) return fail("final.png: " + ok.error().message);
    nlohmann::json summary;
    summary["trace"] = trace_;
    summary["frames"] = frames;
    summary["duration_s"] = duration;
    summary["commands_executed"] = executed;
    summary["commands_refused"] = errors;
    summary["history_steps"] = session.editor().history().size();
    std::map<std::string, int> kinds;
    for (const document::ObjectId id : doc.ids())
      if (const auto* o = doc.registry().try_get<document::DocObject>(doc.entity(id))) ++kinds[o->kind];
    summary["entities"] = kinds;
    summary["plugins"] = PluginOptions::report_json(plugin_report_);
    nlohmann::json pen_tools = nlohmann::json::array();
    for (const workbench::PenToolDescriptor* t : workbench::pen_tools()) pen_tools.push_back(t->id);
    summary["pen_tools"] = pen_tools;
    nlohmann::json systems = nlohmann::json::array();
    for (const auto& s : graph.timing_stats())
      systems.push_back({{"name", s.name},
                         {"phase", std::string(frame::phase_name(s.phase))},
                         {"p50_us", s.p50_us},
                         {"p95_us", s.p95_us},
                         {"p99_us", s.p99_us},
                         {"max_us", s.max_us},
                         {"mean_us", s.mean_us}});
    summary["systems"] = systems;
    std::sort(latency.begin(), latency.end());
    auto pct = [&](double q) { return latency.empty() ? 0.0 : latency[std::size_t(q * double(latency.size() - 1))]; };
    summary["input_to_frame_latency_ms"] = {
        {"p50", pct(0.5)}, {"p95", pct(0.95)}, {"p99", pct(0.99)}, {"max", latency.empty() ? 0.0 : latency.back()}};
    if (Status s = core::write_file_atomically(out_ + "/summary.json", summary.dump(2) + "\n", {.backups = 0}); !s)
      return fail(s.error().message);
    std::printf("wrote %s/document.ssk, model.igs, final.png, summary.json\n", out_.c_str());
    return cli::kExitOk;
  }
  int usage(const std::string& message) {
    std::cerr << "spatial-sketch replay: " << message << "\n";
    return cli::kExitUsage;
  }
  std::string trace_, record_, out_, stereo_ = "side-by-side", size_ = "1280x480", screen_ = "1000x750";
  std::uint64_t frames_every_ = 0;
  CalibrationFiles files_;
  WorkbenchOptions settings_;
  PluginOptions plugins_;
  plugin::PluginReport plugin_report_;
  bool fast_ = false;
  std::string aa_ = "4";
  double rate_hz_ = 90.0;
};

}  // namespace
}  // namespace spatial::game

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "replay",
                            "Run the frame graph headless on a trace file (input, registration, tools, gestures)",
                            spatial::game::ReplayCommand)
