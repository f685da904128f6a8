#include "game/tools/clean_up_curve/clean_up_curve.h"

#include <algorithm>

#include "game/core/tool_registry.h"
#include "game/workbench/guides.h"

namespace spatial::tools::clean_up_curve {

namespace {
std::string points_text(std::size_t n) { return std::to_string(n) + (n == 1 ? " point" : " points"); }
}  // namespace

void CleanUpCurveSystem::run(frame::Context<CleanUpCurveSystem>& ctx) {
  if (!entity_made_) {
    ctx.emplace(ctx.create(), DraftPreview{});
    entity_made_ = true;
  }
  const workbench::PenClick& click = ctx.resource<const workbench::PenClick>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  CurveDraft& draft = ctx.resource<CurveDraft>();
  // Leaving Clean Up keeps the curve in progress (and says so); coming back continues it.
  const bool clean_up = bench.mode == workbench::Mode::CleanUp;
  if (clean_up != was_clean_up_ && !draft.points_mm.empty()) {
    draft.kept = !clean_up;
    ctx.resource<Outbox>().notify(clean_up ? "curve in progress: " + points_text(draft.points_mm.size()) +
                                                 ", click to continue it (Esc drops it)"
                                           : "curve in progress kept: " + points_text(draft.points_mm.size()));
  }
  was_clean_up_ = clean_up;
  using game::SwitchAction;
  using Verdict = workbench::CleanUpClick::Curve;
  const Verdict verdict = ctx.resource<const workbench::CleanUpClick>().curve;
  // The other hand's clicks pick objects for the menu (or switch mode, kept above): never curve points.
  const bool point_click = click.action == SwitchAction::StartedCurve ||
                           click.action == SwitchAction::AddedCurvePoint || click.action == SwitchAction::FinishedCurve;
  if (clean_up && !click.aux && verdict != Verdict::NoPoint && (point_click || verdict == Verdict::Point)) {
    // With snapping on, a point lands on a curve's end first (to join curves), else on a guide.
    const double snap = bench.snap_mm / ws.scale;
    glm::dvec3 at = click.position_mm;
    if (bench.snapping) {
      if (auto end = workbench::snap_to_curve_ends(at, snap, ctx.view<const document::Curve>()))
        at = *end;
      else
        at = workbench::snap_to_guides(at, snap, ctx.view<const document::Guide>());
    }
    if (click.action == SwitchAction::FinishedCurve && verdict != Verdict::Point) {
      // The double-click's second click lands on the last point: it adds none.
      if (draft.points_mm.size() >= 2) {
        document::CurveCreate curve;  // typed: game/document/drawing_commands.h
        workbench::apply_style(bench, ws.scale, curve);
        curve.points = draft.points_mm;
        curve.degree = std::min<int>(3, static_cast<int>(draft.points_mm.size()) - 1);
        ctx.resource<Outbox>().submit(curve, click.time_s, bench.mirror);
        ++curves_;
      }
      draft = CurveDraft{};
    } else {
      // A first click on empty space continues a curve kept from before; otherwise it is empty.
      draft.points_mm.push_back(at);
      draft.kept = false;
    }
  }
  ctx.view<DraftPreview>().each([&](DraftPreview& preview) {
    preview.points_mm.clear();
    for (const glm::dvec3& p : draft.points_mm) preview.points_mm.emplace_back(ws.screen_point(p));
    preview.kept = draft.kept;
  });
}

bool cancel_curve_in_progress(frame::Resources& resources) {
  auto* draft = resources.try_get<CurveDraft>();
  if (!draft || draft->points_mm.empty()) return false;
  *draft = CurveDraft{};
  // command_switch still counts the curve: select judges the next click afresh.
  if (auto* shared = resources.try_get<workbench::CleanUpClick>()) shared->switcher_counts_a_curve = true;
  return true;
}

namespace {
void show_draft(workbench::PreviewContext& p) {
  p.view<DraftPreview>().each([&](ecs::Entity e, const DraftPreview& d) {
    const float alpha = d.kept ? 0.45f : 1.0f;  // out of Clean Up: kept, fainter
    render::PointsDrawable points;
    points.points_mm = d.points_mm;
    points.color = {0.1f, 0.45f, 0.95f, alpha};
    points.diameter_mm = 6.0f;
    points.layer = d.kept ? render::DrawLayer::Transparent : render::DrawLayer::Opaque;
    points.visible = !d.points_mm.empty();
    p.points(e, points);
    render::LineDrawable line;
    line.points_mm = points.points_mm;
    line.color = {0.1f, 0.45f, 0.95f, 0.6f * alpha};
    line.width_mm = 1.0f;
    line.flat = true;
    line.layer = render::DrawLayer::Transparent;
    line.visible = d.points_mm.size() >= 2;
    p.line(e, line);
  });
}
}  // namespace

void install_clean_up_curve(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, workbench::PenClick, Outbox, workbench::Workspace, CurveDraft,
                              workbench::CleanUpClick>(resources);
  graph.add(CleanUpCurveSystem{});
}

}  // namespace spatial::tools::clean_up_curve

SPATIAL_REGISTER_TOOL("clean_up_curve", "Clean Up: click passage points, double-click for a NURBS curve",
                      spatial::tools::clean_up_curve::install_clean_up_curve)
SPATIAL_REGISTER_OUTBOX("clean_up_curve", spatial::tools::clean_up_curve::Outbox)
SPATIAL_REGISTER_PREVIEW("clean_up_curve", spatial::tools::clean_up_curve::DraftPreview,
                         spatial::tools::clean_up_curve::show_draft)
