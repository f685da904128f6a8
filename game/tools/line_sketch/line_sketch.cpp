#include "game/tools/line_sketch/line_sketch.h"

#include <glm/geometric.hpp>

#include "engine/geom/tessellate.h"
#include "game/core/tool_registry.h"
#include "game/workbench/guides.h"

namespace spatial::tools::line_sketch {

void LineSketchSystem::run(frame::Context<LineSketchSystem>& ctx) {
  const input::PenState& pen = ctx.resource<const input::PenState>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const bool down = workbench::drawing_with(bench, workbench::Tool::Line, pen);
  if (!down) {
    if (drawing_) finish(ctx, bench);
    return;
  }
  if (!drawing_) {
    drawing_ = true;
    entity_made_ = false;
    samples_.clear();
    fitter_.reset();
    auto e = ctx.create();
    ctx.emplace(e, LiveStroke{{}, bench.colour, static_cast<float>(bench.width_mm)});
  }
  // Samples are kept in document coordinates (the workspace may be scaled or turned), the preview in the screen frame.
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  glm::dvec3 at = ws.document_point(pen.position_mm);
  if (bench.snapping) at = workbench::snap_to_guides(at, bench.snap_mm / ws.scale, ctx.view<const document::Guide>());
  // Repeated positions (a pen held still) add nothing.
  if (samples_.empty() || glm::distance(samples_.back().p, at) > 1e-6)
    samples_.push_back({pen.sample_time_s, at, ws.document_rotation() * pen.orientation});
  fitter_.add_sample(ws.screen_point(at));
  std::vector<glm::vec3> shown;
  if (fitter_.has_curve()) {
    for (const auto& p : geom::tessellate(fitter_.curve(), {.chord = 0.2}).points) shown.emplace_back(p);
  } else {
    for (const Sample& s : samples_) shown.emplace_back(ws.screen_point(s.p));
  }
  ctx.view<LiveStroke>().each([&](LiveStroke& live) { live.shown_mm = shown; });
}

void LineSketchSystem::finish(frame::Context<LineSketchSystem>& ctx, const workbench::Workbench& bench) {
  drawing_ = false;
  ctx.view<LiveStroke>().each([&](ecs::Entity e, LiveStroke&) { ctx.destroy(e); });
  if (samples_.size() < 2) return;  // a click, not a line
  auto samples_json = [&]() {
    nlohmann::json rows = nlohmann::json::array();
    for (const Sample& s : samples_) rows.push_back({s.t, s.p.x, s.p.y, s.p.z, s.q.w, s.q.x, s.q.y, s.q.z});
    return rows;
  };
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  nlohmann::json params = workbench::style_params(bench, ws.scale);  // the chosen width as seen now
  params["tolerance_mm"] = bench.fit_tolerance_mm / ws.scale;
  params["samples"] = samples_json();
  const std::string key = "line_sketch-" + std::to_string(++strokes_);
  auto& queue = ctx.resource<Outbox>();
  // With mirror on, the Session adds the linked twin (object.mirror) in the same undo step.
  queue.push("stroke.draw", params, key, samples_.back().t, bench.mirror);
}

namespace {
void show_live_stroke(workbench::PreviewContext& p) {
  p.view<LiveStroke>().each([&](ecs::Entity e, const LiveStroke& s) {
    render::LineDrawable line;
    line.points_mm = s.shown_mm;
    line.color = s.colour;
    line.width_mm = s.width_mm;
    p.line(e, std::move(line));
  });
}
}  // namespace

void install_line_sketch(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, Outbox, input::PenState, workbench::Workspace>(resources);
  graph.add(LineSketchSystem{});
}

}  // namespace spatial::tools::line_sketch

SPATIAL_REGISTER_TOOL("line_sketch", "Rough Sketch: draw 3D lines with the pen", spatial::tools::line_sketch::install_line_sketch)
SPATIAL_REGISTER_OUTBOX("line_sketch", spatial::tools::line_sketch::Outbox)
SPATIAL_REGISTER_PREVIEW("line_sketch", spatial::tools::line_sketch::LiveStroke, spatial::tools::line_sketch::show_live_stroke)
