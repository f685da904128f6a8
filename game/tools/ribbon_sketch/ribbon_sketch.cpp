#include "game/tools/ribbon_sketch/ribbon_sketch.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "engine/geom/subdivision_surface.h"
#include "engine/render/geom_drawables.h"
#include "game/document/ribbon_cage.h"
#include "game/core/tool_registry.h"

namespace spatial::tools::ribbon_sketch {

double ribbon_width(const workbench::Workbench& bench, double speed) {
  return std::clamp(bench.ribbon_min_width_mm + std::max(speed, 0.0) * bench.ribbon_width_per_speed_s,
                    bench.ribbon_min_width_mm, bench.ribbon_max_width_mm);
}

void RibbonWidthFilter::reset(double width_mm) {
  recent_.clear();
  travel_ = 0.0;
  stage_ = out_ = width_mm;
}

double RibbonWidthFilter::update(const workbench::Workbench& bench, double t, const glm::dvec3& p) {
  if (recent_.empty()) {
    recent_.emplace_back(t, p);
    return out_;
  }
  const double dt = std::max(t - recent_.back().first, 1e-3);
  travel_ += glm::distance(recent_.back().second, p);
  recent_.emplace_back(t, p);
  // Keep one sample at or before the window's start, so the window is full.
  while (recent_.size() > 2 && t - recent_[1].first >= kSpeedWindowS) {
    travel_ -= glm::distance(recent_[0].second, recent_[1].second);
    recent_.erase(recent_.begin());
  }
  const double span = std::max(t - recent_.front().first, 1e-3);
  const double speed = std::max(travel_, 0.0) / span;
  const double alpha = 1.0 - std::exp(-dt / kWidthLagS);
  stage_ += alpha * (ribbon_width(bench, speed) - stage_);
  out_ += alpha * (stage_ - out_);
  return out_;
}

void RibbonSketchSystem::run(frame::Context<RibbonSketchSystem>& ctx) {
  const input::PenState& pen = ctx.resource<const input::PenState>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const bool down = workbench::drawing_with(bench, workbench::Tool::Ribbon, pen);
  if (!down) {
    if (drawing_) finish(ctx, bench);
    return;
  }
  if (!drawing_) {
    drawing_ = true;
    samples_.clear();
    width_.reset(bench.ribbon_min_width_mm);
    ctx.emplace(ctx.create(), LiveRibbon{{}, {}, bench.colour});
  }
  if (!samples_.empty() && glm::distance(last_screen_, pen.position_mm) < 0.5) return;  // held still
  const double width = width_.update(bench, pen.sample_time_s, pen.position_mm);
  // Stored in document coordinates; the preview (below) in the screen frame.
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  samples_.push_back({pen.sample_time_s, ws.document_point(pen.position_mm), ws.document_rotation() * pen.orientation,
                      width / ws.scale});
  last_screen_ = pen.position_mm;
  ctx.view<LiveRibbon>().each([&](LiveRibbon& live) {
    live.samples.push_back({pen.sample_time_s, pen.position_mm, pen.orientation});
    live.widths_mm.push_back(width);
  });
}

void RibbonSketchSystem::finish(frame::Context<RibbonSketchSystem>& ctx, const workbench::Workbench& bench) {
  drawing_ = false;
  ctx.view<LiveRibbon>().each([&](ecs::Entity e, LiveRibbon&) { ctx.destroy(e); });
  if (samples_.size() < 2) return;
  auto params = [&] {
    nlohmann::json params = workbench::style_params(bench, ctx.resource<const workbench::Workspace>().scale);
    nlohmann::json rows = nlohmann::json::array(), widths = nlohmann::json::array();
    for (const Sample& s : samples_) {
      rows.push_back({s.t, s.p.x, s.p.y, s.p.z, s.q.w, s.q.x, s.q.y, s.q.z});
      widths.push_back(s.width);
    }
    params["samples"] = rows;
    params["widths_mm"] = widths;
    return params;
  };
  const std::string key = "ribbon_sketch-" + std::to_string(++ribbons_);
  auto& out = ctx.resource<Outbox>();
  out.push("ribbon.draw", params(), key, samples_.back().t, bench.mirror);  // the Session adds the twin
}

namespace {
void show_live_ribbon(workbench::PreviewContext& p) {
  p.view<LiveRibbon>().each([&](ecs::Entity e, const LiveRibbon& r) {
    // Drawn as it will be stored: the limit surface (OpenSubdiv) of the same two-row cage.
    const std::size_t n = r.samples.size();
    render::MeshDrawable mesh;
    if (n >= 2) {
      auto sub = geom::SubdivisionSurface::create(
          geom::grid_cage(2, static_cast<int>(n), document::ribbon_cage(r.samples, r.widths_mm)));
      if (sub) mesh = render::surface_drawable(sub->tessellate(n > 64 ? 2 : 4), r.colour);
    }
    mesh.color = r.colour;
    mesh.visible = !mesh.positions_mm.empty();
    p.mesh(e, std::move(mesh));
  });
}
}  // namespace

void install_ribbon_sketch(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, Outbox, input::PenState, workbench::Workspace>(resources);
  graph.add(RibbonSketchSystem{});
}

}  // namespace spatial::tools::ribbon_sketch

SPATIAL_REGISTER_TOOL("ribbon_sketch", "Rough Sketch: draw ribbon surfaces (direction from the pen, width from speed)",
                      spatial::tools::ribbon_sketch::install_ribbon_sketch)
SPATIAL_REGISTER_OUTBOX("ribbon_sketch", spatial::tools::ribbon_sketch::Outbox)
SPATIAL_REGISTER_PREVIEW("ribbon_sketch", spatial::tools::ribbon_sketch::LiveRibbon,
                         spatial::tools::ribbon_sketch::show_live_ribbon)
