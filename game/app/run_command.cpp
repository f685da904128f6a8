// `spatial-sketch run`: the interactive application in a GLFW window: the
// stereo wall (a tracker, --stereo quad-buffer or a passive layout,
// --fullscreen) or the desktop (no tracker: the mouse is the pen, mono).
//
// The frame: input (tracker or desktop mouse, 3D mouse) -> registration ->
// the workbench and every tool -> render.prepare -> render.frame (the
// window); after each frame the tools' commands are applied to the document
// (Session). The document is an .ssk database that every command goes into
// as it is made (one SQLite transaction each), so a crash or a kill -9 loses
// nothing committed and there is nothing to recover. A document of version 1
// (JSON) is migrated when it opens (the original kept as DOC.v1.json); its
// journal of unsaved work, if any, is recovered first (at a terminal it
// asks; otherwise, or with --recover, it recovers and says so;
// --discard-journal sets it aside as DOC.journal.discarded). The designer's
// choices are saved every --autosave-s seconds and on quit; at the end of a
// session the file is copied to DOC.bak1 (.bak2, .bak3 the older). Keys: Ctrl+Z
// undo, Ctrl+Y redo, [ / ] the previous / next alternative of the undo tree,
// Ctrl+S save, Tab Rough Sketch / Clean Up, the digits choose the pen tools
// (each tool's descriptor names its key: 1 line, 2 ribbon, 3 eraser, 4 select,
// 5 tape, 6 section; workbench/pen_tools.h), M mirror, R turn the desktop pen's nib 45 degrees, Z zebra on/off,
// Shift+Z zebra stripe density, G the floor grid, F frame all (also when a
// document opens out of view), Home reset view (the home view: 1:1 at the
// wall, 1:2 with the car package in view at the desktop), arrows /
// Shift+arrows / PgUp PgDn move / turn / scale the workspace (the 3D mouse's
// axes, eased and bounded), Esc cancel what is in progress (a curve being
// clicked, an armed surface function, the selection; with nothing in progress
// a second Esc within 2 s quits), Ctrl+Q quit. A log goes to DOC.log; every HUD message is logged too.
#include <GLFW/glfw3.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>
#include <optional>
#include <sstream>
#include <tuple>

#include "engine/cli/parse_size.h"
#include "engine/cli/subcommand.h"
#include "engine/gpu/device.h"
#include "engine/gpu/window.h"
#include "engine/input/nav_device.h"
#include "engine/input/trace_replay.h"
#include "engine/input/tracker_source.h"
#include "engine/render/render_system.h"
#include "engine/render/window_presenter.h"
#include "game/app/calibration_files.h"
#include "game/app/desktop_view.h"
#include "game/app/hud.h"
#include "game/app/plugin_options.h"
#include "game/app/workbench_options.h"
#include "game/core/tool_registry.h"
#include "game/document/document_file.h"
#include "game/document/guide_import.h"
#include "game/document/document_open.h"
#include "game/document/journal.h"
#include "game/gesture/drag_gesture_system.h"
#include "game/registration/registration_system.h"
#include "game/tools/clean_up_curve/clean_up_curve.h"
#include "game/tools/menu/menu.h"
#include "game/tools/select/select.h"
#include "game/tools/surface_build/surface_build.h"
#include "game/tools/workspace/workspace.h"
#include "game/view/framing.h"
#include "game/workbench/car_package.h"
#include "game/workbench/click.h"
#include "game/workbench/menu.h"
#include "game/workbench/session.h"
#include "game/workbench/workbench.h"
#include "game/workbench/workbench_state.h"

namespace spatial::game {
namespace {

class Log {
 public:
  bool open(const std::string& path) {
    out_.open(path, std::ios::app);
    return static_cast<bool>(out_);
  }
  void line(const std::string& text, bool also_stderr = false) {
    const std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    if (out_) out_ << stamp << "  " << text << "\n" << std::flush;
    if (also_stderr) std::cerr << "spatial-sketch run: " << text << "\n";
  }

