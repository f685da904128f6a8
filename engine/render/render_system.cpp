#include "engine/render/render_system.h"

#include "engine/render/window_presenter.h"

namespace spatial::render {

Result<FrameStats> OffscreenSink::draw(GeometryStore& store, const StereoViews& views, const RenderSettings& settings,
                                       RgbaImage* image) {
  FrameStats stats;
  renderer_->set_zebra_stripes(settings.zebra_stripes);
  auto result = renderer_->render_image(store, views, settings.output, settings.eye_width, settings.eye_height, &stats,
                                        image != nullptr);
  if (!result) return result.error();
  if (image) *image = std::move(*result);
  return stats;
}

Result<FrameStats> WindowSink::draw(GeometryStore& store, const StereoViews& views, const RenderSettings& settings,
                                    RgbaImage* image) {
  presenter_->renderer().set_zebra_stripes(settings.zebra_stripes);
  auto stats = presenter_->draw(store, views);
  if (stats && image) {
    if (auto shown = presenter_->last_capture()) *image = std::move(*shown);
  }
  return stats;
}

void RenderFrameSystem::run(frame::Context<RenderFrameSystem>& ctx) {
  SPATIAL_ASSERT(sink != nullptr, "render.frame has no sink");
  const RenderSettings& settings = ctx.resource<const RenderSettings>();
  RenderedFrame& out = ctx.resource<RenderedFrame>();
  auto stats = sink->draw(ctx.resource<SceneGeometry>().store, ctx.resource<const RenderViews>().views, settings,
                          settings.keep_image ? &out.image : nullptr);
  if (!stats) {
    out.error = stats.error().message;
    return;
  }
  out.error.clear();
  out.stats = *stats;
  ++out.frames;
}

void install_renderer(frame::FrameGraphBuilder& graph, frame::Resources& resources, FrameSink& sink) {
  install_render_prep(graph, resources);
  if (!resources.has<RenderSettings>()) resources.emplace<RenderSettings>();
  if (!resources.has<RenderedFrame>()) resources.emplace<RenderedFrame>();
  RenderFrameSystem system;
  system.sink = &sink;
  graph.add(system);
}

}  // namespace spatial::render
