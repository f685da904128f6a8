#include "game/tools/select/select.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"
#include "game/core/tool_registry.h"
#include "game/workbench/guides.h"
#include "game/workbench/picking.h"

namespace spatial::tools::select {

SelectSystem::Grab SelectSystem::grab_point(frame::Context<SelectSystem>& ctx, document::ObjectId object,
                                            const glm::dvec3& at, double radius) const {
  // The object's grabbable points: a curve's passage points, a surface's control points.
  std::vector<glm::dvec3> points;
  std::vector<Grab> grabs;
  ctx.view<const document::Curve, const document::DocObject>().each(
      [&](const document::Curve& c, const document::DocObject& o) {
        if (o.id != object) return;
        for (std::size_t k = 0; k < c.passage.size(); ++k) {
          points.push_back(c.passage[k]);
          grabs.push_back({static_cast<int>(k), -1, false, c.passage[k]});
        }
      });
  ctx.view<const document::Surface, const document::DocObject>().each(
      [&](const document::Surface& s, const document::DocObject& o) {
        if (o.id != object) return;
        for (int i = 0; i < s.surface.count_u; ++i)
          for (int j = 0; j < s.surface.count_v; ++j) {
            points.push_back(s.surface.point(i, j));
            grabs.push_back({i, j, true, s.surface.point(i, j)});
          }
      });
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  if (bench.picking.mode == workbench::Workbench::Picking::Mode::ViewRay) {
    // The desktop: the point under the cursor, at whatever depth (a point's disc is about half the grab radius).
    const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
    const workbench::PickRay ray =
        workbench::view_ray(ctx.resource<const input::EyePoints>(), ws.screen_point(at), bench.picking.pixels,
                            bench.picking.screen_mm_per_pixel, ws.to_document);
    const int k = workbench::nearest_point_on_ray(points, ray, 0.5 * radius);
    return k >= 0 ? grabs[static_cast<std::size_t>(k)] : Grab{};
  }
  Grab g;
  double best = radius;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (const double d = glm::distance(points[k], at); d <= best) {
      best = d;
      g = grabs[k];
    }
  return g;
}

document::ObjectId SelectSystem::pick_afresh(frame::Context<SelectSystem>& ctx, const glm::dvec3& at) const {
  // As command_switch picks a click with no curve begun.
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  if (bench.snapping && workbench::snap_to_curve_ends(at, bench.snap_mm / ws.scale, ctx.view<const document::Curve>()))
    return 0;  // on a curve's end with snapping on: a curve point there
  const auto& layers = ctx.resource<const workbench::LayerState>();
  const auto curves = workbench::on_visible_layers(
      ctx.view<const document::Curve, const document::DocObject, const document::LayerRef>(), layers);
  const auto surfaces = workbench::on_visible_layers(
      ctx.view<const document::Surface, const document::DocObject, const document::LayerRef>(), layers);
  const double radius = bench.pick_radius_mm / ws.scale;
  if (bench.picking.mode == workbench::Workbench::Picking::Mode::ViewRay) {
    const workbench::PickRay ray =
        workbench::view_ray(ctx.resource<const input::EyePoints>(), ws.screen_point(at), bench.picking.pixels,
                            bench.picking.screen_mm_per_pixel, ws.to_document);
    return workbench::pick_along_ray(ray, 0.25 * radius, curves, surfaces).object;
  }
  return workbench::pick_object(at, radius, curves, surfaces).object;
}

void SelectSystem::start_point_drag(Selection& sel, const Grab& g, const glm::dvec3& at, double drag_depth_x) {
  sel.drag_depth_x = drag_depth_x;
  sel.grabbed_at_mm = at;
  sel.dragging = true;
  sel.point_i = g.i;
  sel.point_j = g.j;
  sel.surface_point = g.surface;
  ++point_drags_;
  last_point_mm_ = at;
  point_moved_ = false;
}

std::pair<glm::dvec3, double> object_extent(const std::vector<glm::dvec3>& points) {
  if (points.empty()) return {glm::dvec3(0.0), 0.0};
  glm::dvec3 lo = points[0], hi = points[0];
  for (const glm::dvec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::dvec3 c = 0.5 * (lo + hi);
  double r = 0.0;
  for (const glm::dvec3& p : points) r = std::max(r, glm::distance(p, c));
  return {c, r};
}

glm::dvec3 keep_on_screen(const glm::dvec3& p, const glm::dvec3& eye, const render::ScreenRect& screen,
                          double margin_mm) {
  const double plane = screen.plane_offset_mm;
  if (eye.x - p.x < 1.0 || eye.x - plane < 1.0) return p;  // at or behind the eyes: nothing to see it on
  // Where the eyes see p on the screen plane, kept inside the rectangle, then back at p's depth.
  const double t = (eye.x - plane) / (eye.x - p.x);
  const glm::dvec3 q = eye + t * (p - eye);
  const double hw = std::max(0.0, 0.5 * screen.width_mm - margin_mm),
               hh = std::max(0.0, 0.5 * screen.height_mm - margin_mm);
  const glm::dvec3 kept(plane, std::clamp(q.y, -hw, hw), std::clamp(q.z, -hh, hh));
  if (kept.y == q.y && kept.z == q.z) return p;
  return eye + (kept - eye) / t;
}

HandleLayout handle_layout(const glm::dvec3& centre, double radius, const glm::dvec3& eye,
                           const render::ScreenRect& screen) {
  HandleLayout h;
  const double distance = std::max(glm::distance(eye, centre), 100.0);
  h.knob_radius_mm = kKnobAngle * distance;
  // Sizes on the screen relative to sizes at the centre's depth (> 1 in front of the screen).
  const double on_screen =
      eye.x - centre.x > 1.0 ? std::max(eye.x - screen.plane_offset_mm, 1.0) / (eye.x - centre.x) : 1.0;
  const double max_ring = 0.5 * kMaxRingFraction * std::min(screen.width_mm, screen.height_mm) / on_screen;
  const double min_ring = 3.0 * h.knob_radius_mm;
  h.ring_radius_mm =
      std::clamp(1.05 * radius + kRingMarginKnobs * h.knob_radius_mm, min_ring, std::max(min_ring, max_ring));
  const double margin = 1.5 * h.knob_radius_mm * on_screen;
  h.rotate_mm = keep_on_screen(centre + glm::dvec3(0.0, h.ring_radius_mm, 0.0), eye, screen, margin);
  h.scale_mm = keep_on_screen(centre + glm::dvec3(0.0, 0.0, h.ring_radius_mm), eye, screen, margin);
  return h;
}

namespace {

constexpr int kCurveSamples = 96;
constexpr double kHaloRimMm = 2.5;  // how far the highlight shows beside a line-like object
constexpr int kEdgeSamples = 24;

void sample_curve(const geom::NurbsCurve& c, int n, std::vector<glm::dvec3>& out) {
  if (c.count() <= c.degree) {
    out.insert(out.end(), c.points.begin(), c.points.end());
    return;
  }
  const geom::Domain d = c.domain();
  for (int k = 0; k <= n; ++k) out.push_back(geom::evaluate(c, d.lo + (d.hi - d.lo) * k / n));
}

// Around a surface's boundary: v = lo, u = hi, v = hi (back), u = lo (back).
std::vector<glm::dvec3> surface_boundary(const geom::NurbsSurface& s) {
  std::vector<glm::dvec3> out;
  if (s.count_u <= s.degree_u || s.count_v <= s.degree_v) return out;
  const geom::Domain du = s.domain_u(), dv = s.domain_v();
  auto at = [&](double a, double b) {
    return geom::evaluate(s, du.lo + (du.hi - du.lo) * a, dv.lo + (dv.hi - dv.lo) * b);
  };
  const int n = kEdgeSamples;
  for (int k = 0; k < n; ++k) out.push_back(at(double(k) / n, 0.0));
  for (int k = 0; k < n; ++k) out.push_back(at(1.0, double(k) / n));
  for (int k = 0; k < n; ++k) out.push_back(at(1.0 - double(k) / n, 1.0));
  for (int k = 0; k < n; ++k) out.push_back(at(0.0, 1.0 - double(k) / n));
  return out;
}

}  // namespace

void HandleSystem::run(frame::Context<HandleSystem>& ctx) {
  if (!made_) {
    made_ = true;
    for (const workbench::HandleKind kind : {workbench::HandleKind::Rotate, workbench::HandleKind::Scale}) {
      workbench::HandleKnob knob;
      knob.kind = kind;
      ctx.emplace(ctx.create(), knob);
    }
    ctx.emplace(ctx.create(), SelectionHighlight{});
    return;
  }
  const Selection& sel = ctx.resource<const Selection>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  // The selected object's control geometry (for the handle) and its outline (for the highlight).
  std::vector<glm::dvec3> points, outline, control;
  bool closed = false, handled = false;
  double width = 0.0;
  auto style_width = [&](ecs::Entity e) {
    if (const auto* st = ctx.try_get<const document::Style>(e)) width = st->width_mm * ws.scale;
  };
  ctx.view<const document::Curve, const document::DocObject>().each(
      [&](ecs::Entity e, const document::Curve& c, const document::DocObject& o) {
        if (o.id != sel.object) return;
        points = c.curve.points;
        handled = true;
        sample_curve(c.curve, kCurveSamples, outline);
        style_width(e);
      });
  ctx.view<const document::Surface, const document::DocObject>().each(
      [&](const document::Surface& s, const document::DocObject& o) {
        if (o.id != sel.object) return;
        points = control = s.surface.points;
        handled = true;
        outline = surface_boundary(s.surface);
        closed = true;
      });
  ctx.view<const document::Stroke, const document::DocObject>().each(
      [&](ecs::Entity e, const document::Stroke& s, const document::DocObject& o) {
        if (o.id != sel.object) return;
        for (const document::PenSample& p : s.samples) outline.push_back(p.position);
        style_width(e);
      });
  ctx.view<const document::Ribbon, const document::DocObject>().each(
      [&](ecs::Entity e, const document::Ribbon& r, const document::DocObject& o) {
        if (o.id != sel.object) return;
        for (const document::PenSample& p : r.samples) outline.push_back(p.position);
        double widest = 0.0;
        for (const double w : r.widths_mm) widest = std::max(widest, w);
        width = widest * ws.scale;
        (void)e;
      });
  for (glm::dvec3& p : points) p = ws.screen_point(p);
  // The eyes (or where render.prepare assumes them when untracked): the handle is sized from them.
  const input::EyePoints& eyes = ctx.resource<const input::EyePoints>();
  const glm::dvec3 eye =
      eyes.tracked ? 0.5 * (eyes.left_mm + eyes.right_mm) : glm::dvec3(render::kDefaultViewingDistanceMm, 0.0, 0.0);
  ctx.view<SelectionHighlight>().each([&](SelectionHighlight& h) {
    h.outline_mm.clear();
    h.control_points_mm.clear();
    // A line-like object gets a wider tube behind it (pushed back from the eyes by the
    // halo's radius): the object stays in front in its own colour, outlined by the halo's rim.
    // A surface gets its boundary drawn over its edges.
    const bool behind = !closed;
    h.width_mm = static_cast<float>(behind ? std::max(width, 1.0) + kHaloRimMm * 2.0 : kHaloRimMm);
    for (const glm::dvec3& d : outline) {
      glm::dvec3 p = ws.screen_point(d);
      if (behind && glm::distance(p, eye) > 1.0) p += 0.5 * h.width_mm * glm::normalize(p - eye);
      h.outline_mm.emplace_back(p);
    }
    for (const glm::dvec3& p : control) h.control_points_mm.emplace_back(ws.screen_point(p));
    h.closed = closed;
    h.visible = sel.object != 0 && !outline.empty();
  });
  const render::ScreenRect& screen = ctx.resource<const render::ViewSetup>().screen;
  const auto [centre, radius] = object_extent(points);
  HandleLayout layout = handle_layout(centre, radius, eye, screen);
  const bool handle_drag = sel.dragging && sel.handle != workbench::HandleKind::None;
  const glm::dvec3 pen = ctx.resource<const input::PenState>().position_mm;
  const glm::dvec3 drag_centre = ws.screen_point(sel.centre_mm);
  if (handle_drag && !was_handle_drag_) drag_ring_mm_ = 0.0;
  was_handle_drag_ = handle_drag;
  ctx.view<workbench::HandleKnob>().each([&](workbench::HandleKnob& knob) {
    knob.visible = handled && !points.empty() && sel.point_i < 0 && !sel.aux_pick;
    knob.knob_radius_mm = layout.knob_radius_mm;
    if (handle_drag) {
      // The dragged knob stays under the pen; the ring keeps its centre (and, for a turn, its size),
      // and the other knob rides on it a quarter turn away (the scale knob a quarter turn
      // counter-clockwise from the rotate knob, as at rest).
      if (drag_ring_mm_ == 0.0) drag_ring_mm_ = std::max(knob.ring_radius_mm, 1.0);
      const glm::dvec3 off = pen - drag_centre;
      const double ring = sel.handle == workbench::HandleKind::Scale ? std::max(std::hypot(off.y, off.z), 1.0) : drag_ring_mm_;
      knob.centre_mm = drag_centre;
      knob.ring_radius_mm = ring;
      if (knob.kind == sel.handle) {
        knob.position_mm = pen;
      } else {
        const double quarter = 1.5707963267948966;
        const double a = std::atan2(off.z, off.y) + (sel.handle == workbench::HandleKind::Rotate ? quarter : -quarter);
        knob.position_mm = drag_centre + ring * glm::dvec3(0.0, std::cos(a), std::sin(a));
      }
      return;
    }
    knob.centre_mm = centre;
    knob.ring_radius_mm = layout.ring_radius_mm;
    knob.position_mm = knob.kind == workbench::HandleKind::Rotate ? layout.rotate_mm : layout.scale_mm;
  });
}

bool deselect(frame::Resources& resources) {
  auto* sel = resources.try_get<Selection>();
  if (!sel || sel->object == 0) return false;
  *sel = Selection{};
  return true;
}

void SelectSystem::handle_click(frame::Context<SelectSystem>& ctx, Selection& sel) {
  const workbench::PenClick& click = ctx.resource<const workbench::PenClick>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  workbench::CleanUpClick& shared = ctx.resource<workbench::CleanUpClick>();
  using game::SwitchAction;
  using Verdict = workbench::CleanUpClick::Curve;
  const bool armed = !ctx.resource<const workbench::ArmedSurfaceFunction>().function.empty();
  // What the click means. The switcher may count a curve that is not there
  // (its first click only deselected, or Esc cancelled it): then a curve
  // point or double-click is judged afresh, as a click with no curve begun.
  SwitchAction action = click.action;
  document::ObjectId object = click.object;
  bool afresh = false;
  if (shared.switcher_counts_a_curve &&
      (action == SwitchAction::AddedCurvePoint || action == SwitchAction::FinishedCurve)) {
    afresh = true;
    object = pick_afresh(ctx, click.position_mm);
    action = object != 0 ? SwitchAction::Selected : SwitchAction::StartedCurve;
    // After a double-click the switcher counts no curve; after a point it still counts one.
    shared.switcher_counts_a_curve = click.action == SwitchAction::AddedCurvePoint;
  } else if (action != SwitchAction::None && action != SwitchAction::Draw) {
    shared.switcher_counts_a_curve = false;  // a click the switcher judged with no phantom curve
  }
  const double grab = bench.point_grab_mm / ws.scale;
  // A press on the selected object's point grabs it, whatever else is under the pen.
  // At the desktop the grabbed point is dragged in the screen-parallel plane through it.
  auto depth_of = [&](const Grab& g) {
    return bench.picking.mode == workbench::Workbench::Picking::Mode::ViewRay
               ? ws.screen_point(g.point).x
               : std::numeric_limits<double>::quiet_NaN();
  };
  auto grab_selected = [&] {
    if (sel.object == 0 || sel.aux_pick || armed) return false;
    const Grab g = grab_point(ctx, sel.object, click.position_mm, grab);
    if (g.i < 0) return false;
    start_point_drag(sel, g, click.position_mm, depth_of(g));
    return true;
  };
  if (action == SwitchAction::Selected) {
    if (afresh) shared.curve = Verdict::NoPoint;
    if (grab_selected()) return;
    if (armed) {
      // A surface function is picking curves (and a drag is the sweep's path): select only marks it.
      sel = Selection{};
      sel.object = object;
      sel.grabbed_at_mm = click.position_mm;
      sel.mark = true;
      return;
    }
    sel = Selection{};
    sel.object = object;
    sel.grabbed_at_mm = click.position_mm;
    sel.dragging = true;
    if (const Grab g = grab_point(ctx, object, click.position_mm, grab); g.i >= 0)
      start_point_drag(sel, g, click.position_mm, depth_of(g));
    return;
  }
  if (action == SwitchAction::StartedCurve) {
    if (sel.object == 0) {
      if (afresh) {
        // The curve's first point (or the next of one kept): what the switcher counts is there now.
        shared.curve = Verdict::Point;
        shared.switcher_counts_a_curve = false;
      }
      return;
    }
    // With something selected a click on empty space is not a curve point: it grabs the
    // selected object's point there, or else only drops the selection.
    shared.curve = Verdict::NoPoint;
    if (click.action == SwitchAction::StartedCurve) shared.switcher_counts_a_curve = true;
    if (!grab_selected()) sel = Selection{};
    return;
  }
  if (action == SwitchAction::ToggledMode) sel = Selection{};
}

void SelectSystem::run(frame::Context<SelectSystem>& ctx) {
  if (!marker_made_) {
    ctx.emplace(ctx.create(), SelectionMarker{});
    marker_made_ = true;
  }
  const workbench::PenClick& click = ctx.resource<const workbench::PenClick>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const input::PenState& pen = ctx.resource<const input::PenState>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  const glm::dvec3 pen_doc = ws.document_point(pen.position_mm);  // selections and edits are in document coordinates
  Selection& sel = ctx.resource<Selection>();
  ctx.resource<workbench::CleanUpClick>().curve = workbench::CleanUpClick::Curve::AsSwitched;
  // An object that is gone (undone, deleted, replaced) is no longer selected.
  if (sel.object != 0) {
    bool exists = false;
    ctx.view<const document::DocObject>().each(
        [&](const document::DocObject& o) { exists = exists || o.id == sel.object; });
    if (!exists) sel = Selection{};
  }
  // A curve marked for a surface function is no selection once the function is done or disarmed.
  if (sel.mark && ctx.resource<const workbench::ArmedSurfaceFunction>().function.empty()) sel = Selection{};
  // Out of Clean Up only what the non-dominant hand picked stays selected (for the menu's properties).
  if (bench.mode != workbench::Mode::CleanUp && !sel.aux_pick) sel = Selection{};
  // Back in Clean Up (by Tab, without a press meanwhile) the switcher may still count a curve that
  // clean_up_curve kept: its next click is judged afresh (harmless where it counts none).
  if (bench.mode != workbench::Mode::CleanUp) ctx.resource<workbench::CleanUpClick>().switcher_counts_a_curve = true;
  using game::SwitchAction;
  if (click.aux) {
    sel = Selection{};  // a pick by the other hand (or a click near its shoulder, or on nothing: no selection)
    if (click.action == SwitchAction::Selected) {
      sel.object = click.object;
      sel.grabbed_at_mm = click.position_mm;
      sel.aux_pick = true;
    }
  } else if (click.handle != workbench::HandleKind::None && sel.object != 0) {
    // A handle drag: about the object's centre (the knobs hold it in the screen frame).
    sel.handle = click.handle;
    sel.dragging = true;
    sel.handle_last_mm = click.position_mm;
    ctx.view<const workbench::HandleKnob>().each([&](const workbench::HandleKnob& k) {
      if (k.kind == click.handle) sel.centre_mm = ws.document_point(k.centre_mm);
    });
    ++point_drags_;
  } else if (click.menu_action == "mirror.unlink" && sel.object != 0) {
    ctx.resource<Outbox>().push("object.unlink_mirror", {{"objects", {sel.object}}}, "", click.time_s);
  } else if (click.menu_action == "object.to_layer" && sel.object != 0) {
    const document::ObjectId layer = ctx.resource<const workbench::LayerState>().active;
    if (layer != 0)
      ctx.resource<Outbox>().push("object.set_layer", {{"objects", {sel.object}}, {"layer", layer}}, "", click.time_s);
  } else if (!click.menu_action.empty() && sel.object != 0 &&
             (click.menu_action == "colour" || click.menu_action == "width")) {
    nlohmann::json params = {{"objects", {sel.object}}};
    if (click.menu_action == "colour")
      params["colour"] = click.menu_value;
    else if (click.menu_value.is_number())  // as drawn now: document mm at the workspace's scale
      params["width_mm"] =
          click.menu_value.get<double>() / std::max(ctx.resource<const workbench::Workspace>().scale, 1e-9);
    else
      params["width_mm"] = click.menu_value;
    ctx.resource<Outbox>().push("object.set_style", params, "", click.time_s);
  } else if (click.action != SwitchAction::None) {
    handle_click(ctx, sel);
  }
  const bool down = pen.tracked && pen.pressed(input::kPenPrimary);
  if (sel.dragging && sel.handle != workbench::HandleKind::None) {
    const glm::dvec3 a = sel.handle_last_mm - sel.centre_mm, b = pen_doc - sel.centre_mm;
    glm::dmat4 step(1.0);
    bool change = false;
    if (sel.handle == workbench::HandleKind::Rotate) {
      // About the viewing axis (the screen's X) through the centre, by the knob's turn around it.
      const glm::dvec3 axis = glm::normalize(ws.document_vector(glm::dvec3(1.0, 0.0, 0.0)));
      const glm::dvec3 pa = a - glm::dot(a, axis) * axis, pb = b - glm::dot(b, axis) * axis;
      if (glm::length(pa) > 1e-6 && glm::length(pb) > 1e-6) {
        const double angle = std::atan2(glm::dot(glm::cross(pa, pb), axis), glm::dot(pa, pb));
        if (std::abs(angle) > 1e-9) {
          step = glm::translate(glm::dmat4(1.0), sel.centre_mm) * glm::rotate(glm::dmat4(1.0), angle, axis) *
                 glm::translate(glm::dmat4(1.0), -sel.centre_mm);
          change = true;
        }
      }
    } else if (glm::length(a) > 1e-6) {
      const double factor = glm::length(b) / glm::length(a);
      if (factor > 1e-3 && std::abs(factor - 1.0) > 1e-9) {
        step = glm::translate(glm::dmat4(1.0), sel.centre_mm) * glm::scale(glm::dmat4(1.0), glm::dvec3(factor)) *
               glm::translate(glm::dmat4(1.0), -sel.centre_mm);
        change = true;
      }
    }
    if (change) {
      nlohmann::json m = nlohmann::json::array();
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m.push_back(step[c][r]);
      ctx.resource<Outbox>().push("object.move", {{"objects", {sel.object}}, {"matrix", m}},
                                  "handle-" + std::to_string(point_drags_), pen.sample_time_s);
      sel.handle_last_mm = pen_doc;
    }
    if (!down) {
      sel.dragging = false;
      sel.handle = workbench::HandleKind::None;
    }
  } else if (sel.dragging && sel.point_i >= 0) {
    // Editing a point: follow the pen every frame, one undo step per drag. At the desktop the
    // point stays at its depth, under the cursor: where the eye's ray through the pen meets its plane.
    glm::dvec3 target = pen_doc;
    if (!std::isnan(sel.drag_depth_x)) {
      const glm::dvec3 eye = workbench::cyclopean_eye(ctx.resource<const input::EyePoints>());
      const glm::dvec3 along = pen.position_mm - eye;
      if (std::abs(along.x) > 1e-9) target = ws.document_point(eye + along * ((sel.drag_depth_x - eye.x) / along.x));
    }
    // A press without a drag changes nothing (no empty undo step): the point follows once the
    // pen has moved min_move_mm_ (as drawn) from where it was pressed.
    if (!point_moved_ && glm::distance(pen_doc, sel.grabbed_at_mm) * ws.scale >= min_move_mm_) point_moved_ = true;
    if (point_moved_ && glm::distance(target, last_point_mm_) > 1e-9) {
      last_point_mm_ = target;
      const glm::dvec3 p = bench.snapping ? workbench::snap_to_guides(target, bench.snap_mm / ws.scale,
                                                                      ctx.view<const document::Guide>())
                                          : target;
      const std::string key = "point-drag-" + std::to_string(point_drags_);
      if (sel.surface_point)
        ctx.resource<Outbox>().push(
            "surface.move_point",
            {{"surface", sel.object}, {"i", sel.point_i}, {"j", sel.point_j}, {"position", {p.x, p.y, p.z}}}, key,
            pen.sample_time_s);
      else
        ctx.resource<Outbox>().push("curve.move_point",
                                    {{"curve", sel.object}, {"index", sel.point_i}, {"position", {p.x, p.y, p.z}}}, key,
                                    pen.sample_time_s);
    }
    if (!down) {
      sel.dragging = false;
      sel.point_i = sel.point_j = -1;
      sel.grabbed_at_mm = pen_doc;
    }
  } else if (sel.dragging && !down) {
    sel.dragging = false;
    const game::DragGesture& drag = ctx.resource<const game::DragGesture>();
    const game::Gesture gesture = drag.decision;
    sel.last_gesture = gesture;
    const glm::dvec3 offset = pen_doc - sel.grabbed_at_mm;
    const nlohmann::json objects = {sel.object};
    const nlohmann::json off = {offset.x, offset.y, offset.z};
    auto& out = ctx.resource<Outbox>();
    if (gesture == game::Gesture::Delete) {
      out.push("object.delete", {{"objects", objects}}, "", pen.sample_time_s);
      out.notify("shake: deleted (Ctrl+Z brings it back)");
      sel.object = 0;
    } else if (gesture == game::Gesture::Copy) {
      out.push("object.copy", {{"objects", objects}, {"offset", off}}, "", pen.sample_time_s,
               ctx.resource<const workbench::Workbench>().mirror);
      out.notify("loop: copied");
    } else if (glm::length(offset) >= min_move_mm_) {
      out.push("object.move", {{"objects", objects}, {"offset", off}}, "", pen.sample_time_s);
      sel.grabbed_at_mm = pen_doc;
      if (!drag.fallback.empty()) out.notify(drag.fallback);  // the loop or shake that was taken as a move
    }
  }
  // What is held, at the pen, only while an object or a point is dragged (a dragged knob shows itself).
  ctx.view<SelectionMarker>().each([&](SelectionMarker& m) {
    m.visible = sel.object != 0 && sel.dragging && sel.handle == workbench::HandleKind::None;
    m.at_mm = glm::vec3(pen.position_mm);
  });
}

namespace {
void show_marker(workbench::PreviewContext& p) {
  p.view<SelectionMarker>().each([&](ecs::Entity e, const SelectionMarker& m) {
    render::PointsDrawable d;
    d.points_mm = {m.at_mm};
    d.color = {1.0f, 0.8f, 0.1f, 0.8f};
    d.diameter_mm = 10.0f;
    d.layer = render::DrawLayer::Overlay;
    d.visible = m.visible;
    p.points(e, d);
  });
}
void show_highlight(workbench::PreviewContext& p) {
  p.view<SelectionHighlight>().each([&](ecs::Entity e, const SelectionHighlight& h) {
    // The selection colour: a rim around a line-like object (the halo is behind it), a surface's boundary.
    render::LineDrawable halo;
    halo.points_mm = h.outline_mm;
    halo.closed = h.closed;
    halo.width_mm = h.width_mm;
    halo.color = {1.0f, 0.75f, 0.05f, 1.0f};
    halo.flat = true;
    halo.visible = h.visible && h.outline_mm.size() >= 2;
    p.line(e, halo);
    render::PointsDrawable points;
    points.points_mm = h.control_points_mm;
    points.color = {0.9f, 0.2f, 0.1f, 1.0f};
    points.diameter_mm = h.point_diameter_mm;
    points.layer = render::DrawLayer::Overlay;  // grabbable where the surface hides them
    points.visible = h.visible && !h.control_points_mm.empty();
    p.points(e, points);
  });
}
void show_handle(workbench::PreviewContext& p) {
  p.view<workbench::HandleKnob>().each([&](ecs::Entity e, const workbench::HandleKnob& k) {
    render::PointsDrawable knob;
    knob.points_mm = {glm::vec3(k.position_mm)};
    knob.diameter_mm = static_cast<float>(2.0 * k.knob_radius_mm);
    knob.color = k.kind == workbench::HandleKind::Rotate ? glm::vec4(0.95f, 0.75f, 0.1f, 1.0f) : glm::vec4(0.2f, 0.8f, 0.9f, 1.0f);
    knob.layer = render::DrawLayer::Overlay;
    knob.visible = k.visible;
    p.points(e, knob);
    render::LineDrawable ring;
    for (int i = 0; i < 64; ++i) {
      const double a = 2.0 * 3.14159265358979323846 * i / 64;
      ring.points_mm.emplace_back(k.centre_mm + k.ring_radius_mm * glm::dvec3(0.0, std::cos(a), std::sin(a)));
    }
    ring.closed = true;
    ring.width_mm = static_cast<float>(std::clamp(0.25 * k.knob_radius_mm, 1.0, 4.0));
    ring.flat = true;
    ring.color = {0.95f, 0.75f, 0.1f, 0.8f};
    ring.layer = render::DrawLayer::Transparent;
    ring.visible = k.visible && k.kind == workbench::HandleKind::Rotate;  // one ring, drawn with the rotate knob
    p.line(e, ring);
  });
}
}  // namespace

void install_select(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, workbench::PenClick, Selection, Outbox, workbench::Workspace,
                              workbench::ArmedSurfaceFunction, workbench::LayerState, workbench::CleanUpClick,
                              input::EyePoints, render::ViewSetup, workbench::NavigationFocus>(resources);
  // The drag gesture is the engine of move / copy / delete; the application
  // may have installed it already (it also feeds the replay report).
  if (!resources.has<game::DragGesture>()) game::install_drag_gesture(graph, resources);
  graph.add(SelectSystem{});
  graph.add(HandleSystem{});
  graph.add(FocusSystem{});
}

}  // namespace spatial::tools::select

SPATIAL_REGISTER_TOOL("select", "Clean Up: select an object; drag to move, loop to copy, shake to delete",
                      spatial::tools::select::install_select)
SPATIAL_REGISTER_OUTBOX("select", spatial::tools::select::Outbox)
SPATIAL_REGISTER_PREVIEW("select", spatial::tools::select::SelectionMarker, spatial::tools::select::show_marker)
SPATIAL_REGISTER_PREVIEW("select.highlight", spatial::tools::select::SelectionHighlight,
                         spatial::tools::select::show_highlight)
SPATIAL_REGISTER_PREVIEW("select.handles", spatial::workbench::HandleKnob, spatial::tools::select::show_handle)
SPATIAL_REGISTER_PEN_TOOL({.id = "select",
                           .label = "CLEAN",
                           .summary = "Clean Up: select, drag points, move / copy / delete by gesture",
                           .mode = spatial::workbench::Mode::CleanUp,
                           .role = spatial::workbench::PenRole::Selects,
                           .menu_order = 90,
                           .key = '4',
                           .glyph = {},  // the menu's own glyph (tools/menu/menu_glyphs.cpp)
                           .cancel = nullptr})
