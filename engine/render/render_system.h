#pragma once
// render.frame: the Render phase of the frame graph. It hands SceneGeometry
// (kept up to date by render.prepare) and the eye views to a FrameSink, which
// draws them with a SceneRenderer into a window or an offscreen image.
//
//   auto renderer = render::SceneRenderer::create(device);
//   render::OffscreenSink sink(**renderer);               // or WindowSink(presenter)
//   render::install_renderer(builder, resources, sink);   // render.prepare + render.frame
//
// A failed frame (device lost, swapchain trouble) is reported in
// RenderedFrame::error and the next frame tries again; nothing is thrown.
#include <cstdint>
#include <string>
#include <string_view>

#include "engine/frame/frame_graph.h"
#include "engine/render/render_prep.h"
#include "engine/render/scene_renderer.h"
#include "engine/render/stereo_output.h"

namespace spatial::render {

class WindowPresenter;

struct RenderSettings {
  static constexpr std::string_view kTypeName = "render.RenderSettings";
  StereoOutput output = StereoOutput::SideBySide;
  std::uint32_t eye_width = 640, eye_height = 480;  // offscreen; a window uses its own size
  bool keep_image = false;                          // offscreen: read the frame back into RenderedFrame::image
  float zebra_stripes = 14.0f;                      // reflection lines per half circle (Material::Zebra)
};

struct RenderedFrame {
  static constexpr std::string_view kTypeName = "render.RenderedFrame";
  FrameStats stats;
  std::uint64_t frames = 0;
  RgbaImage image;     // the last frame, when RenderSettings::keep_image
  std::string error;   // empty when the last frame was drawn
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual Result<FrameStats> draw(GeometryStore& store, const StereoViews& views, const RenderSettings& settings,
                                  RgbaImage* image) = 0;
};

class OffscreenSink final : public FrameSink {
 public:
  explicit OffscreenSink(SceneRenderer& renderer) : renderer_(&renderer) {}
  Result<FrameStats> draw(GeometryStore& store, const StereoViews& views, const RenderSettings& settings,
                          RgbaImage* image) override;

 private:
  SceneRenderer* renderer_;
};

class WindowSink final : public FrameSink {
 public:
  explicit WindowSink(WindowPresenter& presenter) : presenter_(&presenter) {}
  Result<FrameStats> draw(GeometryStore& store, const StereoViews& views, const RenderSettings& settings,
                          RgbaImage* image) override;

 private:
  WindowPresenter* presenter_;
};

struct RenderFrameSystem {
  static constexpr std::string_view kName = "render.frame";
  static constexpr frame::Phase kPhase = frame::Phase::Render;
  // Presents to the window's swapchain (GLFW's surface: the main thread).
  static constexpr frame::ThreadAffinity kThread = frame::ThreadAffinity::Main;
  using Reads = frame::TypeList<RenderViews, RenderSettings>;
  using Writes = frame::TypeList<SceneGeometry, RenderedFrame>;
  void run(frame::Context<RenderFrameSystem>& ctx);
  FrameSink* sink = nullptr;
};

// Adds render.prepare and render.frame drawing into `sink` (which outlives the graph).
void install_renderer(frame::FrameGraphBuilder& graph, frame::Resources& resources, FrameSink& sink);

}  // namespace spatial::render
