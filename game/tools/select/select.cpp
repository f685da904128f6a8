#include "game/tools/select/select.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "game/core/tool_registry.h"
#include "game/workbench/guides.h"

namespace spatial::tools::select {

void SelectSystem::grab_point(frame::Context<SelectSystem>& ctx, Selection& sel, double radius) {
  sel.point_i = sel.point_j = -1;
  double best = radius;
  ctx.view<const document::Curve, const document::DocObject>().each(
      [&](const document::Curve& c, const document::DocObject& o) {
        if (o.id != sel.object) return;
        for (std::size_t k = 0; k < c.passage.size(); ++k)
          if (const double d = glm::distance(c.passage[k], sel.grabbed_at_mm); d <= best) {
            best = d;
            sel.point_i = static_cast<int>(k);
            sel.surface_point = false;
          }
      });
  ctx.view<const document::Surface, const document::DocObject>().each(
      [&](const document::Surface& s, const document::DocObject& o) {
        if (o.id != sel.object) return;
        for (int i = 0; i < s.surface.count_u; ++i)
          for (int j = 0; j < s.surface.count_v; ++j)
            if (const double d = glm::distance(s.surface.point(i, j), sel.grabbed_at_mm); d <= best) {
              best = d;
              sel.point_i = i;
              sel.point_j = j;
              sel.surface_point = true;
            }
      });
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

void HandleSystem::run(frame::Context<HandleSystem>& ctx) {
  if (!made_) {
    made_ = true;
    for (const char* kind : {"rotate", "scale"}) {
      workbench::HandleKnob knob;
      knob.kind = kind;
      ctx.emplace(ctx.create(), knob);
    }
    return;
  }
  const Selection& sel = ctx.resource<const Selection>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  std::vector<glm::dvec3> points;
  ctx.view<const document::Curve, const document::DocObject>().each(
      [&](const document::Curve& c, const document::DocObject& o) {
        if (o.id == sel.object) points = c.curve.points;
      });
  ctx.view<const document::Surface, const document::DocObject>().each(
      [&](const document::Surface& s, const document::DocObject& o) {
        if (o.id == sel.object) points = s.surface.points;
      });
  for (glm::dvec3& p : points) p = ws.screen_point(p);
  const auto [centre, radius] = object_extent(points);
  const double ring = 1.15 * radius + 10.0;
  ctx.view<workbench::HandleKnob>().each([&](workbench::HandleKnob& knob) {
    knob.visible = !points.empty() && sel.point_i < 0;
    knob.centre_mm = centre;
    knob.ring_radius_mm = ring;
    knob.position_mm = centre + (knob.kind == "rotate" ? glm::dvec3(0.0, ring, 0.0) : glm::dvec3(0.0, 0.0, ring));
  });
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
  // Out of Clean Up only what the non-dominant hand picked stays selected (for the menu's properties).
  if (bench.mode != workbench::Mode::CleanUp && !sel.aux_pick) sel = Selection{};
  using game::SwitchAction;
  if (click.aux) {
    sel = Selection{};  // a pick by the other hand (or a click near its shoulder, or on nothing: no selection)
    if (click.action == SwitchAction::Selected) {
      sel.object = click.object;
      sel.grabbed_at_mm = click.position_mm;
      sel.aux_pick = true;
    }
  } else if (!click.handle.empty() && sel.object != 0) {
    // A handle drag: about the object's centre (the knobs hold it in the screen frame).
    sel.handle = click.handle;
    sel.dragging = true;
    sel.handle_last_mm = click.position_mm;
    ctx.view<const workbench::HandleKnob>().each([&](const workbench::HandleKnob& k) {
      if (k.kind == click.handle) sel.centre_mm = ws.document_point(k.centre_mm);
    });
    ++point_drags_;
  } else if (click.action == SwitchAction::Selected &&
             !ctx.resource<const workbench::ArmedSurfaceFunction>().function.empty()) {
    // A surface function is picking curves (and a drag is the sweep's path): select only marks it.
    sel = Selection{};
    sel.object = click.object;
    sel.grabbed_at_mm = click.position_mm;
  } else if (click.action == SwitchAction::Selected) {
    sel.object = click.object;
    sel.grabbed_at_mm = click.position_mm;
    sel.dragging = true;
    grab_point(ctx, sel, bench.point_grab_mm / ws.scale);
    if (sel.point_i >= 0) {
      ++point_drags_;
      last_point_mm_ = click.position_mm;
    }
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
      params["width_mm"] = click.menu_value.get<double>() / std::max(ctx.resource<const workbench::Workspace>().scale, 1e-9);
    else
      params["width_mm"] = click.menu_value;
    ctx.resource<Outbox>().push("object.set_style", params, "", click.time_s);
  } else if (click.action == SwitchAction::StartedCurve || click.action == SwitchAction::ToggledMode) {
    sel = Selection{};
  }
  const bool down = pen.tracked && pen.pressed(input::kPenPrimary);
  if (sel.dragging && !sel.handle.empty()) {
    const glm::dvec3 a = sel.handle_last_mm - sel.centre_mm, b = pen_doc - sel.centre_mm;
    glm::dmat4 step(1.0);
    bool change = false;
    if (sel.handle == "rotate") {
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
      sel.handle.clear();
    }
  } else if (sel.dragging && sel.point_i >= 0) {
    // Editing a point: follow the pen every frame, one undo step per drag.
    if (glm::distance(pen_doc, last_point_mm_) > 1e-9) {
      last_point_mm_ = pen_doc;
      const glm::dvec3 p = bench.snapping ? workbench::snap_to_guides(pen_doc, bench.snap_mm / ws.scale,
                                                                      ctx.view<const document::Guide>())
                                          : pen_doc;
      const std::string key = "point-drag-" + std::to_string(point_drags_);
      if (sel.surface_point)
        ctx.resource<Outbox>().push("surface.move_point",
                                    {{"surface", sel.object}, {"i", sel.point_i}, {"j", sel.point_j}, {"position", {p.x, p.y, p.z}}},
                                    key, pen.sample_time_s);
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
    const game::Gesture gesture = ctx.resource<const game::DragGesture>().decision;
    sel.last_gesture = gesture;
    const glm::dvec3 offset = pen_doc - sel.grabbed_at_mm;
    const nlohmann::json objects = {sel.object};
    const nlohmann::json off = {offset.x, offset.y, offset.z};
    auto& out = ctx.resource<Outbox>();
    if (gesture == game::Gesture::Delete) {
      out.push("object.delete", {{"objects", objects}}, "", pen.sample_time_s);
      sel.object = 0;
    } else if (gesture == game::Gesture::Copy) {
      out.push("object.copy", {{"objects", objects}, {"offset", off}}, "", pen.sample_time_s,
               ctx.resource<const workbench::Workbench>().mirror);
    } else if (glm::length(offset) >= min_move_mm_) {
      out.push("object.move", {{"objects", objects}, {"offset", off}}, "", pen.sample_time_s);
      sel.grabbed_at_mm = pen_doc;
    }
  }
  ctx.view<SelectionMarker>().each([&](SelectionMarker& m) {
    m.visible = sel.object != 0;
    m.at_mm = glm::vec3(sel.dragging ? pen.position_mm : ws.screen_point(sel.grabbed_at_mm));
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
void show_handle(workbench::PreviewContext& p) {
  p.view<workbench::HandleKnob>().each([&](ecs::Entity e, const workbench::HandleKnob& k) {
    render::PointsDrawable knob;
    knob.points_mm = {glm::vec3(k.position_mm)};
    knob.diameter_mm = static_cast<float>(2.0 * k.knob_radius_mm);
    knob.color = k.kind == "rotate" ? glm::vec4(0.95f, 0.75f, 0.1f, 1.0f) : glm::vec4(0.2f, 0.8f, 0.9f, 1.0f);
    knob.layer = render::DrawLayer::Overlay;
    knob.visible = k.visible;
    p.points(e, knob);
    if (k.kind != "rotate") return;
    render::LineDrawable ring;
    for (int i = 0; i < 64; ++i) {
      const double a = 2.0 * 3.14159265358979323846 * i / 64;
      ring.points_mm.emplace_back(k.centre_mm + k.ring_radius_mm * glm::dvec3(0.0, std::cos(a), std::sin(a)));
    }
    ring.closed = true;
    ring.width_mm = 2.0f;
    ring.flat = true;
    ring.color = {0.95f, 0.75f, 0.1f, 0.8f};
    ring.layer = render::DrawLayer::Transparent;
    ring.visible = k.visible;
    p.line(e, ring);
  });
}
}  // namespace

void install_select(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, workbench::PenClick, Selection, Outbox, workbench::Workspace,
                              workbench::ArmedSurfaceFunction, workbench::LayerState>(resources);
  // The drag gesture is the engine of move / copy / delete; the application
  // may have installed it already (it also feeds the replay report).
  if (!resources.has<game::DragGesture>()) game::install_drag_gesture(graph, resources);
  graph.add(SelectSystem{});
  graph.add(HandleSystem{});
}

}  // namespace spatial::tools::select

SPATIAL_REGISTER_TOOL("select", "Clean Up: select an object; drag to move, loop to copy, shake to delete",
                      spatial::tools::select::install_select)
SPATIAL_REGISTER_OUTBOX("select", spatial::tools::select::Outbox)
SPATIAL_REGISTER_PREVIEW("select", spatial::tools::select::SelectionMarker, spatial::tools::select::show_marker)
SPATIAL_REGISTER_PREVIEW("select.handles", spatial::workbench::HandleKnob, spatial::tools::select::show_handle)
