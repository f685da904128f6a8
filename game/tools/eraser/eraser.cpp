#include "game/tools/eraser/eraser.h"

#include <glm/geometric.hpp>

#include "game/core/tool_registry.h"
#include "game/workbench/guides.h"

namespace spatial::tools::eraser {

SampleRun touched_run(const std::vector<document::PenSample>& samples, const glm::dvec3& tip, double radius) {
  SampleRun run;
  // A sample is touched when it, or a segment to a neighbour, passes within the radius (so the
  // eraser cannot slip between the samples of a fast, sparse stroke).
  auto segment_hit = [&](std::size_t a, std::size_t b) {
    return glm::distance(workbench::closest_on_segment(tip, samples[a].position, samples[b].position), tip) <= radius;
  };
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const bool hit = glm::distance(samples[i].position, tip) <= radius || (i > 0 && segment_hit(i - 1, i)) ||
                     (i + 1 < samples.size() && segment_hit(i, i + 1));
    if (hit && !run.found) {
      run.found = true;
      run.from = run.to = i;
    } else if (hit) {
      run.to = i;
    } else if (run.found) {
      break;
    }
  }
  return run;
}

void EraserSystem::run(frame::Context<EraserSystem>& ctx) {
  const input::PenState& pen = ctx.resource<const input::PenState>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  // The cursor shows whenever the eraser is chosen and the pen tracked.
  const bool shown = workbench::tool_chosen(bench, "eraser") && pen.tracked;
  if (!cursor_made_) {
    ctx.emplace(ctx.create(), EraserCursor{});
    cursor_made_ = true;
  }
  ctx.view<EraserCursor>().each([&](EraserCursor& c) {
    c.visible = shown;
    c.position_mm = glm::vec3(pen.position_mm);
    c.radius_mm = static_cast<float>(bench.eraser_radius_mm);
  });
  const bool down = workbench::drawing_with(bench, "eraser", pen);
  if (!down) {
    rubbing_ = false;
    return;
  }
  if (!rubbing_) {
    rubbing_ = true;
    ++rubs_;
  }
  auto& queue = ctx.resource<Outbox>();
  const std::string key = "eraser-" + std::to_string(rubs_);
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  const glm::dvec3 tip = ws.document_point(pen.position_mm);  // the document's samples are in its coordinates
  const double radius = bench.eraser_radius_mm / ws.scale;
  // What the designer cannot see or may not change is out of the eraser's reach.
  const workbench::LayerState& layers = ctx.resource<const workbench::LayerState>();
  // Strokes and ribbons alike: the touched run of samples, by `<kind>.erase_part`.
  auto rub = [&](const char* kind) {
    return [&, kind](ecs::Entity e, const auto& shape, const document::DocObject& object) {
      if (const auto* ref = ctx.try_get<const document::LayerRef>(e); ref && !layers.editable(ref->layer)) return;
      const SampleRun run = touched_run(shape.samples, tip, radius);
      if (!run.found) return;
      queue.push(std::string(kind) + ".erase_part", {{kind, object.id}, {"from", run.from}, {"to", run.to}}, key,
                 pen.sample_time_s);
    };
  };
  ctx.view<const document::Stroke, const document::DocObject>().each(rub("stroke"));
  ctx.view<const document::Ribbon, const document::DocObject>().each(rub("ribbon"));
}

namespace {
void show_cursor(workbench::PreviewContext& p) {
  p.view<EraserCursor>().each([&](ecs::Entity e, const EraserCursor& c) {
    render::PointsDrawable disc;
    disc.points_mm = {c.position_mm};
    disc.diameter_mm = 2.0f * c.radius_mm;
    disc.color = {0.95f, 0.55f, 0.6f, 0.45f};
    disc.layer = render::DrawLayer::Transparent;
    disc.visible = c.visible;
    p.points(e, std::move(disc));
  });
}
}  // namespace

void install_eraser(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, Outbox, input::PenState, workbench::Workspace,
                              workbench::LayerState>(resources);
  graph.add(EraserSystem{});
}

}  // namespace spatial::tools::eraser

SPATIAL_REGISTER_TOOL("eraser", "Rough Sketch: rub out the touched part of strokes", spatial::tools::eraser::install_eraser)
SPATIAL_REGISTER_OUTBOX("eraser", spatial::tools::eraser::Outbox)
SPATIAL_REGISTER_PREVIEW("eraser", spatial::tools::eraser::EraserCursor, spatial::tools::eraser::show_cursor)
SPATIAL_REGISTER_PEN_TOOL({.id = "eraser",
                           .label = "ERASE",
                           .summary = "rubs out the part of strokes and ribbons it touches",
                           .mode = spatial::workbench::Mode::RoughSketch,
                           .role = spatial::workbench::PenRole::Erases,
                           .menu_order = 30,
                           .key = '3',
                           .glyph = {},  // the menu's own glyph (tools/menu/menu_glyphs.cpp)
                           .cancel = nullptr})