 private:
  std::ofstream out_;
};

class RunCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--tracker", tracker_, "desktop (the mouse), replay:FILE, replay-fast:FILE or dtrack:PORT");
    app.add_option("--nav", nav_, "The 3D mouse: hid or none");
    app.add_option("--stereo", stereo_,
                   "quad-buffer, side-by-side, side-by-side-half, top-bottom, top-bottom-half, "
                   "anaglyph or mono (default: mono at the desktop, side-by-side with a tracker)");
    app.add_option("--open", doc_, "The document to open (made if missing), saved on quit");
    app.add_option("--size", size_, "Window size WxH");
    app.add_option("--aa", aa_,
                   "Anti-aliasing: off, 2, 4 or 8 samples per pixel (default 4; the device's largest supported count "
                   "not above it)");
    app.add_flag("--fullscreen", fullscreen_, "Fullscreen on the primary monitor (the wall)");
    app.add_option("--screen-mm", screen_,
                   "The screen's size WxH in mm (desktop: the virtual screen the window shows)");
    app.add_option("--frames", frames_, "Quit after this many frames (0: when the window closes)");
    app.add_option("--autosave-s", autosave_s_,
                   "Save the designer's choices (tool, colour, ...) every this many seconds (0: only on quit); "
                   "commands are saved as they are made");
    app.add_flag("--validation", validation_, "Run under the Vulkan validation layer; fail on any message");
    app.add_flag("--discard-journal", discard_journal_,
                 "Do not recover unsaved work from the journal (it is kept as DOC.journal.discarded)");
    app.add_option("--record", record_,
                   "Record what the tracker, mouse and 3D mouse delivered (before the guards) as a trace "
                   "(replay it with `replay`); never over the replayed trace or the document");
    app.add_flag("--recover", recover_journal_,
                 "Recover unsaved work without asking (the default when not at a terminal)");
    files_.add_options(app);
    settings_.add_options(app);
    plugins_.add_options(app);
  }

