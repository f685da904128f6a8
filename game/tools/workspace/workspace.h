#pragma once
// workspace: the 3D mouse moves, turns and scales the workspace (the
// document -> screen transform), e.g. down to 1:2 for rough sketching and back
// to 1:1 for evaluation (the menu's 1:2 and 1:1 icons jump there). Axes
// (input::NavState, each in [-1, 1]; the desktop's arrow keys give 0.6):
//   translation x, y -> move along the screen's Y (right) and Z (up),
//   translation z    -> scale (push the cap down: smaller),
//   rotation x, y, z -> turn about the screen's Y, Z and X axes.
// Turning and scaling go about the selected object's centre, or with nothing
// selected the model's (the middle of the bounding box of the design's objects
// on visible layers), taken when a movement starts, so what the designer looks
// at stays where it is on the screen and is never swung out of view; with no
// design, about the middle of the pen's working space.
// Rates are bounded (NavigationSettings: a quarter turn takes 1.2 s at full
// deflection, the scale halves in about 1 s) and eased: they follow the
// deflection with a time constant, in and out, so a tap is a nudge. While the
// workspace moves, `workspace.set` is queued every frame, merged into one undo
// step per movement; an undo or redo button stops the movement at once.
// Buttons: 1 undo, 2 redo, 3 frame all, 4 reset view (ViewCommands; the
// application frames, it knows the screen and the head).
#include <glm/vec3.hpp>
#include <optional>
#include <string_view>

#include "engine/frame/frame_graph.h"
#include "engine/input/tracker_source.h"
#include "game/document/document.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::workspace {

struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "workspace.Outbox";
};

struct NavigationSettings {
  static constexpr std::string_view kTypeName = "workspace.NavigationSettings";
  double move_mm_per_s = 300.0;  // at full deflection
  double turn_deg_per_s = 75.0;  // a quarter turn in 1.2 s (the keys: 2 s)
  double zoom_per_s = 0.7;       // scale x e^0.7 (about 2) per second at full deflection
  double ease_in_s = 0.2;        // the rates follow a growing deflection with this time constant,
  double ease_out_s = 0.08;      // and a falling one with this (a released cap stops within about 0.3 s)
  double min_scale = 0.05, max_scale = 20.0;
  glm::dvec3 pivot_mm{150.0, 0.0, 0.0};  // with no design: the middle of the pen's working space
  std::uint32_t undo_button = 1u << 0, redo_button = 1u << 1;
  std::uint32_t frame_all_button = 1u << 2, reset_view_button = 1u << 3;
};

// What the 3D mouse's view buttons asked for this frame; the application
// performs it after the frame and resets it to None.
struct ViewCommands {
  static constexpr std::string_view kTypeName = "workspace.ViewCommands";
  workbench::Workbench::ViewRequest request = workbench::Workbench::ViewRequest::None;
};

// One frame's change of the workspace for rates (a NavState's axes) held for
// dt seconds, turning and scaling about `pivot_mm` (screen frame).
glm::dmat4 navigation_step(const input::NavState& rates, const NavigationSettings& s, double dt, double current_scale,
                           const glm::dvec3& pivot_mm);

// The eased rates: `rates` moved toward the deflection `target` over dt, with
// time constant s.ease_in_s where the deflection grows and s.ease_out_s where
// it falls; within 2% of the target they settle on it.
input::NavState eased_rates(const input::NavState& rates, const input::NavState& target, const NavigationSettings& s,
                            double dt);

struct WorkspaceSystem {
  static constexpr std::string_view kName = "workspace.navigate";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::NavInput, NavigationSettings, workbench::LayerState, workbench::NavigationFocus,
                                document::DocObject, document::LayerRef, document::Stroke, document::Ribbon,
                                document::Curve, document::Surface>;
  using Writes = frame::TypeList<workbench::Workspace, Outbox, ViewCommands>;
  void run(frame::Context<WorkspaceSystem>& ctx);

 private:
  bool moving_ = false;
  std::uint64_t moves_ = 0;
  std::uint32_t buttons_was_ = 0;
  input::NavState rates_{};
  glm::dvec3 pivot_doc_{0.0};  // the movement's pivot, in document mm
};

void install_workspace(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::workspace
