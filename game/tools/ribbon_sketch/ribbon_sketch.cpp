#include "game/tools/ribbon_sketch/ribbon_sketch.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "engine/geom/subdivision_surface.h"
#include "game/core/tool_registry.h"
#include "game/document/ribbon_cage.h"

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

namespace {

// Face `face` of `surface` tessellated as SubdivisionSurface::tessellate does, appended to `out`.
template <class Mesh>
void append_face(const geom::SubdivisionSurface& surface, int face, Mesh& out) {
  const int per = kRibbonSegments + 1;
  const auto base = static_cast<std::uint32_t>(out.positions_mm.size());
  for (int a = 0; a < per; ++a)
    for (int b = 0; b < per; ++b) {
      const auto p =
          surface.evaluate(face, static_cast<double>(a) / kRibbonSegments, static_cast<double>(b) / kRibbonSegments);
      const glm::dvec3 n = glm::cross(p.du, p.dv);
      out.positions_mm.emplace_back(p.point);
      out.normals.emplace_back(glm::length(n) > 0.0 ? glm::normalize(n) : glm::dvec3(0.0));
    }
  for (int a = 0; a < kRibbonSegments; ++a)
    for (int b = 0; b < kRibbonSegments; ++b) {
      const std::uint32_t v00 = base + static_cast<std::uint32_t>(a * per + b);
      const std::uint32_t v10 = v00 + static_cast<std::uint32_t>(per), v01 = v00 + 1, v11 = v10 + 1;
      out.indices.insert(out.indices.end(), {v00, v10, v11, v00, v11, v01});
    }
}

}  // namespace

void RibbonSketchSystem::update_preview(frame::Context<RibbonSketchSystem>& ctx, LiveRibbon& live) {
  live.positions_mm.clear();
  live.normals.clear();
  live.indices.clear();
  live.faces_evaluated = 0;
  const std::size_t n = shown_.size();
  if (n < 2) return;
  // The cage window: from kRibbonMarginFaces columns before the first face
  // not final yet, to the end. ribbon_cage is run from one column earlier
  // still, so the window's columns have the same tangents as the whole cage's;
  // its start keeps no memory of the columns before, so its across
  // directions are flipped to agree with the final columns where they differ.
  const std::size_t lo =
      final_faces_ > static_cast<std::size_t>(kRibbonMarginFaces) ? final_faces_ - kRibbonMarginFaces : 0;
  const std::size_t from = lo > 0 ? lo - 1 : 0;
  const std::vector<document::PenSample> window(shown_.begin() + static_cast<std::ptrdiff_t>(from), shown_.end());
  const std::vector<double> widths(shown_widths_.begin() + static_cast<std::ptrdiff_t>(from), shown_widths_.end());
  std::vector<geom::Vec3> cage = document::ribbon_cage(window, widths);
  const std::size_t m = window.size();
  auto left = [&](std::size_t column) -> geom::Vec3& { return cage[column - from]; };
  auto right = [&](std::size_t column) -> geom::Vec3& { return cage[m + column - from]; };
  if (lo < columns_.size() && glm::dot(right(lo) - left(lo), columns_[lo].right - columns_[lo].left) < 0.0)
    for (std::size_t k = 0; k < m; ++k) std::swap(cage[k], cage[m + k]);
  // Every column but the last is final: keep each once, and use the kept ones.
  for (std::size_t c = columns_.size(); c + 1 < n; ++c) columns_.push_back({left(c), right(c)});
  std::vector<geom::Vec3> points;
  points.reserve(2 * (n - lo));
  for (std::size_t c = lo; c < n; ++c) points.push_back(c + 1 < n ? columns_[c].left : left(c));
  for (std::size_t c = lo; c < n; ++c) points.push_back(c + 1 < n ? columns_[c].right : right(c));
  auto surface = geom::SubdivisionSurface::create(geom::grid_cage(2, static_cast<int>(n - lo), std::move(points)));
  if (!surface) return;  // a degenerate start (the pen not moved yet): nothing to show
  const std::size_t faces = n - 1;
  // Faces this far from the end no longer change.
  const std::size_t final_end = faces > static_cast<std::size_t>(kRibbonTailFaces) ? faces - kRibbonTailFaces : 0;
  for (std::size_t f = final_faces_; f < final_end; ++f, ++live.faces_evaluated) {
    append_face(*surface, static_cast<int>(f - lo), final_);
    ++final_count_;
  }
  final_faces_ = std::max(final_faces_, final_end);
  if (final_count_ >= kRibbonPartFaces) {
    final_.colour = colour_;
    ctx.emplace(ctx.create(), std::move(final_));
    final_ = {};
    final_count_ = 0;
    parts_unshown_ = true;
  }
  // What is final but not in a part yet, then the changing faces.
  live.positions_mm = final_.positions_mm;
  live.normals = final_.normals;
  live.indices = final_.indices;
  for (std::size_t f = final_faces_; f < faces; ++f, ++live.faces_evaluated)
    append_face(*surface, static_cast<int>(f - lo), live);
}