  int run() override {
    auto spec = input::parse_tracker_spec(tracker_);
    if (!spec) return usage(spec.error().message);
    if (!record_.empty()) {  // never record over an input, before anything opens
      const bool replay =
          spec->kind == input::TrackerSpec::Kind::Replay || spec->kind == input::TrackerSpec::Kind::ReplayFast;
      if (Status s = input::check_record_target(record_, {{replay ? spec->file : "", "the replayed trace"},
                                                          {doc_, "the document"},
                                                          {doc_ + ".journal", "the document's journal"},
                                                          {doc_ + ".log", "the log"}});
          !s)
        return usage(s.error().message);
    }
    auto nav = input::parse_nav_spec(nav_);
    if (!nav) return usage(nav.error().message);
    const bool desktop = spec->kind == input::TrackerSpec::Kind::Desktop;
    auto output = render::parse_stereo_output(stereo_.empty() ? (desktop ? "mono" : "side-by-side") : stereo_);
    if (!output) return usage(output.error().message);
    auto aa = render::parse_antialiasing(aa_);
    if (!aa) return usage(aa.error().message);
    samples_ = *aa;
    const auto size = cli::parse_size(size_);
    if (!size || size->first < 64 || size->second < 64)
      return usage("--size '" + size_ + "' is not WxH in pixels (at least 64x64)");
    const int w = static_cast<int>(size->first), h = static_cast<int>(size->second);
    double sw = 0, sh = 0;
    if (!screen_.empty()) {
      const auto screen = cli::parse_size(screen_);
      if (!screen || screen->first <= 0 || screen->second <= 0)
        return usage("--screen-mm '" + screen_ + "' is not WxH in mm");
      std::tie(sw, sh) = *screen;
    }
    if (sw == 0) {  // the screen has the aspect of what each eye shows of the window
      sw = desktop ? 600.0 : 2400.0;
      double aspect_w = w, aspect_h = h;  // full-size side-by-side / top-bottom: an eye is half the window
      if (*output == render::StereoOutput::SideBySide) aspect_w = 0.5 * w;
      if (*output == render::StereoOutput::TopBottom) aspect_h = 0.5 * h;
      sh = sw * aspect_h / aspect_w;
    }
    if (Status s = settings_.check(); !s) return usage(s.error().message);  // before any window opens
    // A --guide the import would refuse (a bad line, over a limit) fails here, with its message.
    for (const std::string& g : settings_.guides)
      if (auto guide = document::read_obj_triangles(g); !guide) return fail(guide.error().message);
    if (log_.open(doc_ + ".log")) log_.line("start: tracker " + tracker_ + ", stereo " + render::to_string(*output));
    auto registration = files_.load();
    if (!registration) return fail(registration.error().message);

    // The document: an .ssk database that takes every command as it is made
    // (game/document/document_open.h); a document of version 1 (JSON) is read
    // with its journal's unsaved work, then migrated (the original kept).
    ecs::Registry registry;
    workbench::Session session(registry);
    document::Document& doc = session.document();
    document::History& history = session.editor().history();
    home_ = home_workspace(desktop, sw, sh);
    auto problems_on_screen = [&](const std::vector<std::string>& problems) {
      for (const std::string& p : problems) log_.line("warning: " + p, true);
      if (!problems.empty())
        messages_.post(std::to_string(problems.size()) + " problem(s) opening " +
                           std::filesystem::path(doc_).filename().string() + ": " + problems.front() +
                           (problems.size() > 1 ? " (the rest in the log)" : ""),
                       0.0);
    };
    std::error_code size_error;
    if (std::filesystem::exists(doc_) && std::filesystem::file_size(doc_, size_error) > 0 &&
        !document::store::is_store_file(doc_)) {
      auto loaded = document::load_document(doc_, doc, history);
      if (!loaded) return fail(loaded.error().message);
      unknown_fields_ = std::move(loaded->unknown_fields);
      problems_on_screen(loaded->problems);
      if (!loaded->problems.empty())
        return fail(doc_ + " (a document of version 1) has damaged parts; it is left as it is. Export what could "
                    "be read with: spatial-sketch export " + doc_ + " --format json --out FILE");
      const std::string journal_path = doc_ + ".journal";
      bool recovered = false;
      if (document::journal_has_records(journal_path)) {
        bool discard = discard_journal_;
        if (!discard && !recover_journal_ && isatty(STDIN_FILENO)) {
          // The recovery offer: a person at the terminal chooses; anyone else gets the work back.
          std::cerr << "spatial-sketch run: " << journal_path
                    << " holds unsaved work from a session that did not quit cleanly.\n"
                       "  Recover it? [Y/n] (n keeps it aside as .journal.discarded) ";
          std::string answer;
          std::getline(std::cin, answer);
          discard = !answer.empty() && (answer[0] == 'n' || answer[0] == 'N');
        }
        if (discard) {
          // Kept aside, never deleted (nor overwritten): the work can still be recovered by hand.
          auto aside = document::set_journal_aside(journal_path);
          if (!aside) return fail(aside.error().message);
          log_.line("set the unsaved work aside in " + *aside + " (not recovered)", true);
          messages_.post("unsaved work set aside in " + std::filesystem::path(*aside).filename().string(), 0.0);
        } else {
          auto r = document::recover_journal(journal_path, doc, history);
          if (!r) return fail(r.error().message);
          log_.line("recovered " + std::to_string(r->steps) + " unsaved step(s) (" + std::to_string(r->commands) +
                        " journal records) from " + journal_path +
                        (r->torn_tail ? "; its torn last record was dropped" : ""),
                    true);
          messages_.post("recovered " + std::to_string(r->steps) + " unsaved step(s)", 0.0);
          recovered = true;
        }
      }
      auto migrated = document::migrate_to_database(doc_, doc, history, unknown_fields_);
      if (!migrated) return fail(migrated.error().message);
      store_ = std::move(migrated->store);
      log_.line("opened a document of version 1: " + doc_ + " is now a database; the original is kept as " +
                    migrated->original_kept,
                true);
      messages_.post("older document updated; original kept as " +
                         std::filesystem::path(migrated->original_kept).filename().string(),
                     0.0);
      if (recovered) {  // its work is in the database now; the journal is kept beside it, not replayed again
        if (auto aside = document::set_journal_aside(journal_path))
          log_.line("the recovered journal is kept as " + *aside, true);
      }
    } else {
      auto opened = document::open_database(doc_, doc, history);
      if (!opened) return fail(opened.error().message);
      unknown_fields_ = std::move(opened->unknown_fields);
      problems_on_screen(opened->problems);
      if (!opened->backup.empty()) {
        log_.line("the damaged file was copied to " + opened->backup + " before what could be read was kept", true);
        messages_.post("the damaged file was copied to " + std::filesystem::path(opened->backup).filename().string(),
                       0.0);
      }
      store_ = std::move(opened->store);
      if (opened->created) {  // a new document opens at the home view
        if (Status s = open_new_document_at(doc, home_); !s) return fail(s.error().message);
        if (Status s = store_->rewrite(unknown_fields_); !s) return fail(s.error().message);
      }
    }
    session.refresh_all();
    session.editor().set_observer(store_.get());

    // Window, device, renderer.
    auto window = gpu::Window::create({.title = "Spatial Sketch - " + doc_,
                                       .width = std::uint32_t(w),
                                       .height = std::uint32_t(h),
                                       .fullscreen = fullscreen_,
                                       .visible = true});
    if (!window) return fail(window.error().message);
    gpu::DeviceOptions options;
    options.validation = validation_;
    options.instance_extensions = gpu::Window::required_instance_extensions();
    options.want_swapchain = true;
    options.present_check = gpu::Window::present_check();
    auto device = gpu::Device::create(options);
    if (!device) return fail(device.error().message);
    log_.line("device: " + (*device)->info().summary());
    int code =
        loop(**device, **window, registry, session, *spec, *nav, *output, {sw, sh, 0.0}, std::move(*registration));
    session.editor().set_observer(nullptr);
    window.value().reset();  // the surface goes before the device
    if (validation_ && (*device)->validation().count() > 0) {
      log_.line(std::to_string((*device)->validation().count()) + " Vulkan validation messages", true);
      if (code == cli::kExitOk) code = cli::kExitFailure;
    }
    return code;
  }

