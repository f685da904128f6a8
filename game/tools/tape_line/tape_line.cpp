#include "game/tools/tape_line/tape_line.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "engine/geom/fit.h"
#include "game/core/tool_registry.h"
#include "game/workbench/guides.h"

namespace spatial::tools::tape_line {

namespace {

constexpr int kSamplesPerBend = 32;  // the preview's points along a bent piece

// The points of a bent piece's interpolating curve, as curve.create makes it
// (the same degree and parameterization), or the points themselves.
std::vector<glm::dvec3> bend_samples(const std::vector<glm::dvec3>& points, int degree) {
  std::vector<geom::Vec3> through(points.begin(), points.end());
  auto curve = geom::interpolate(through, {.degree = degree});
  if (!curve) return points;
  std::vector<glm::dvec3> out;
  for (int i = 0; i <= kSamplesPerBend; ++i) out.push_back(geom::evaluate(*curve, double(i) / kSamplesPerBend));
  return out;
}

// The drawn points of a tape's pieces, end to end.
std::vector<glm::dvec3> tape_path(const std::vector<TapePiece>& pieces) {
  std::vector<glm::dvec3> path;
  for (const TapePiece& piece : pieces) {
    const auto points = piece.degree == 1 ? piece.points_mm : bend_samples(piece.points_mm, piece.degree);
    for (const glm::dvec3& p : points)
      if (path.empty() || glm::distance(path.back(), p) > 1e-9) path.push_back(p);
  }
  return path;
}

// The piece with no two consecutive points equal (curve.create refuses those).
std::vector<glm::dvec3> distinct(const std::vector<glm::dvec3>& points) {
  std::vector<glm::dvec3> out;
  for (const glm::dvec3& p : points)
    if (out.empty() || glm::distance(out.back(), p) > 1e-6) out.push_back(p);
  return out;
}

std::vector<glm::vec3> to_screen(const workbench::Workspace& ws, const std::vector<glm::dvec3>& doc) {
  std::vector<glm::vec3> out;
  out.reserve(doc.size());
  for (const glm::dvec3& p : doc) out.emplace_back(ws.screen_point(p));
  return out;
}

}  // namespace

std::vector<TapePiece> tape_pieces(const TapeDraft& draft) {
  std::vector<TapePiece> pieces;
  TapePiece straight;
  auto close_straight = [&] {
    straight.points_mm = distinct(straight.points_mm);
    if (straight.points_mm.size() >= 2) pieces.push_back(straight);
    straight = TapePiece{};
  };
  for (std::size_t i = 0; i + 1 < draft.pins_mm.size(); ++i) {
    const bool bent = i < draft.bends_mm.size() && !draft.bends_mm[i].empty();
    if (!bent) {
      if (straight.points_mm.empty()) straight.points_mm.push_back(draft.pins_mm[i]);
      straight.points_mm.push_back(draft.pins_mm[i + 1]);
      continue;
    }
    close_straight();
    TapePiece bend;
    bend.points_mm.push_back(draft.pins_mm[i]);
    bend.points_mm.insert(bend.points_mm.end(), draft.bends_mm[i].begin(), draft.bends_mm[i].end());
    bend.points_mm.push_back(draft.pins_mm[i + 1]);
    bend.points_mm = distinct(bend.points_mm);
    bend.degree = std::min(3, int(bend.points_mm.size()) - 1);
    if (bend.points_mm.size() >= 2) pieces.push_back(std::move(bend));
  }
  close_straight();
  return pieces;
}

std::vector<glm::dvec3> thin_bend(const glm::dvec3& start, const std::vector<glm::dvec3>& path, const glm::dvec3& end,
                                  double min_gap_mm) {
  if (path.empty()) return {};
  // Arc length along the path (and on to the end).
  std::vector<double> at(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) at[i] = at[i - 1] + glm::distance(path[i - 1], path[i]);
  const double length = at.back() + glm::distance(path.back(), end);
  const std::size_t wanted =
      std::clamp<std::size_t>(std::size_t(length / std::max(4.0 * min_gap_mm, 1e-9)), 1, kMaxBendPoints);
  std::vector<glm::dvec3> kept;
  glm::dvec3 previous = start;
  std::size_t seg = 0;
  for (std::size_t k = 0; k < wanted; ++k) {
    const double s = length * double(k) / double(wanted);
    if (s > at.back()) break;  // on the last stretch to the end: nothing of the path there
    while (seg + 1 < path.size() && at[seg + 1] < s) ++seg;
    glm::dvec3 p = path[seg];
    if (seg + 1 < path.size() && at[seg + 1] > at[seg])
      p = glm::mix(path[seg], path[seg + 1], (s - at[seg]) / (at[seg + 1] - at[seg]));
    if (glm::distance(p, previous) < min_gap_mm || glm::distance(p, end) < min_gap_mm) continue;
    kept.push_back(p);
    previous = p;
  }
  return kept;
}

glm::dvec3 snap_along_axis(const glm::dvec3& from, const glm::dvec3& to) {
  const glm::dvec3 d = to - from;
  const double length = glm::length(d);
  if (length < 1e-9) return to;
  const double cos_tolerance = std::cos(kAxisSnapDeg * 3.14159265358979323846 / 180.0);
  for (int k = 0; k < 3; ++k)
    if (std::abs(d[k]) / length >= cos_tolerance) {
      glm::dvec3 along = from;
      along[k] = to[k];
      return along;
    }
  return to;
}

void TapeLineSystem::run(frame::Context<TapeLineSystem>& ctx) {
  if (!entity_made_) {
    ctx.emplace(ctx.create(), TapePreview{});
    entity_made_ = true;
  }
  const input::PenState& pen = ctx.resource<const input::PenState>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  TapeDraft& draft = ctx.resource<TapeDraft>();
  const bool chosen = workbench::tool_chosen(bench, "tape");
  const bool down = workbench::drawing_with(bench, "tape", pen);
  // A point where the pen is, in document coordinates, on a curve's end or a guide with snapping on.
  auto snapped = [&](const glm::dvec3& screen, bool* moved = nullptr) {
    const glm::dvec3 p = ws.document_point(screen);
    if (!bench.snapping) return p;
    const double radius = bench.snap_mm / ws.scale;
    glm::dvec3 q = p;
    if (auto end = workbench::snap_to_curve_ends(p, radius, ctx.view<const document::Curve>()))
      q = *end;
    else
      q = workbench::snap_to_guides(p, radius, ctx.view<const document::Guide>());
    if (moved) *moved = q != p;
    return q;
  };
  if (down && !was_down_) {  // the press
    was_down_ = true;
    press_ignored_ = false;
    press_screen_mm = pen.position_mm;
    travel_mm_ = 0.0;
    held_path_mm_ = {snapped(pen.position_mm)};
    dropped_at_press_ = draft.dropped;
    const bool double_click = !draft.empty() && pen.sample_time_s - last_click_s_ <= kDoubleClickS &&
                              glm::distance(pen.position_mm, last_click_screen_mm_) <= kDoubleClickMm;
    // A locked or hidden layer: no pin, no end (the tape is kept), and the designer is told why.
    if (const std::string why = workbench::drawing_refusal(bench, ctx.resource<const workbench::LayerState>());
        !why.empty()) {
      ctx.resource<Outbox>().notify(draft.empty() ? why : why + " (the tape is kept)");
      press_ignored_ = true;
    } else if (double_click) {
      finish(ctx, pen.sample_time_s);
      press_ignored_ = true;
    }
  } else if (down && draft.dropped != dropped_at_press_) {  // Esc while held: this press lays nothing
    press_ignored_ = true;
  } else if (down && !press_ignored_) {  // held
    travel_mm_ = std::max(travel_mm_, glm::distance(pen.position_mm, press_screen_mm));
    const glm::dvec3 p = snapped(pen.position_mm);
    if (glm::distance(p, held_path_mm_.back()) * ws.scale >= 1.0) held_path_mm_.push_back(p);
  } else if (!down && was_down_) {  // the release (or the pen lost)
    was_down_ = false;
    if (!press_ignored_) release(ctx, pen);
  }

  // The preview: the tape so far, and the piece the pen is holding.
  ctx.view<TapePreview>().each([&](TapePreview& preview) {
    preview.chosen = chosen;
    preview.colour = bench.colour;
    preview.width_mm = float(bench.width_mm);
    preview.pins_mm = to_screen(ws, draft.pins_mm);
    preview.laid_mm = to_screen(ws, tape_path(tape_pieces(draft)));
    preview.live_mm.clear();
    if (!chosen || !pen.tracked) return;
    const bool bending = was_down_ && !press_ignored_ && travel_mm_ >= kClickTravelMm;
    if (bending) {
      TapeDraft live;
      const glm::dvec3 end = held_path_mm_.back();
      std::vector<glm::dvec3> path = held_path_mm_;
      live.pins_mm.push_back(draft.empty() ? path.front() : draft.pins_mm.back());
      if (draft.empty()) path.erase(path.begin());
      live.bends_mm.push_back(thin_bend(live.pins_mm.back(), path, end, 2.0 / ws.scale));
      live.pins_mm.push_back(end);
      preview.live_mm = to_screen(ws, tape_path(tape_pieces(live)));
    } else if (!draft.empty()) {
      bool moved = false;
      glm::dvec3 to = snapped(pen.position_mm, &moved);
      if (bench.snapping && !moved) to = snap_along_axis(draft.pins_mm.back(), to);
      preview.live_mm = to_screen(ws, {draft.pins_mm.back(), to});
    }
  });
}

void TapeLineSystem::release(frame::Context<TapeLineSystem>& ctx, const input::PenState& pen) {
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  TapeDraft& draft = ctx.resource<TapeDraft>();
  if (travel_mm_ < kClickTravelMm) {  // a click: a pin where the press was
    glm::dvec3 at = held_path_mm_.front();
    const bool point_snapped = bench.snapping && at != ws.document_point(press_screen_mm);
    if (!draft.empty() && bench.snapping && !point_snapped) at = snap_along_axis(draft.pins_mm.back(), at);
    if (draft.empty() || glm::distance(at, draft.pins_mm.back()) > 1e-6) {
      if (!draft.empty()) draft.bends_mm.emplace_back();
      draft.pins_mm.push_back(at);
    }
    last_click_s_ = pen.sample_time_s;
    last_click_screen_mm_ = press_screen_mm;
    return;
  }
  // A drag: the piece from the last pin bends through the path to where the button came up.
  std::vector<glm::dvec3> path = held_path_mm_;
  const glm::dvec3 end = path.back();
  path.pop_back();
  if (draft.empty()) {
    draft.pins_mm.push_back(path.empty() ? end : path.front());
    if (!path.empty()) path.erase(path.begin());
  }
  if (glm::distance(end, draft.pins_mm.back()) <= 1e-6) return;
  draft.bends_mm.push_back(thin_bend(draft.pins_mm.back(), path, end, 2.0 / ws.scale));
  draft.pins_mm.push_back(end);
  last_click_s_ = -1e9;  // a drag is no first click of a double-click
}

void TapeLineSystem::finish(frame::Context<TapeLineSystem>& ctx, double time_s) {
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  TapeDraft& draft = ctx.resource<TapeDraft>();
  Outbox& outbox = ctx.resource<Outbox>();
  const std::vector<TapePiece> pieces = tape_pieces(draft);
  const std::uint64_t dropped = draft.dropped;
  draft = TapeDraft{};
  draft.dropped = dropped;
  last_click_s_ = -1e9;
  if (pieces.empty()) {
    outbox.notify("a tape needs two points: tape dropped");
    return;
  }
  nlohmann::json steps = nlohmann::json::array();
  for (const TapePiece& piece : pieces) {
    document::CurveCreate curve;  // typed: game/document/drawing_commands.h
    workbench::apply_style(bench, ws.scale, curve);
    curve.points = piece.points_mm;
    curve.degree = piece.degree;
    steps.push_back(workbench::command_step(curve));
  }
  outbox.push("compound", {{"name", "tape line"}, {"steps", std::move(steps)}}, "", time_s, bench.mirror);
}

const char* cancel_tape(frame::Resources& resources) {
  auto* draft = resources.try_get<TapeDraft>();
  if (!draft || draft->empty()) return nullptr;
  const std::uint64_t dropped = draft->dropped + 1;
  *draft = TapeDraft{};
  draft->dropped = dropped;
  return "tape dropped";
}

namespace {
void show_tape(workbench::PreviewContext& p) {
  p.view<TapePreview>().each([&](ecs::Entity e, const TapePreview& t) {
    const float alpha = t.chosen ? 1.0f : 0.4f;  // kept while another tool is chosen: fainter
    render::LineDrawable laid;
    laid.points_mm = t.laid_mm;
    laid.points_mm.insert(laid.points_mm.end(), t.live_mm.begin() + (t.live_mm.empty() || t.laid_mm.empty() ? 0 : 1),
                          t.live_mm.end());
    laid.color = glm::vec4(glm::vec3(t.colour), t.colour.a * alpha);
    laid.width_mm = t.width_mm;
    laid.layer = t.chosen ? render::DrawLayer::Opaque : render::DrawLayer::Transparent;
    laid.visible = laid.points_mm.size() >= 2;
    p.line(e, std::move(laid));
    render::PointsDrawable pins;
    pins.points_mm = t.pins_mm;
    pins.color = {1.0f, 0.62f, 0.2f, alpha};  // the menu's accent: where the tape is pinned
    pins.diameter_mm = std::max(5.0f, 2.5f * t.width_mm);
    pins.layer = render::DrawLayer::Transparent;
    pins.visible = !t.pins_mm.empty();
    p.points(e, std::move(pins));
  });
}

// The menu icon: a tape pinned at three points, straight then bent.
workbench::IconGlyph tape_glyph() {
  workbench::IconGlyph g;
  g.lines.push_back({{-0.9f, -0.7f}, {-0.2f, 0.5f}, {0.2f, 0.62f}, {0.55f, 0.45f}, {0.8f, 0.0f}, {0.9f, -0.6f}});
  g.dots = {{-0.9f, -0.7f}, {-0.2f, 0.5f}, {0.9f, -0.6f}};
  return g;
}
}  // namespace

void install_tape_line(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, Outbox, input::PenState, workbench::Workspace,
                              workbench::LayerState, TapeDraft>(resources);
  graph.add(TapeLineSystem{});
}

}  // namespace spatial::tools::tape_line

SPATIAL_REGISTER_TOOL("tape_line", "Rough Sketch: tape drawing, straight between clicked pins, bent by dragging",
                      spatial::tools::tape_line::install_tape_line)
SPATIAL_REGISTER_OUTBOX("tape_line", spatial::tools::tape_line::Outbox)
SPATIAL_REGISTER_PREVIEW("tape_line", spatial::tools::tape_line::TapePreview, spatial::tools::tape_line::show_tape)
SPATIAL_REGISTER_PEN_TOOL({.id = "tape",
                           .label = "TAPE",
                           .summary = "tape drawing: straight lines between clicked pins, bent by dragging, "
                                      "ending in NURBS curves at a double-click",
                           .mode = spatial::workbench::Mode::RoughSketch,
                           .role = spatial::workbench::PenRole::Draws,
                           .menu_order = 100,  // after the built-in tools: recorded traces click those by place
                           .key = '5',
                           .glyph = spatial::tools::tape_line::tape_glyph(),
                           .cancel = spatial::tools::tape_line::cancel_tape})
