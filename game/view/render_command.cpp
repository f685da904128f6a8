// spatial-sketch render: a design document drawn by the renderer, offscreen
// to a PNG (any stereo layout) or in a window (--window).
#include <CLI/CLI.hpp>

#include <chrono>
#include <glm/geometric.hpp>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "engine/cli/parse_size.h"
#include "engine/cli/subcommand.h"
#include "engine/core/format.h"
#include "engine/gpu/device.h"
#include "engine/gpu/window.h"
#include "engine/render/render_system.h"
#include "engine/render/window_presenter.h"
#include "game/document/document_file.h"
#include "game/view/document_drawables.h"
#include "game/view/floor_grid.h"
#include "game/view/framing.h"
#include "game/workbench/car_package.h"  // header only: where the car stands (the floor grid)

namespace spatial::view {
namespace {

// The floor grid under the car (the depth_cues tool's, in the application).
void add_floor_grid(ecs::Registry& registry, const glm::dmat4& to_screen) {
  render::MeshDrawable grid = floor_grid_drawable(workbench::CarPackage{}.floor_grid(), to_screen);
  grid.revision = 1;
  registry.emplace<render::MeshDrawable>(registry.create(), std::move(grid));
}

int fail(const std::string& message) {
  std::cerr << "spatial-sketch render: error: " << message << "\n";
  return cli::kExitFailure;
}

class RenderCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("DOC", doc_, "Document file (.ssk)")->required();
    app.add_option("--out", out_, "PNG to write (offscreen)");
    app.add_option("--stereo", stereo_,
                   "quad-buffer, side-by-side, side-by-side-half, top-bottom, top-bottom-half, anaglyph or mono");
    app.add_option("--size", size_, "Output image size WxH in pixels (offscreen) or the window's size");
    app.add_option("--screen", screen_, "The screen's size WxH in mm");
    head_option_ = app.add_option("--head", head_,
                                  "Midpoint between the eyes X,Y,Z in mm (screen frame): the document drawn where it "
                                  "is, seen from there (no framing)");
    view_option_ = app.add_option("--view", view_,
                   "Without --head: front, side, top, three-quarter or saved (the document's orientation), framed "
                   "to fill the picture from its bounding box (default saved)");
    app.add_flag("--no-floor", no_floor_, "Without the floor grid under the model");
    app.add_option("--ipd", ipd_, "Distance between the eyes, mm (40..90)");
    app.add_option("--path", path_, "Stereo path: auto, multiview or per-eye");
    app.add_option("--aa", aa_, "Anti-aliasing: off, 2, 4 or 8 samples per pixel (default 4; the device's largest supported count not above it)");
    app.add_flag("--zebra", zebra_, "Surfaces with reflection lines");
    app.add_flag("--control-points", control_points_, "Show surfaces' control points");
    app.add_flag("--validation", validation_, "Run under the Vulkan validation layer; fail on any message");
    app.add_flag("--window", window_, "Show in a window instead of writing a PNG");
    app.add_flag("--fullscreen", fullscreen_, "With --window: fullscreen on the primary monitor (the wall)");
    app.add_option("--frames", frames_, "With --window: frames to show, 0 = until the window is closed");
  }

  int run() override {
    auto output = render::parse_stereo_output(stereo_);
    if (!output) return usage(output.error().message);
    auto path = render::parse_stereo_path(path_);
    if (!path) return usage(path.error().message);
    auto aa = render::parse_antialiasing(aa_);
    if (!aa) return usage(aa.error().message);
    samples_ = *aa;
    const auto size = cli::parse_size(size_);
    if (!size || size->first < 16 || size->second < 16 || size->first > 16384 || size->second > 16384)
      return usage("--size '" + size_ + "' is not WxH in pixels (16..16384)");
    const auto screen = cli::parse_size(screen_);
    if (!screen || screen->first <= 0 || screen->second <= 0)
      return usage("--screen '" + screen_ + "' is not WxH in mm");
    const auto [w, h] = *size;
    const auto [sw, sh] = *screen;
    glm::dvec3 head{0.0};
    {
      std::istringstream in(head_);
      char c1 = 0, c2 = 0;
      if (!(in >> head.x >> c1 >> head.y >> c2 >> head.z) || c1 != ',' || c2 != ',' || !(head.x > 0) ||
          !(glm::length(head) < 1e5))
        return usage("--head '" + head_ + "' is not X,Y,Z in mm with X > 0 (in front of the screen) and within 100 m");
    }
    // The eye model's range (calib/calibration_limits.h kIpdMm); checked here,
    // not by CLI::Range, which lets NaN through.
    if (!(ipd_ >= 40.0 && ipd_ <= 90.0))
      return usage("--ipd " + format_number(ipd_) + " is not a distance between the eyes in 40..90 mm");
    if (!window_ && out_.empty()) return usage("--out FILE.png is needed (or --window)");
    if (!out_.empty())
      if (Status s = document::check_output_is_not_document(out_, doc_); !s) return usage(s.error().message);
    auto preset = parse_view_preset(view_);
    if (!preset) return usage(preset.error().message);
    const bool framed = head_option_->count() == 0;
    if (!framed && view_option_->count() > 0) return usage("--view frames the model; it cannot be combined with --head");

    ecs::Registry registry;
    document::Document doc(registry);
    document::History history;
    auto loaded = document::load_document(doc_, doc, history);
    if (!loaded) return fail(loaded.error().message);
    for (const std::string& p : loaded->problems) std::cerr << "spatial-sketch render: warning: " << p << "\n";
    ViewStyle style{.zebra = zebra_, .control_points = control_points_};
    std::size_t drawn = attach_document_drawables(doc, style);
    if (framed) {
      // Frame what is drawn: its bounding box as drawn today, turned by the preset and fitted to the screen.
      Box box = drawn_box(registry);
      const Framing f = frame_box(box, *preset, sw, sh, 1.6 * std::max(sw, sh));
      style.frame = f.transform;
      head = f.head_mm;
      drawn = attach_document_drawables(doc, style);
    }
    if (!no_floor_) add_floor_grid(registry, style.frame * doc.settings().workspace);

    std::unique_ptr<gpu::Window> window;
    gpu::DeviceOptions options;
    options.validation = validation_;
    if (window_) {
      auto made = gpu::Window::create({.title = "Spatial Sketch - " + doc_, .width = std::uint32_t(w),
                                       .height = std::uint32_t(h), .fullscreen = fullscreen_, .visible = true});
      if (!made) return fail(made.error().message);
      window = std::move(*made);
      options.instance_extensions = gpu::Window::required_instance_extensions();
      options.want_swapchain = true;
      options.present_check = gpu::Window::present_check();
    }
    auto device = gpu::Device::create(options);
    if (!device) return fail(device.error().message);
    std::fprintf(stderr, "device: %s\n", (*device)->info().summary().c_str());
    int code = draw(**device, window.get(), registry, *output, *path, std::uint32_t(w), std::uint32_t(h),
                    {sw, sh, 0.0}, head, drawn);
    window.reset();  // its surface goes before the device
    if (validation_ && (*device)->validation().count() > 0) {
      std::cerr << "spatial-sketch render: " << (*device)->validation().count() << " Vulkan validation messages\n";
      if (code == cli::kExitOk) code = cli::kExitFailure;
    }
    return code;
  }