 private:
  int loop(gpu::Device& device, gpu::Window& window, ecs::Registry& registry, workbench::Session& session,
           const input::TrackerSpec& spec, bool nav_hid, render::StereoOutput output, render::ScreenRect screen,
           calib::Registration registration) {
    render::RendererOptions ro;
    ro.samples = samples_;
    auto renderer = render::SceneRenderer::create(device, ro);
    if (!renderer) return fail(renderer.error().message);
    std::string notice;
    auto presenter = render::WindowPresenter::create(device, window, **renderer, {.output = output}, &notice);
    if (!presenter) return fail(presenter.error().message);
    if (!notice.empty()) log_.line(notice, true);
    render::WindowSink sink(**presenter);

    // The tracker: the desktop mouse reads this window.
    std::shared_ptr<input::TrackerSource> source;
    const bool desktop = spec.kind == input::TrackerSpec::Kind::Desktop;
    input::DesktopPenOptions desk;
    desk.screen_width_mm = screen.width_mm;
    desk.screen_height_mm = screen.height_mm;
    desk.head_mm = {kDeskHeadMm, 0.0, 0.0};
    desk.plane_depth_mm = kDeskPlaneMm;
    if (desktop) {
      source = input::make_desktop_source(
          [this, &window] {
            const gpu::PointerState p = window.take_pointer();
            input::DesktopInput in;
            in.cursor_x = p.x;
            in.cursor_y = p.y;
            in.window_width = p.width;
            in.window_height = p.height;
            in.wheel_notches = p.wheel;
            in.event_age_s = p.button_age_s;
            in.primary = (p.left && !p.shift) || p.space;
            in.secondary = p.right;
            in.aux_primary = p.left && p.shift;
            in.nib_roll_deg = nib_roll_deg_;
            // The keyboard as a 3D mouse: arrows move the workspace, Shift+arrows turn it,
            // PgUp / PgDn scale it up / down.
            const bool shift = p.shift;
            auto axis = [&](int minus, int plus) {
              return (window.key_down(plus) ? 0.6 : 0.0) - (window.key_down(minus) ? 0.6 : 0.0);
            };
            const double lr = axis(GLFW_KEY_LEFT, GLFW_KEY_RIGHT), ud = axis(GLFW_KEY_DOWN, GLFW_KEY_UP);
            if (shift) {
              in.nav.rotation = {-ud, lr, 0.0};
            } else {
              in.nav.translation = {lr, ud, axis(GLFW_KEY_PAGE_UP, GLFW_KEY_PAGE_DOWN)};
            }
            return in;
          },
          desk);
    } else {
      auto s = input::make_tracker_source(spec);
      if (!s) return fail(s.error().message);
      source = std::move(*s);
      for (const std::string& note : source->notes()) log_.line("warning: " + spec.file + " " + note, true);
    }
    // Malformed or missing datagrams (DTrack): the log and the HUD, rate limited.
    input::SourceProblemReporter source_problems(source->describe());
    std::shared_ptr<input::NavDevice> nav;
    if (nav_hid) {
      hid_ = input::make_hidapi_backend();
      nav = std::make_shared<input::NavDevice>(*hid_);
    }

    frame::Resources resources;
    resources.emplace<RegistrationSettings>(
        RegistrationSettings{std::make_shared<calib::Registration>(std::move(registration))});
    frame::FrameGraphBuilder builder;
    input::install_tracker_input(builder, resources, source, nav);
    install_registration(builder, resources);
    install_drag_gesture(builder, resources);
    const plugin::PluginReport plugins = plugins_.load();  // before the tools are installed
    for (const std::string& why : plugins.refused_briefly) messages_.post("plugin refused: " + why, 0.0);
    if (const auto problems = workbench::check_pen_tools(); !problems.empty()) return fail("the pen tools: " + problems.front());
    workbench::install_workbench(builder, resources);
    install_all_tools(builder, resources);
    render::install_renderer(builder, resources, sink);
    auto graph = builder.compile();
    if (!graph) return fail(graph.error().message);
    resources.get<render::ViewSetup>().screen = screen;
    if (desktop) place_menu_in_view(resources.get<tools::menu::MenuLayout>(), screen.width_mm, screen.height_mm);
    resources.get<render::RenderSettings>().output = (*presenter)->output();
    session.view();  // drawables are attached already (refresh_all)

    std::ofstream record_file;
    std::unique_ptr<input::TraceRecorder> recorder;  // made at the first frame, which says the frame
    if (!record_.empty()) {
      record_file.open(record_);
      if (!record_file) return fail("cannot write '" + record_ + "'");
    }
    auto& bench = resources.get<workbench::Workbench>();
    auto& queue = resources.get<workbench::CommandQueue>();
    // The tool, colour, width, mode and view cues as the document was last saved with.
    if (auto it = unknown_fields_.find(workbench::kWorkbenchField); it != unknown_fields_.end())
      for (const std::string& p : workbench::restore_workbench_state(*it, bench)) log_.line("warning: " + p, true);
    settings_.apply(bench);
    bench_ = &bench;
    settings_.queue_guides(queue, session.document());
    // Frame all (F, and at the desktop on opening a document whose model is
    // out of view or lost in it): one workspace.set, undoable like a 3D-mouse move.
    auto frame_all = [&](bool only_if_lost) {
      const view::Box box = view::drawn_box(registry);
      if (box.empty()) return false;
      if (only_if_lost) {
        const auto seen = view::projected_extent(box, glm::dmat4(1.0), screen, desk.head_mm);
        if (!seen) return false;
        if (seen->inside() && seen->span() >= 0.2) return false;  // in view, and more than a tenth of it
      }
      const glm::dmat4 m = view::framed_workspace(box, session.document().settings().workspace, screen.width_mm,
                                                  screen.height_mm, desk.head_mm.x);
      queue.push("workspace.set", {{"matrix", matrix_json(m)}}, "frame-all");
      say("framed the model", now_s_);
      return true;
    };
    if (desktop && frame_all(/*only_if_lost=*/true)) log_.line("the model was out of view: framed it");
    // Reset view (Home, the menu, the 3D mouse's fourth button): the home view (home_workspace:
    // upright, 1:1 at the wall, 1:2 with the car package in view at the desktop), one undoable step.
    auto reset_view = [&] {
      queue.push("workspace.set", {{"matrix", matrix_json(home_)}}, "reset-view");
      say(desktop ? "view reset: 1:2, upright, the package in view" : "view reset: 1:1, upright", now_s_);
    };
    // Esc: cancels what is in progress, the innermost first, and says what it cancelled.
    auto cancel_in_progress = [&]() -> bool {
      if (const char* said = workbench::cancel_pen_tools(resources)) {
        say(said, now_s_);
      } else if (tools::clean_up_curve::cancel_curve_in_progress(resources)) {
        say("curve cancelled", now_s_);
      } else if (tools::surface_build::disarm(resources)) {
        say("surface function cancelled", now_s_);
      } else if (tools::select::deselect(resources)) {
        say("deselected", now_s_);
      } else {
        return false;
      }
      return true;
    };
    auto view_request = [&](workbench::Workbench::ViewRequest r) {
      if (r == workbench::Workbench::ViewRequest::FrameAll && !frame_all(/*only_if_lost=*/false))
        say("nothing to frame", now_s_);
      if (r == workbench::Workbench::ViewRequest::ResetView) reset_view();
    };
    const auto start = std::chrono::steady_clock::now();
    double last_save = 0.0, last_frame_ms = 0.0;
    std::vector<double> latency_ms;
    std::uint64_t frame = 0;
    double t_prev = 0.0;
    while (!window.should_close() && (frames_ == 0 || frame < frames_)) {
      window.poll_events();
      for (const gpu::KeyPress& k : window.take_keys()) {
        const bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0;
        if (ctrl && k.key == GLFW_KEY_Q)
          window.request_close();
        else if (k.key == GLFW_KEY_ESCAPE) {
          // Cancels what is in progress; with nothing in progress a second Esc within 2 s quits
          // (one Esc too many, pressed to dismiss a message, does not close the window).
          if (cancel_in_progress()) {
            last_idle_escape_s_ = -1e9;
          } else if (now_s_ - last_idle_escape_s_ <= 2.0) {
            window.request_close();
          } else {
            last_idle_escape_s_ = now_s_;
            say("nothing to cancel: Esc again to quit (Ctrl+Q quits at once)", now_s_);
          }
        } else if (ctrl && k.key == GLFW_KEY_Z)
          queue.push("history.undo", {});
        else if (ctrl && k.key == GLFW_KEY_Y)
          queue.push("history.redo", {});
        else if (ctrl && k.key == GLFW_KEY_S)
          save(session);
        else if (k.key == GLFW_KEY_TAB) {
          const auto mode =
              bench.mode == workbench::Mode::RoughSketch ? workbench::Mode::CleanUp : workbench::Mode::RoughSketch;
          if (const auto* tool = workbench::default_pen_tool(mode)) workbench::choose_tool(bench, tool->id);
          bench.mode = mode;
        } else if (const auto* tool = (ctrl || (k.mods & GLFW_MOD_SHIFT) != 0) ? nullptr
                                                                               : workbench::pen_tool_for_key(k.key)) {
          workbench::choose_tool(bench, tool->id);  // each pen tool's own key (its descriptor's)
        } else if (k.key == GLFW_KEY_R) {
          nib_roll_deg_ = std::fmod(nib_roll_deg_ + 45.0, 180.0);  // the desktop pen's nib, for ribbons
          log_.line("pen nib turned to " + std::to_string(int(nib_roll_deg_)) + " degrees");
          messages_.post("nib turned to " + std::to_string(int(nib_roll_deg_)) + " degrees", now_s_);
        } else if (k.key == GLFW_KEY_M) {
          bench.mirror = !bench.mirror;
          queue.push("mirror.toggle", {{"on", bench.mirror}});
        } else if (k.key == GLFW_KEY_Z && (k.mods & GLFW_MOD_SHIFT) != 0) {
          bench.view.zebra_stripes = workbench::next_zebra_stripes(bench.view.zebra_stripes);
          bench.view.zebra = true;
          say("zebra: " + std::to_string(int(bench.view.zebra_stripes)) + " stripes", now_s_);
        } else if (k.key == GLFW_KEY_Z) {
          bench.view.zebra = !bench.view.zebra;
          say(bench.view.zebra ? "zebra on" : "zebra off", now_s_);
        } else if (k.key == GLFW_KEY_F) {
          view_request(workbench::Workbench::ViewRequest::FrameAll);
        } else if (k.key == GLFW_KEY_HOME) {
          view_request(workbench::Workbench::ViewRequest::ResetView);
        } else if (k.key == GLFW_KEY_LEFT_BRACKET || k.key == GLFW_KEY_RIGHT_BRACKET) {
          queue.push("history.alternative", {{"step", k.key == GLFW_KEY_LEFT_BRACKET ? -1 : 1}});
        } else if (k.key == GLFW_KEY_G) {
          bench.view.floor_grid = !bench.view.floor_grid;
          say(bench.view.floor_grid ? "floor grid on" : "floor grid off", now_s_);
        }
      }
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      now_s_ = t;
      // The HUD (game/app/hud.h): mode, tool, layer and its state, colour, width, scale, the pen's
      // depth at the desktop, tracker, frame time, and what just happened.
      {
        app::HudInputs in;
        in.bench = &bench;
        in.layers = &resources.get<workbench::LayerState>();
        in.workspace = &resources.get<workbench::Workspace>();
        if (const auto* f = resources.try_get<workbench::ArmedSurfaceFunction>()) in.armed_function = f->function;
        in.tracked = resources.get<input::PenState>().tracked;
        in.desktop = desktop;
        in.pen_depth_mm = resources.get<input::PenState>().position_mm.x;
        in.frame_ms = last_frame_ms;
        in.history = &session.editor().history();
        resources.get<render::HudText>().lines = app::hud_lines(in, messages_.shown(t));
      }
      resources.get<render::RenderSettings>().zebra_stripes = static_cast<float>(bench.view.zebra_stripes);
      if (desktop) {  // picking what is under the cursor: a few pixels about the eye's ray (workbench.h)
        std::uint32_t fw = 0, fh = 0;
        window.framebuffer_size(fw, fh);
        bench.picking.mode = workbench::Workbench::Picking::Mode::ViewRay;
        if (fw > 0) bench.picking.screen_mm_per_pixel = screen.width_mm / double(fw);
      }
      const auto frame_start = std::chrono::steady_clock::now();
      graph->run_frame(registry, resources, {frame, t, frame == 0 ? 0.0 : t - t_prev});
      t_prev = t;
      const auto applied = session.apply(resources);
      if (record_file.is_open()) {  // what the devices delivered, before the guards
        const auto& delivered = resources.get<input::TrackerInput>().delivered;
        if (!recorder) {  // at the desktop the recording says how it was set up, so a replay picks and frames alike
          std::map<std::string, std::string> directives;
          if (desktop)
            directives[kDesktopDirective] = desktop_directive(
                {screen.width_mm, screen.height_mm, bench.picking.screen_mm_per_pixel, bench.picking.pixels});
          recorder = std::make_unique<input::TraceRecorder>(record_file, delivered.screen_frame, directives);
        }
        // At the desktop the readings carry their button's time (a queued click's is earlier
        // than the frame's): the 3D-mouse row goes with them, so the trace's times never go back.
        recorder->record(delivered, &resources.get<input::NavInput>().state, desktop ? delivered.time_s : t);
      }
      for (const std::string& m : source_problems.update(source->status(), t)) {
        log_.line(m);
        messages_.post(m, t);
      }
      for (const std::string& e : applied.errors) {
        log_.line("refused: " + e);
        messages_.post("refused: " + e, t);
      }
      for (const std::string& n : applied.notices) {
        log_.line(n);
        messages_.post(n, t);
      }
      // View changes asked for by the menu (Workbench) or the 3D mouse's buttons (the workspace tool).
      for (auto* request : {&bench.view_request, &resources.get<tools::workspace::ViewCommands>().request})
        view_request(std::exchange(*request, workbench::Workbench::ViewRequest::None));
      if (const auto& r = resources.get<render::RenderedFrame>(); !r.error.empty())
        log_.line("frame: " + r.error, true);
      last_frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
      // Input to frame: the sources are read at the frame's start (the pen sample's age then,
      // nonzero for replays), and the frame is presented when render.frame returns.
      latency_ms.push_back(last_frame_ms + 1000.0 * std::max(0.0, t - resources.get<input::PenState>().sample_time_s));
      if (store_) store_->tick(t);  // a drag's last frames, once the pen has stopped
      if (autosave_s_ > 0 && t - last_save >= autosave_s_) {  // the designer's choices (commands are saved as made)
        save(session, /*quiet=*/true);
        last_save = t;
      }
      if (store_ && store_->error() != shown_store_error_) {  // a write failed (a full disk), or came right again
        shown_store_error_ = store_->error();
        say(shown_store_error_.empty() ? "saved again: the document is whole in " + doc_
                                       : "could not save: " + shown_store_error_ +
                                             " (the work is kept in memory and written when it can be)",
            t);
      }
      ++frame;
    }
    save(session);
    if (store_ && store_->error().empty()) {  // the session's end state, copied aside (FILE.bak1, .bak2, .bak3)
      if (Status b = document::rotate_backups(*store_); !b) log_.line("warning: " + b.error().message, true);
    }
    bench_ = nullptr;  // the workbench goes with the loop's resources
    if (recorder) {
      recorder->flush();
      log_.line("recorded the session's input in " + record_, true);
    }
    std::sort(latency_ms.begin(), latency_ms.end());
    auto pct = [&](double q) {
      return latency_ms.empty() ? 0.0 : latency_ms[std::size_t(q * double(latency_ms.size() - 1))];
    };
    char latency[160];
    std::snprintf(latency, sizeof latency, "input-to-frame latency p50 %.1f ms, p95 %.1f ms, max %.1f ms", pct(0.5),
                  pct(0.95), latency_ms.empty() ? 0.0 : latency_ms.back());
    log_.line("quit after " + std::to_string(frame) + " frames; " + latency);
    std::printf("ran %llu frames; saved %s; %s\n", static_cast<unsigned long long>(frame), doc_.c_str(), latency);
    return cli::kExitOk;
  }

