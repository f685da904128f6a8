#include "game/tools/pen_cursor/pen_cursor.h"

#include <algorithm>
#include <cmath>

#include "game/core/tool_registry.h"

namespace spatial::tools::pen_cursor {

void PenCursorSystem::run(frame::Context<PenCursorSystem>& ctx) {
  if (!made_) {
    ctx.emplace(ctx.create(), PenCursor{});
    made_ = true;
  }
  const input::PenState& pen = ctx.resource<const input::PenState>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const bool erasing = workbench::tool_chosen(bench, "eraser");
  ctx.view<PenCursor>().each([&](PenCursor& c) {
    c.visible = pen.tracked && !erasing;
    c.position_mm = glm::vec3(pen.position_mm);
    c.colour = bench.colour;
    // The pencil's width as drawn (the chosen width is what a line looks like now), at least 3 mm.
    c.dot_mm = static_cast<float>(std::max(3.0, bench.width_mm + 1.0));
  });
}

namespace {
void show_cursor(workbench::PreviewContext& p) {
  p.view<PenCursor>().each([&](ecs::Entity e, const PenCursor& c) {
    render::PointsDrawable dot;
    dot.points_mm = {c.position_mm};
    dot.diameter_mm = c.dot_mm;
    dot.color = c.colour;
    dot.visible = c.visible;
    dot.layer = render::DrawLayer::Overlay;  // over the menu, whose icons are drawn on top of the model
    p.points(e, std::move(dot));
    render::LineDrawable ring;  // in the plane of the screen, around the dot
    const float r = 3.0f * c.dot_mm;
    for (int k = 0; k < 16; ++k) {
      const float a = 6.2831853f * static_cast<float>(k) / 16.0f;
      ring.points_mm.push_back(c.position_mm + glm::vec3(0.0f, r * std::cos(a), r * std::sin(a)));
    }
    ring.closed = true;
    ring.width_mm = 0.6f;
    ring.color = {0.95f, 0.6f, 0.1f, 1.0f};
    ring.flat = true;
    ring.visible = c.visible;
    p.line(e, std::move(ring));
  });
}
}  // namespace

void install_pen_cursor(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, input::PenState, workbench::Workspace>(resources);
  graph.add(PenCursorSystem{});
}

}  // namespace spatial::tools::pen_cursor

SPATIAL_REGISTER_TOOL("pen_cursor", "Where the pen's tip is: a dot in the pencil's colour with a ring",
                      spatial::tools::pen_cursor::install_pen_cursor)
SPATIAL_REGISTER_PREVIEW("pen_cursor", spatial::tools::pen_cursor::PenCursor, spatial::tools::pen_cursor::show_cursor)