 private:
  static int usage(const std::string& message) {
    std::cerr << "spatial-sketch render: " << message << "\n";
    return cli::kExitUsage;
  }

  int draw(gpu::Device& device, gpu::Window* window, ecs::Registry& registry, render::StereoOutput output,
           render::StereoPath path, std::uint32_t w, std::uint32_t h, render::ScreenRect screen, glm::dvec3 head,
           std::size_t drawn) {
    render::RendererOptions ro;
    ro.path = path;
    ro.samples = samples_;
    auto renderer = render::SceneRenderer::create(device, ro);
    if (!renderer) return fail(renderer.error().message);
    frame::Resources resources;
    std::unique_ptr<render::WindowPresenter> presenter;
    std::unique_ptr<render::FrameSink> sink;
    if (window) {
      std::string notice;
      auto p = render::WindowPresenter::create(device, *window, **renderer, {.output = output}, &notice);
      if (!p) return fail(p.error().message);
      if (!notice.empty()) std::cerr << "spatial-sketch render: " << notice << "\n";
      presenter = std::move(*p);
      sink = std::make_unique<render::WindowSink>(*presenter);
    } else {
      sink = std::make_unique<render::OffscreenSink>(**renderer);
    }
    frame::FrameGraphBuilder builder;
    render::install_renderer(builder, resources, *sink);
    auto graph = builder.compile({.worker_threads = 0});
    if (!graph) return fail(graph.error().message);
    resources.get<render::ViewSetup>().screen = screen;
    auto& eyes = resources.get<input::EyePoints>();
    eyes.tracked = true;
    eyes.left_mm = head - glm::dvec3(0.0, ipd_ / 2, 0.0);
    eyes.right_mm = head + glm::dvec3(0.0, ipd_ / 2, 0.0);
    auto& settings = resources.get<render::RenderSettings>();
    settings.output = output;
    const render::EyeSize eyes_px = render::eye_size_for(output, w, h, /*layers_stacked=*/window == nullptr);
    settings.eye_width = eyes_px.width;
    settings.eye_height = eyes_px.height;
    settings.keep_image = !window;

    const auto& rendered = resources.get<render::RenderedFrame>();
    std::uint64_t frame_index = 0;
    const auto start = std::chrono::steady_clock::now();
    do {
      if (window) window->poll_events();
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      graph->run_frame(registry, resources, {.index = frame_index, .time_s = t, .delta_s = 1.0 / 60});
      if (!rendered.error.empty()) return fail(rendered.error);
      ++frame_index;
    } while (window && !window->should_close() && (frames_ == 0 || frame_index < frames_));

    if (window) {
      std::printf("showed %llu frames of %zu objects (%s)\n", static_cast<unsigned long long>(frame_index), drawn,
                  render::to_string(presenter->output()));
      return cli::kExitOk;
    }
    if (auto ok = render::write_png(out_, rendered.image); !ok) return fail(ok.error().message);
    std::printf("wrote %s (%ux%u, %s, %zu objects)\n", out_.c_str(), rendered.image.width, rendered.image.height,
                render::to_string(output), drawn);
    return cli::kExitOk;
  }

  std::string doc_, out_, stereo_ = "side-by-side", size_ = "1280x480", screen_ = "2400x1350", head_ = "1000,0,0",
                          path_ = "auto";
  double ipd_ = render::kDefaultInterpupillaryMm;
  std::string aa_ = "4";
  std::uint32_t samples_ = 4;
  std::string view_ = "saved";
  CLI::Option* head_option_ = nullptr;
  CLI::Option* view_option_ = nullptr;
  bool no_floor_ = false;
  bool zebra_ = false, control_points_ = false, validation_ = false, window_ = false, fullscreen_ = false;
  std::uint64_t frames_ = 0;
};

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "render",
                            "Draw a design document: to a PNG in any stereo layout, or in a window", RenderCommand);

}  // namespace
}  // namespace spatial::view