  // Every command is in the file when it is made (the database); saving writes
  // the designer's choices (tool, colour, ...) and says so, or says why not.
  void save(workbench::Session&, bool quiet = false) {
    if (!store_) return;
    // The file's other top-level fields (a newer version's) go back as they came, with the designer's choices.
    if (bench_) unknown_fields_[workbench::kWorkbenchField] = workbench::workbench_state_json(*bench_);
    Status s = store_->set_unknown_fields(unknown_fields_);
    if (s && !store_->error().empty()) s = store_->rewrite(unknown_fields_);  // try to make the file whole again
    if (!s || !store_->error().empty()) {
      const std::string why = !s ? s.error().message : store_->error();
      log_.line("could not save: " + why, true);
      messages_.post("could not save: " + why + " (the work is kept in memory; free space and save again)", now_s_);
      return;
    }
    if (quiet) return;
    log_.line("saved " + doc_);
    messages_.post("saved " + std::filesystem::path(doc_).filename().string(), now_s_);
  }
  // A message for the designer: on the HUD for a few seconds, and in the log.
  void say(const std::string& text, double now_s) {
    log_.line(text);
    messages_.post(text, now_s);
  }
  int usage(const std::string& message) {
    std::cerr << "spatial-sketch run: " << message << "\n";
    return cli::kExitUsage;
  }
  int fail(const std::string& message) {
    log_.line("error: " + message);
    std::cerr << "spatial-sketch run: error: " << message << "\n";
    return cli::kExitFailure;
  }

