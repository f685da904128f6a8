#pragma once
// workspace: the 3D mouse moves, turns and scales the workspace (the
// document -> screen transform), e.g. down to 1:2 for rough sketching and back
// to 1:1 for evaluation (the menu's 1:2 and 1:1 icons jump there). Its first
// two buttons are undo and redo. Axes (input::NavState, each in [-1, 1]):
//   translation x, y -> move along the screen's Y (right) and Z (up),
//   translation z    -> scale (push the cap down: smaller),
//   rotation x, y, z -> turn about the screen's Y, Z and X axes,
// all about the pivot (the middle of the pen's working space). While the cap
// is deflected `workspace.set` is queued every frame, merged into one undo
// step per movement.
#include <glm/vec3.hpp>
#include <string_view>

#include "engine/frame/frame_graph.h"
#include "engine/input/tracker_source.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::workspace {

struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "workspace.Outbox";
};

struct NavigationSettings {
  static constexpr std::string_view kTypeName = "workspace.NavigationSettings";
  double move_mm_per_s = 300.0;     // at full deflection
  double turn_deg_per_s = 90.0;
  double zoom_per_s = 1.0;          // scale x e^1 per second at full deflection
  double min_scale = 0.05, max_scale = 20.0;
  glm::dvec3 pivot_mm{150.0, 0.0, 0.0};
  std::uint32_t undo_button = 1u << 0, redo_button = 1u << 1;
};

// One frame's change of the workspace for a nav state held for dt seconds.
glm::dmat4 navigation_step(const input::NavState& nav, const NavigationSettings& s, double dt, double current_scale);

struct WorkspaceSystem {
  static constexpr std::string_view kName = "workspace.navigate";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::NavInput, NavigationSettings>;
  using Writes = frame::TypeList<workbench::Workspace, Outbox>;
  void run(frame::Context<WorkspaceSystem>& ctx);

 private:
  bool moving_ = false;
  std::uint64_t moves_ = 0;
  std::uint32_t buttons_was_ = 0;
};

void install_workspace(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::workspace
