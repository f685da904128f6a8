#include "game/tools/clean_up_curve/clean_up_curve.h"

#include <algorithm>

#include "game/core/tool_registry.h"
#include "game/workbench/guides.h"

namespace spatial::tools::clean_up_curve {

void CleanUpCurveSystem::run(frame::Context<CleanUpCurveSystem>& ctx) {
  if (!entity_made_) {
    ctx.emplace(ctx.create(), CurveDraft{});
    entity_made_ = true;
  }
  const workbench::PenClick& click = ctx.resource<const workbench::PenClick>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  using game::SwitchAction;
  if (click.action == SwitchAction::None) return;
  // With snapping on, a point lands on a curve's end first (to join curves), else on a guide.
  const double snap = bench.snap_mm / ctx.resource<const workbench::Workspace>().scale;
  glm::dvec3 at = click.position_mm;
  if (bench.snapping) {
    if (auto end = workbench::snap_to_curve_ends(at, snap, ctx.view<const document::Curve>()))
      at = *end;
    else
      at = workbench::snap_to_guides(at, snap, ctx.view<const document::Guide>());
  }
  ctx.view<CurveDraft>().each([&](CurveDraft& draft) {
    switch (click.action) {
      case SwitchAction::StartedCurve: draft.points_mm = {at}; break;
      case SwitchAction::AddedCurvePoint: draft.points_mm.push_back(at); break;
      case SwitchAction::FinishedCurve: {
        // The double-click's second click lands on the last point: it adds none.
        if (draft.points_mm.size() >= 2) {
          nlohmann::json params = workbench::style_params(bench, ctx.resource<const workbench::Workspace>().scale);
          nlohmann::json points = nlohmann::json::array();
          for (const glm::dvec3& p : draft.points_mm) points.push_back({p.x, p.y, p.z});
          params["points"] = points;
          params["degree"] = std::min<int>(3, static_cast<int>(draft.points_mm.size()) - 1);
          ctx.resource<Outbox>().push("curve.create", params, "", click.time_s, bench.mirror);
          ++curves_;
        }
        draft.points_mm.clear();
        break;
      }
      default: draft.points_mm.clear(); break;  // mode toggled, object selected, ...
    }
  });
}

namespace {
void show_draft(workbench::PreviewContext& p) {
  p.view<CurveDraft>().each([&](ecs::Entity e, const CurveDraft& d) {
    render::PointsDrawable points;
    for (const glm::dvec3& q : d.points_mm) points.points_mm.emplace_back(q);
    points.color = {0.1f, 0.45f, 0.95f, 1.0f};
    points.diameter_mm = 6.0f;
    points.visible = !d.points_mm.empty();
    p.points(e, points);
    render::LineDrawable line;
    line.points_mm = points.points_mm;
    line.color = {0.1f, 0.45f, 0.95f, 0.6f};
    line.width_mm = 1.0f;
    line.flat = true;
    line.layer = render::DrawLayer::Transparent;
    line.visible = d.points_mm.size() >= 2;
    p.line(e, line);
  });
}
}  // namespace

void install_clean_up_curve(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, workbench::PenClick, Outbox, workbench::Workspace>(resources);
  graph.add(CleanUpCurveSystem{});
}

}  // namespace spatial::tools::clean_up_curve

SPATIAL_REGISTER_TOOL("clean_up_curve", "Clean Up: click passage points, double-click for a NURBS curve",
                      spatial::tools::clean_up_curve::install_clean_up_curve)
SPATIAL_REGISTER_OUTBOX("clean_up_curve", spatial::tools::clean_up_curve::Outbox)
SPATIAL_REGISTER_PREVIEW("clean_up_curve", spatial::tools::clean_up_curve::CurveDraft,
                         spatial::tools::clean_up_curve::show_draft)
