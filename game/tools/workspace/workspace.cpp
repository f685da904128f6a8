#include "game/tools/workspace/workspace.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "game/core/tool_registry.h"

namespace spatial::tools::workspace {

glm::dmat4 navigation_step(const input::NavState& nav, const NavigationSettings& s, double dt, double scale) {
  const double move = s.move_mm_per_s * dt, turn = glm::radians(s.turn_deg_per_s) * dt;
  const glm::dvec3 t(0.0, nav.translation.x * move, nav.translation.y * move);
  double factor = std::exp(-nav.translation.z * s.zoom_per_s * dt);
  factor = std::clamp(scale * factor, s.min_scale, s.max_scale) / scale;
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), s.pivot_mm + t);
  m = glm::rotate(m, nav.rotation.x * turn, glm::dvec3(0, 1, 0));
  m = glm::rotate(m, nav.rotation.y * turn, glm::dvec3(0, 0, 1));
  m = glm::rotate(m, nav.rotation.z * turn, glm::dvec3(1, 0, 0));
  m = glm::scale(m, glm::dvec3(factor));
  return glm::translate(m, -s.pivot_mm);
}

void WorkspaceSystem::run(frame::Context<WorkspaceSystem>& ctx) {
  const input::NavState& nav = ctx.resource<const input::NavInput>().state;
  const NavigationSettings& settings = ctx.resource<const NavigationSettings>();
  workbench::Workspace& ws = ctx.resource<workbench::Workspace>();
  auto& out = ctx.resource<Outbox>();
  const std::uint32_t pressed = nav.buttons & ~buttons_was_;
  buttons_was_ = nav.buttons;
  if (pressed & settings.undo_button) out.push("history.undo", {});
  if (pressed & settings.redo_button) out.push("history.redo", {});
  const bool deflected = glm::length(nav.translation) > 0.0 || glm::length(nav.rotation) > 0.0;
  if (!deflected) {
    moving_ = false;
    return;
  }
  if (!moving_) {
    moving_ = true;
    ++moves_;
  }
  const double dt = std::clamp(ctx.frame().delta_s, 0.0, 0.1);
  ws.set(navigation_step(nav, settings, dt, ws.scale) * ws.to_screen);
  nlohmann::json m = nlohmann::json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m.push_back(ws.to_screen[c][r]);
  out.push("workspace.set", {{"matrix", m}}, "workspace-" + std::to_string(moves_));
}

void install_workspace(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workspace, NavigationSettings, input::NavInput, Outbox>(resources);
  graph.add(WorkspaceSystem{});
}

}  // namespace spatial::tools::workspace

SPATIAL_REGISTER_TOOL("workspace", "The 3D mouse moves, turns and scales the workspace; its buttons undo and redo",
                      spatial::tools::workspace::install_workspace)
SPATIAL_REGISTER_OUTBOX("workspace", spatial::tools::workspace::Outbox)
