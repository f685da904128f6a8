#include "game/tools/command_switch/command_switch.h"

#include <glm/geometric.hpp>
#include <span>

#include "game/core/tool_registry.h"
#include "game/workbench/guides.h"
#include "game/workbench/picking.h"

namespace spatial::tools::command_switch {

namespace {
// The desktop's ray from the eye through the pen tip (screen frame), and the same in document coordinates.
workbench::PickRay screen_ray(const workbench::Workbench& bench, const input::EyePoints& eyes, const glm::dvec3& tip) {
  return workbench::view_ray(eyes, tip, bench.picking.pixels, bench.picking.screen_mm_per_pixel);
}
workbench::PickRay document_ray(const workbench::Workbench& bench, const input::EyePoints& eyes,
                                const workbench::Workspace& ws, const glm::dvec3& tip) {
  return workbench::view_ray(eyes, tip, bench.picking.pixels, bench.picking.screen_mm_per_pixel, ws.to_document);
}
}  // namespace

void CommandSwitchSystem::run(frame::Context<CommandSwitchSystem>& ctx) {
  const input::PenState& pen = ctx.resource<const input::PenState>();
  workbench::Workbench& bench = ctx.resource<workbench::Workbench>();
  workbench::PenClick& click = ctx.resource<workbench::PenClick>();
  click = workbench::PenClick{};
  switcher.set_handedness(bench.left_handed ? game::Handedness::Left : game::Handedness::Right);
  if (const auto* tool = workbench::find_pen_tool(bench.tool);
      tool && tool->role == workbench::PenRole::Draws && tool->mode == workbench::Mode::RoughSketch)
    last_sketch_tool_ = bench.tool;
  const bool aux_down = pen.pressed(input::kAuxPrimary) && (pen.aux_tracked || pen.tracked);
  if (aux_down && !aux_was_down_) aux_click(ctx, pen, bench, click);
  aux_was_down_ = aux_down;
  const bool down = pen.tracked && pen.pressed(input::kPenPrimary);
  if (!down) {
    was_down_ = false;
    bench.pen_consumed = false;
    return;
  }
  if (was_down_) return;  // only the press edge is a click
  was_down_ = true;
  // At the desktop a press means what is under the cursor: along the ray from the eye through the tip.
  const bool along_ray = bench.picking.mode == workbench::Workbench::Picking::Mode::ViewRay;
  const input::EyePoints& eyes = ctx.resource<const input::EyePoints>();
  const glm::dvec3 eye = workbench::cyclopean_eye(eyes);
  // The floating menu first.
  bool on_menu = false;
  ctx.view<const workbench::MenuIcon>().each([&](const workbench::MenuIcon& icon) {
    if (on_menu) return;
    if (along_ray ? !workbench::ray_on_icon(icon, eye, pen.position_mm) : !workbench::on_icon(icon, pen.position_mm))
      return;
    on_menu = true;
    const glm::dvec2 place = along_ray ? workbench::place_on_icon(icon, eye, pen.position_mm)
                                       : workbench::place_on_icon(icon, pen.position_mm);
    if (workbench::apply_menu_action(icon, bench, ctx.resource<Outbox>(), ctx.resource<const workbench::LayerState>(),
                                     ctx.resource<const workbench::Workspace>(), place)) {
      click.menu_action = icon.action;
      click.menu_value = icon.value;
    }
    click.position_mm = pen.position_mm;
    click.time_s = pen.sample_time_s;
  });
  if (on_menu) {
    bench.pen_consumed = true;
    return;
  }
  // Then the selection's handle.
  ctx.view<const workbench::HandleKnob>().each([&](const workbench::HandleKnob& knob) {
    if (click.handle != workbench::HandleKind::None || !knob.visible) return;
    const bool on_knob =
        along_ray ? workbench::nearest_point_on_ray(std::span(&knob.position_mm, 1),
                                                    screen_ray(bench, eyes, pen.position_mm), knob.knob_radius_mm) == 0
                  : glm::distance(knob.position_mm, pen.position_mm) <= knob.knob_radius_mm;
    if (on_knob) click.handle = knob.kind;
  });
  if (click.handle != workbench::HandleKind::None) {
    click.position_mm = ctx.resource<const workbench::Workspace>().document_point(pen.position_mm);
    click.time_s = pen.sample_time_s;
    bench.pen_consumed = true;
    return;
  }
  switcher.set_mode(bench.mode == workbench::Mode::CleanUp ? game::Mode::CleanUp : game::Mode::RoughSketch);
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  workbench::Pick picked;
  auto hits = [&](const glm::dvec3& p) {
    if (bench.snapping && workbench::snap_to_curve_ends(ws.document_point(p), bench.snap_mm / ws.scale,
                                                        ctx.view<const document::Curve>()))
      return false;  // on a curve's end with snapping on: a feature point there, not a selection
    // The rough sketch (strokes, ribbons) is what Clean Up refers to, not what it selects:
    // a click on it places a feature point there.
    const auto& layers = ctx.resource<const workbench::LayerState>();
    auto curves = workbench::on_visible_layers(
        ctx.view<const document::Curve, const document::DocObject, const document::LayerRef>(), layers);
    auto surfaces = workbench::on_visible_layers(
        ctx.view<const document::Surface, const document::DocObject, const document::LayerRef>(), layers);
    const double radius = bench.pick_radius_mm / ws.scale;
    picked = along_ray ? workbench::pick_along_ray(document_ray(bench, eyes, ws, p), 0.25 * radius, curves, surfaces)
                       : workbench::pick_object(ws.document_point(p), radius, curves, surfaces);
    return picked.object != 0;
  };
  const game::SwitchAction action =
      switcher.pen_click(pen.position_mm, pen.sample_time_s, ctx.resource<const input::EyePoints>(), hits);
  bench.mode = switcher.mode() == game::Mode::CleanUp ? workbench::Mode::CleanUp : workbench::Mode::RoughSketch;
  // A mode switch chooses the mode's tool: Clean Up's Selects tool; back in Rough Sketch the last drawing tool.
  if (action == game::SwitchAction::ToggledMode) {
    const auto* chosen = workbench::find_pen_tool(bench.tool);
    if (!chosen || chosen->mode != bench.mode) {
      if (bench.mode == workbench::Mode::RoughSketch)
        bench.tool = last_sketch_tool_;
      else if (const auto* tool = workbench::default_pen_tool(bench.mode))
        bench.tool = std::string(tool->id);
    }
  }
  bench.pen_consumed = action != game::SwitchAction::Draw;
  click.action = action;
  click.position_mm = ws.document_point(pen.position_mm);
  click.object = action == game::SwitchAction::Selected ? picked.object : 0;
  click.time_s = pen.sample_time_s;
}

void CommandSwitchSystem::aux_click(frame::Context<CommandSwitchSystem>& ctx, const input::PenState& pen,
                                    workbench::Workbench& bench, workbench::PenClick& click) {
  const glm::dvec3 at = pen.aux_tracked ? pen.aux_position_mm : pen.position_mm;
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  click.aux = true;
  click.position_mm = ws.document_point(at);
  click.time_s = pen.sample_time_s;
  if (switcher.near_shoulder(at, ctx.resource<const input::EyePoints>(), /*dominant=*/false)) {
    if (bench.mode == workbench::Mode::CleanUp) {
      bench.mode = workbench::Mode::RoughSketch;
      bench.tool = last_sketch_tool_;
      switcher.set_mode(game::Mode::RoughSketch);
      click.action = game::SwitchAction::ToggledMode;
    } else {
      const auto* eraser = workbench::pen_tool_with_role(workbench::PenRole::Erases);
      bench.tool = !eraser || bench.tool == eraser->id ? last_sketch_tool_ : std::string(eraser->id);
      click.action = game::SwitchAction::ToggledTool;
    }
    return;
  }
  const double radius = bench.pick_radius_mm / ws.scale;
  const glm::dvec3 p = ws.document_point(at);
  const auto& layers = ctx.resource<const workbench::LayerState>();
  auto curves = workbench::on_visible_layers(
      ctx.view<const document::Curve, const document::DocObject, const document::LayerRef>(), layers);
  auto surfaces = workbench::on_visible_layers(
      ctx.view<const document::Surface, const document::DocObject, const document::LayerRef>(), layers);
  auto strokes = workbench::on_visible_layers(
      ctx.view<const document::Stroke, const document::DocObject, const document::LayerRef>(), layers);
  auto ribbons = workbench::on_visible_layers(
      ctx.view<const document::Ribbon, const document::DocObject, const document::LayerRef>(), layers);
  // At the desktop (the aux hand is the pen there: shift+left) along the ray under the cursor.
  if (bench.picking.mode == workbench::Workbench::Picking::Mode::ViewRay && !pen.aux_tracked) {
    const workbench::PickRay ray = document_ray(bench, ctx.resource<const input::EyePoints>(), ws, at);
    const double margin = 0.25 * radius;
    const workbench::Pick picked = bench.mode == workbench::Mode::RoughSketch
                                       ? workbench::pick_along_ray(ray, margin, strokes, ribbons, curves, surfaces)
                                       : workbench::pick_along_ray(ray, margin, curves, surfaces, strokes, ribbons);
    click.object = picked.object;
    click.action = picked.object != 0 ? game::SwitchAction::Selected : game::SwitchAction::None;
    return;
  }
  const workbench::Pick picked = bench.mode == workbench::Mode::RoughSketch
                                     ? workbench::pick_object(p, radius, strokes, ribbons, curves, surfaces)
                                     : workbench::pick_object(p, radius, curves, surfaces, strokes, ribbons);
  click.object = picked.object;
  click.action = picked.object != 0 ? game::SwitchAction::Selected : game::SwitchAction::None;
}

void install_command_switch(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, workbench::PenClick, Outbox, input::PenState, input::EyePoints,
                              workbench::Workspace, workbench::LayerState>(resources);
  graph.add(CommandSwitchSystem{});
}

}  // namespace spatial::tools::command_switch

SPATIAL_REGISTER_OUTBOX("command_switch", spatial::tools::command_switch::Outbox)
SPATIAL_REGISTER_TOOL("command_switch", "Switch mode and tool by where the pen clicks (near the shoulder)",
                      spatial::tools::command_switch::install_command_switch)