void RibbonSketchSystem::run(frame::Context<RibbonSketchSystem>& ctx) {
  const input::PenState& pen = ctx.resource<const input::PenState>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const bool down = workbench::drawing_with(bench, "ribbon", pen);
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
    shown_.clear();
    shown_widths_.clear();
    columns_.clear();
    final_faces_ = final_count_ = 0;
    final_ = {};
    colour_ = bench.colour;
    width_.reset(bench.ribbon_min_width_mm);
    ctx.emplace(ctx.create(), LiveRibbon{{}, {}, {}, bench.colour, 0});
  }
  // The parts made last frame have their drawables now (workbench.previews ran after this system).
  if (parts_unshown_) {
    ctx.view<LiveRibbonPart>().each([](LiveRibbonPart& part) { part.shown = true; });
    parts_unshown_ = false;
  }
  if (!samples_.empty() && glm::distance(last_screen_, pen.position_mm) < 0.5) {  // held still
    ctx.view<LiveRibbon>().each([](LiveRibbon& live) { live.faces_evaluated = 0; });
    return;
  }
  const double width = width_.update(bench, pen.sample_time_s, pen.position_mm);
  // Stored in document coordinates; the preview in the screen frame.
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  samples_.push_back({pen.sample_time_s, ws.document_point(pen.position_mm), ws.document_rotation() * pen.orientation,
                      width / ws.scale});
  last_screen_ = pen.position_mm;
  shown_.push_back({pen.sample_time_s, pen.position_mm, pen.orientation});
  shown_widths_.push_back(width);
  ctx.view<LiveRibbon>().each([&](LiveRibbon& live) {
    update_preview(ctx, live);
    live.colour = colour_;
  });
}

void RibbonSketchSystem::finish(frame::Context<RibbonSketchSystem>& ctx, const workbench::Workbench& bench) {
  drawing_ = false;
  ctx.view<LiveRibbon>().each([&](ecs::Entity e, LiveRibbon&) { ctx.destroy(e); });
  ctx.view<LiveRibbonPart>().each([&](ecs::Entity e, LiveRibbonPart&) { ctx.destroy(e); });
  parts_unshown_ = false;
  if (samples_.size() < 2) return;
  document::RibbonDraw ribbon;  // typed: game/document/drawing_commands.h
  workbench::apply_style(bench, ctx.resource<const workbench::Workspace>().scale, ribbon);
  for (const Sample& s : samples_) {
    ribbon.samples.push_back({s.t, s.p, s.q});
    ribbon.widths_mm.push_back(s.width);
  }
  const std::string key = "ribbon_sketch-" + std::to_string(++ribbons_);
  auto& out = ctx.resource<Outbox>();
  out.submit(ribbon, samples_.back().t, bench.mirror, key);  // the Session adds the twin
}

namespace {
template <class Shown>
render::MeshDrawable ribbon_mesh(const Shown& r) {
  render::MeshDrawable mesh;
  mesh.positions_mm = r.positions_mm;
  mesh.normals = r.normals;
  mesh.indices = r.indices;
  mesh.color = r.colour;
  mesh.visible = !mesh.indices.empty();
  return mesh;
}
void show_live_ribbon(workbench::PreviewContext& p) {
  p.view<LiveRibbon>().each([&](ecs::Entity e, const LiveRibbon& r) { p.mesh(e, ribbon_mesh(r)); });
}
// A part's drawable is made once, in the frame the part appears; later frames leave it alone.
void show_live_ribbon_parts(workbench::PreviewContext& p) {
  p.view<LiveRibbonPart>().each([&](ecs::Entity e, const LiveRibbonPart& r) {
    if (!r.shown) p.mesh(e, ribbon_mesh(r));
  });
}
}  // namespace

void install_ribbon_sketch(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, Outbox, input::PenState, workbench::Workspace,
                              workbench::LayerState>(resources);
  graph.add(RibbonSketchSystem{});
}

}  // namespace spatial::tools::ribbon_sketch

SPATIAL_REGISTER_TOOL("ribbon_sketch", "Rough Sketch: draw ribbon surfaces (direction from the pen, width from speed)",
                      spatial::tools::ribbon_sketch::install_ribbon_sketch)
SPATIAL_REGISTER_OUTBOX("ribbon_sketch", spatial::tools::ribbon_sketch::Outbox)
SPATIAL_REGISTER_PREVIEW("ribbon_sketch", spatial::tools::ribbon_sketch::LiveRibbon,
                         spatial::tools::ribbon_sketch::show_live_ribbon)
SPATIAL_REGISTER_PREVIEW("ribbon_sketch.parts", spatial::tools::ribbon_sketch::LiveRibbonPart,
                         spatial::tools::ribbon_sketch::show_live_ribbon_parts)
SPATIAL_REGISTER_PEN_TOOL({.id = "ribbon",
                           .label = "RIBBON",
                           .summary = "surface-sketch ribbons: direction from the pen, width from its speed",
                           .mode = spatial::workbench::Mode::RoughSketch,
                           .role = spatial::workbench::PenRole::Draws,
                           .menu_order = 20,
                           .key = '2',
                           .glyph = {},  // the menu's own glyph (tools/menu/menu_glyphs.cpp)
                           .cancel = nullptr})
