#include "game/tools/select/select.h"

#include <glm/geometric.hpp>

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
  if (bench.mode != workbench::Mode::CleanUp) sel = Selection{};
  using game::SwitchAction;
  if (click.action == SwitchAction::Selected) {
    sel.object = click.object;
    sel.grabbed_at_mm = click.position_mm;
    sel.dragging = true;
    grab_point(ctx, sel, bench.point_grab_mm / ws.scale);
    if (sel.point_i >= 0) {
      ++point_drags_;
      last_point_mm_ = click.position_mm;
    }
  } else if (!click.menu_action.empty() && sel.object != 0 &&
             (click.menu_action == "colour" || click.menu_action == "width")) {
    nlohmann::json params = {{"objects", {sel.object}}};
    params[click.menu_action == "colour" ? "colour" : "width_mm"] = click.menu_value;
    ctx.resource<Outbox>().push("object.set_style", params, "", click.time_s);
  } else if (click.action == SwitchAction::StartedCurve || click.action == SwitchAction::ToggledMode) {
    sel = Selection{};
  }
  const bool down = pen.tracked && pen.pressed(input::kPenPrimary);
  if (sel.dragging && sel.point_i >= 0) {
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
      out.push("object.copy", {{"objects", objects}, {"offset", off}}, "", pen.sample_time_s);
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
}  // namespace

void install_select(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  if (!resources.has<workbench::Workbench>()) resources.emplace<workbench::Workbench>();
  if (!resources.has<workbench::PenClick>()) resources.emplace<workbench::PenClick>();
  if (!resources.has<Selection>()) resources.emplace<Selection>();
  if (!resources.has<Outbox>()) resources.emplace<Outbox>();
  if (!resources.has<workbench::Workspace>()) resources.emplace<workbench::Workspace>();
  // The drag gesture is the engine of move / copy / delete; the application
  // may have installed it already (it also feeds the replay report).
  if (!resources.has<game::DragGesture>()) game::install_drag_gesture(graph, resources);
  graph.add(SelectSystem{});
}

}  // namespace spatial::tools::select

SPATIAL_REGISTER_TOOL("select", "Clean Up: select an object; drag to move, loop to copy, shake to delete",
                      spatial::tools::select::install_select)
SPATIAL_REGISTER_OUTBOX("select", spatial::tools::select::Outbox)
SPATIAL_REGISTER_PREVIEW("select", spatial::tools::select::SelectionMarker, spatial::tools::select::show_marker)
