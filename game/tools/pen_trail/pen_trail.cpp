#include "game/tools/pen_trail/pen_trail.h"

#include <glm/geometric.hpp>

#include "game/core/tool_registry.h"

namespace spatial::tools::pen_trail {

void PenTrailSpawnSystem::run(frame::Context<PenTrailSpawnSystem>& ctx) {
  const input::PenState& pen = ctx.resource<const input::PenState>();
  const PenTrailSettings& settings = ctx.resource<const PenTrailSettings>();
  if (!pen.tracked || !pen.pressed(input::kPenPrimary)) {
    has_last_ = false;  // a new press starts a new trail
    return;
  }
  if (has_last_ && glm::distance(pen.position_mm, last_mm_) < settings.spacing_mm) return;
  const auto point = ctx.create();
  ctx.emplace(point, TrailPoint{pen.position_mm, ctx.frame().time_s, 1.0});
  last_mm_ = pen.position_mm;
  has_last_ = true;
}

void PenTrailFadeSystem::run(frame::Context<PenTrailFadeSystem>& ctx) {
  const PenTrailSettings& settings = ctx.resource<const PenTrailSettings>();
  const double now = ctx.frame().time_s;
  ctx.view<TrailPoint>().each([&](ecs::Entity e, TrailPoint& p) {
    const double age = now - p.born_s;
    if (age >= settings.lifetime_s) {
      ctx.destroy(e);  // applied at the end of the modeling phase
    } else {
      p.intensity = 1.0 - age / settings.lifetime_s;
    }
  });
}

void install_pen_trail(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  if (!resources.has<PenTrailSettings>()) resources.emplace<PenTrailSettings>();
  graph.add(PenTrailSpawnSystem{});
  graph.add(PenTrailFadeSystem{});
}

SPATIAL_REGISTER_TOOL("pen_trail", "example tool: a fading trail of points behind the pressed pen", install_pen_trail)

}  // namespace spatial::tools::pen_trail
