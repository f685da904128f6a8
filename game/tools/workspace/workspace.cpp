#include "game/tools/workspace/workspace.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <tuple>
#include <utility>

#include "game/core/tool_registry.h"

namespace spatial::tools::workspace {

glm::dmat4 navigation_step(const input::NavState& nav, const NavigationSettings& s, double dt, double scale,
                           const glm::dvec3& pivot_mm) {
  const double move = s.move_mm_per_s * dt, turn = glm::radians(s.turn_deg_per_s) * dt;
  const glm::dvec3 t(0.0, nav.translation.x * move, nav.translation.y * move);
  double factor = std::exp(-nav.translation.z * s.zoom_per_s * dt);
  factor = std::clamp(scale * factor, s.min_scale, s.max_scale) / scale;
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), pivot_mm + t);
  m = glm::rotate(m, nav.rotation.x * turn, glm::dvec3(0, 1, 0));
  m = glm::rotate(m, nav.rotation.y * turn, glm::dvec3(0, 0, 1));
  m = glm::rotate(m, nav.rotation.z * turn, glm::dvec3(1, 0, 0));
  m = glm::scale(m, glm::dvec3(factor));
  return glm::translate(m, -pivot_mm);
}

input::NavState eased_rates(const input::NavState& rates, const input::NavState& target, const NavigationSettings& s,
                            double dt) {
  auto follow = [&](const glm::dvec3& from, const glm::dvec3& to) {
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) {
      const double tau = std::abs(to[i]) >= std::abs(from[i]) ? s.ease_in_s : s.ease_out_s;
      const double k = tau > 0.0 ? 1.0 - std::exp(-dt / tau) : 1.0;
      v[i] = from[i] + (to[i] - from[i]) * k;
      if (std::abs(v[i] - to[i]) < 0.02) v[i] = to[i];  // settled: a released cap stops exactly
    }
    return v;
  };
  input::NavState out = target;
  out.translation = follow(rates.translation, target.translation);
  out.rotation = follow(rates.rotation, target.rotation);
  return out;
}

namespace {
bool still(const input::NavState& n) { return glm::length(n.translation) == 0.0 && glm::length(n.rotation) == 0.0; }
}  // namespace

void WorkspaceSystem::run(frame::Context<WorkspaceSystem>& ctx) {
  const input::NavState& nav = ctx.resource<const input::NavInput>().state;
  const NavigationSettings& settings = ctx.resource<const NavigationSettings>();
  workbench::Workspace& ws = ctx.resource<workbench::Workspace>();
  auto& out = ctx.resource<Outbox>();
  const std::uint32_t pressed = nav.buttons & ~buttons_was_;
  buttons_was_ = nav.buttons;
  if (pressed & (settings.undo_button | settings.redo_button)) {
    out.push(pressed & settings.undo_button ? "history.undo" : "history.redo", {});
    rates_ = {};  // the movement stops: what follows the undo is not merged into what it undid
    moving_ = false;
    return;
  }
  auto& view = ctx.resource<ViewCommands>();
  if (pressed & settings.frame_all_button) view.request = workbench::Workbench::ViewRequest::FrameAll;
  if (pressed & settings.reset_view_button) view.request = workbench::Workbench::ViewRequest::ResetView;

  const double dt = std::clamp(ctx.frame().delta_s, 0.0, 0.1);
  rates_ = eased_rates(rates_, nav, settings, dt);
  if (still(rates_)) {
    moving_ = false;
    return;
  }
  if (!moving_) {
    moving_ = true;
    ++moves_;
    // The pivot: the design's centre, fixed for the whole movement.
    // The pivot: the selection's centre, or the design's, fixed for the whole movement.
    const auto& layers = ctx.resource<const workbench::LayerState>();
    const document::ObjectId focus = ctx.resource<const workbench::NavigationFocus>().object;
    auto centre_of = [&](document::ObjectId only) {
      glm::dvec3 lo(1e300), hi(-1e300);
      auto add = [&](const geom::Vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      };
      auto counts = [&](const document::DocObject& o, const document::LayerRef& l) {
        return only != 0 ? o.id == only : layers.shows(l.layer);
      };
      ctx.view<const document::Stroke, const document::DocObject, const document::LayerRef>().each(
          [&](const document::Stroke& s, const document::DocObject& o, const document::LayerRef& l) {
            if (counts(o, l))
              for (const auto& p : s.curve.points) add(p);
          });
      ctx.view<const document::Ribbon, const document::DocObject, const document::LayerRef>().each(
          [&](const document::Ribbon& r, const document::DocObject& o, const document::LayerRef& l) {
            if (counts(o, l))
              for (const auto& p : r.cage) add(p);
          });
      ctx.view<const document::Curve, const document::DocObject, const document::LayerRef>().each(
          [&](const document::Curve& c, const document::DocObject& o, const document::LayerRef& l) {
            if (counts(o, l))
              for (const auto& p : c.curve.points) add(p);
          });
      ctx.view<const document::Surface, const document::DocObject, const document::LayerRef>().each(
          [&](const document::Surface& s, const document::DocObject& o, const document::LayerRef& l) {
            if (counts(o, l))
              for (const auto& p : s.surface.points) add(p);
          });
      return std::pair{lo, hi};
    };
    auto [lo, hi] = centre_of(focus);
    if (focus != 0 && lo.x > hi.x) std::tie(lo, hi) = centre_of(0);  // the selection is gone
    pivot_doc_ = lo.x <= hi.x ? 0.5 * (lo + hi) : ws.document_point(settings.pivot_mm);
  }
  ws.set(navigation_step(rates_, settings, dt, ws.scale, ws.screen_point(pivot_doc_)) * ws.to_screen);
  nlohmann::json m = nlohmann::json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m.push_back(ws.to_screen[c][r]);
  out.push("workspace.set", {{"matrix", m}}, "workspace-" + std::to_string(moves_));
}

void install_workspace(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workspace, workbench::LayerState, workbench::NavigationFocus,
                              NavigationSettings, input::NavInput, Outbox, ViewCommands>(resources);
  graph.add(WorkspaceSystem{});
}

}  // namespace spatial::tools::workspace

SPATIAL_REGISTER_TOOL("workspace",
                      "The 3D mouse moves, turns and scales the workspace about the model; its buttons undo, redo, "
                      "frame all and reset the view",
                      spatial::tools::workspace::install_workspace)
SPATIAL_REGISTER_OUTBOX("workspace", spatial::tools::workspace::Outbox)
