#include "game/tools/line_sketch/line_sketch.h"

#include <algorithm>
#include <glm/geometric.hpp>

#include "engine/core/assert.h"
#include "engine/geom/tessellate.h"
#include "game/core/tool_registry.h"
#include "game/workbench/guides.h"

namespace spatial::tools::line_sketch {

geom::NurbsCurve span_curve(const geom::NurbsCurve& c, int k) {
  const int p = c.degree;
  SPATIAL_ASSERT(k >= 0 && k < span_count(c), "span_curve: span " + std::to_string(k) + " of a curve of " +
                                                  std::to_string(span_count(c)) + " spans");
  geom::NurbsCurve out;
  out.degree = p;
  const auto first = static_cast<std::size_t>(k);
  out.knots.assign(c.knots.begin() + static_cast<std::ptrdiff_t>(first),
                   c.knots.begin() + static_cast<std::ptrdiff_t>(first + 2 * static_cast<std::size_t>(p) + 2));
  out.points.assign(c.points.begin() + static_cast<std::ptrdiff_t>(first),
                    c.points.begin() + static_cast<std::ptrdiff_t>(first + static_cast<std::size_t>(p) + 1));
  if (c.rational())
    out.weights.assign(c.weights.begin() + static_cast<std::ptrdiff_t>(first),
                       c.weights.begin() + static_cast<std::ptrdiff_t>(first + static_cast<std::size_t>(p) + 1));
  return out;
}

int span_count(const geom::NurbsCurve& c) { return static_cast<int>(c.knots.size()) - 2 * c.degree - 1; }

namespace {
constexpr geom::TessellationTolerance kPreviewTolerance{.chord = 0.2};

// Appends span k's points; the first one only when `with_start` (it is the previous span's last).
void append_span(const geom::NurbsCurve& c, int k, bool with_start, std::vector<glm::vec3>& out) {
  const geom::Polyline line = geom::tessellate(span_curve(c, k), kPreviewTolerance);
  for (std::size_t i = with_start ? 0 : 1; i < line.points.size(); ++i) out.emplace_back(line.points[i]);
}
}  // namespace

std::vector<glm::vec3> LineSketchSystem::update_preview(frame::Context<LineSketchSystem>& ctx,
                                                        std::size_t& spans_tessellated) {
  const geom::NurbsCurve& c = fitter_.curve();
  const int spans = span_count(c);
  // Span k depends on control points k..k+degree: final once they are all frozen (never the last span).
  const int final_limit = std::clamp(fitter_.frozen_control_points() - c.degree, 0, spans - 1);
  for (int k = static_cast<int>(final_spans_); k < final_limit; ++k, ++spans_tessellated)
    append_span(c, k, final_.empty(), final_);
  final_spans_ = std::max(final_spans_, static_cast<std::size_t>(final_limit));
  if (final_.size() >= kPartPoints) {
    // final_ ends on the next span's first point: the next part starts there too.
    ctx.emplace(ctx.create(), LiveStrokePart{final_, colour_, width_mm_, false});
    final_.erase(final_.begin(), final_.end() - 1);
    parts_unshown_ = true;
  }
  tail_.clear();
  for (int k = static_cast<int>(final_spans_); k < spans; ++k, ++spans_tessellated)
    append_span(c, k, final_.empty() && tail_.empty(), tail_);
  std::vector<glm::vec3> shown;
  shown.reserve(final_.size() + tail_.size());
  shown.insert(shown.end(), final_.begin(), final_.end());
  shown.insert(shown.end(), tail_.begin(), tail_.end());
  return shown;
}

void LineSketchSystem::run(frame::Context<LineSketchSystem>& ctx) {
  const input::PenState& pen = ctx.resource<const input::PenState>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const bool down = workbench::drawing_with(bench, "line", pen);
  if (!down) {
    if (drawing_) finish(ctx, bench);
    refused_press_ = false;
    return;
  }
  if (refused_press_) return;
  if (!drawing_) {
    // Nothing drawn on a layer the designer cannot see or may not change: say why, once per press.
    if (const std::string why = workbench::drawing_refusal(bench, ctx.resource<const workbench::LayerState>());
        !why.empty()) {
      refused_press_ = true;
      ctx.resource<Outbox>().notify(why);
      return;
    }
    drawing_ = true;
    samples_.clear();
    fitter_.reset();
    final_spans_ = 0;
    final_.clear();
    tail_.clear();
    colour_ = bench.colour;
    width_mm_ = static_cast<float>(bench.width_mm);
    ctx.emplace(ctx.create(), LiveStroke{{}, colour_, width_mm_, 0});
  }
  // The parts made last frame have their drawables now (workbench.previews ran after this system).
  if (parts_unshown_) {
    ctx.view<LiveStrokePart>().each([](LiveStrokePart& part) { part.shown = true; });
    parts_unshown_ = false;
  }
  // Samples are kept in document coordinates (the workspace may be scaled or turned), the preview in the screen frame.
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  glm::dvec3 at = ws.document_point(pen.position_mm);
  if (bench.snapping) at = workbench::snap_to_guides(at, bench.snap_mm / ws.scale, ctx.view<const document::Guide>());
  // Repeated positions (a pen held still) add nothing.
  if (samples_.empty() || glm::distance(samples_.back().p, at) > 1e-6)
    samples_.push_back({pen.sample_time_s, at, ws.document_rotation() * pen.orientation});
  // A sample the fitter refuses (too close to the last one) changes nothing shown.
  if (!fitter_.add_sample(ws.screen_point(at))) {
    ctx.view<LiveStroke>().each([&](LiveStroke& live) { live.spans_tessellated = 0; });
    return;
  }
  std::size_t spans_tessellated = 0;
  std::vector<glm::vec3> shown;
  if (fitter_.has_curve()) {
    shown = update_preview(ctx, spans_tessellated);
  } else {
    for (const geom::Vec3& p : fitter_.samples()) shown.emplace_back(p);
  }
  ctx.view<LiveStroke>().each([&](LiveStroke& live) {
    live.shown_mm = std::move(shown);
    live.spans_tessellated = spans_tessellated;
  });
}

void LineSketchSystem::finish(frame::Context<LineSketchSystem>& ctx, const workbench::Workbench& bench) {
  drawing_ = false;
  ctx.view<LiveStroke>().each([&](ecs::Entity e, LiveStroke&) { ctx.destroy(e); });
  ctx.view<LiveStrokePart>().each([&](ecs::Entity e, LiveStrokePart&) { ctx.destroy(e); });
  parts_unshown_ = false;
  if (samples_.size() < 2) return;  // a click, not a line
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  document::StrokeDraw stroke;  // typed: game/document/drawing_commands.h
  workbench::apply_style(bench, ws.scale, stroke);  // the chosen width as seen now
  stroke.tolerance_mm = bench.fit_tolerance_mm / ws.scale;
  stroke.samples.reserve(samples_.size());
  for (const Sample& s : samples_) stroke.samples.push_back({s.t, s.p, s.q});
  const std::string key = "line_sketch-" + std::to_string(++strokes_);
  auto& queue = ctx.resource<Outbox>();
  // With mirror on, the Session adds the linked twin (object.mirror) in the same undo step.
  queue.submit(stroke, samples_.back().t, bench.mirror, key);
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
// A part's drawable is made once, in the frame the part appears; later frames leave it alone.
void show_live_stroke_parts(workbench::PreviewContext& p) {
  p.view<LiveStrokePart>().each([&](ecs::Entity e, const LiveStrokePart& part) {
    if (part.shown) return;
    render::LineDrawable line;
    line.points_mm = part.points_mm;
    line.color = part.colour;
    line.width_mm = part.width_mm;
    p.line(e, std::move(line));
  });
}
}  // namespace

void install_line_sketch(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, Outbox, input::PenState, workbench::Workspace,
                              workbench::LayerState>(resources);
  graph.add(LineSketchSystem{});
}

}  // namespace spatial::tools::line_sketch

SPATIAL_REGISTER_TOOL("line_sketch", "Rough Sketch: draw 3D lines with the pen",
                      spatial::tools::line_sketch::install_line_sketch)
SPATIAL_REGISTER_OUTBOX("line_sketch", spatial::tools::line_sketch::Outbox)
SPATIAL_REGISTER_PREVIEW("line_sketch", spatial::tools::line_sketch::LiveStroke,
                         spatial::tools::line_sketch::show_live_stroke)
SPATIAL_REGISTER_PREVIEW("line_sketch.parts", spatial::tools::line_sketch::LiveStrokePart,
                         spatial::tools::line_sketch::show_live_stroke_parts)
SPATIAL_REGISTER_PEN_TOOL({.id = "line",
                           .label = "LINE",
                           .summary = "free 3D lines: tracker samples interpolated by B-splines",
                           .mode = spatial::workbench::Mode::RoughSketch,
                           .role = spatial::workbench::PenRole::Draws,
                           .menu_order = 10,
                           .key = '1',
                           .glyph = {},  // the menu's own glyph (tools/menu/menu_glyphs.cpp)
                           .cancel = nullptr})