  std::string record_;
  glm::dmat4 home_{1.0};                                      // home_workspace() for this display
  double last_idle_escape_s_ = -1e9;                          // when Esc last found nothing to cancel
  nlohmann::json unknown_fields_ = nlohmann::json::object();  // the document file's fields this version does not read
  const workbench::Workbench* bench_ = nullptr;               // the loop's, for saving the designer's choices
  app::HudMessages messages_;
  double now_s_ = 0.0;
  std::string aa_ = "4";
  std::uint32_t samples_ = 4;
  std::string tracker_ = "desktop", nav_ = "none", stereo_, doc_ = "sketch.ssk", size_ = "1280x720", screen_;
  bool fullscreen_ = false, validation_ = false, discard_journal_ = false, recover_journal_ = false;
  std::uint64_t frames_ = 0;
  double autosave_s_ = 60.0;
  double nib_roll_deg_ = 0.0;
  CalibrationFiles files_;
  WorkbenchOptions settings_;
  PluginOptions plugins_;
  Log log_;
  std::unique_ptr<document::store::DocumentStore> store_;
  std::string shown_store_error_;
  std::unique_ptr<input::HidBackend> hid_;
};

}  // namespace
}  // namespace spatial::game

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "run",
                            "The interactive application: a window at the wall (tracker) or the desktop (mouse)",
                            spatial::game::RunCommand)
