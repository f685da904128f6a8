#pragma once
// select: Clean Up's Select Object. A click on an object (told by
// command_switch through workbench::PenClick) selects it; dragging on without
// releasing does what the drag gesture says (game::DragGestureSystem): a plain
// drag moves the object by the pen's displacement (`object.move`), a loop at
// the start copies it to where the button is released (`object.copy`), a
// shake deletes it (`object.delete`). Each is one undo step. A click on
// empty space (the start of a new curve) clears the selection. The selected
// object is marked by a highlight at the click point.
//
// A click within Workbench::point_grab_mm of a curve's passage point or a
// surface's control point grabs that point instead: the drag edits it in
// real time (`curve.move_point` / `surface.move_point` every frame, merged
// into one undo step; the surface re-tessellated incrementally by the view).
// With an object selected, the menu's colour and width icons restyle it
// (`object.set_style`) and TO LAYER moves it to the active layer
// (`object.set_layer`). The non-dominant hand's click (command_switch) picks
// an object for that in either mode: a stroke or ribbon in Rough Sketch too. While a surface function is armed (surface_build is
// picking curves, and a drag may be the sweep's path) a click only marks the
// curve: nothing is moved, copied or deleted.
//
// A selected curve or surface shows a handle: a ring around it (in the plane
// facing the viewer) with a rotate knob on the ring's right and a scale knob
// on its top. Dragging the rotate knob turns the object about its centre
// around the viewing axis; dragging the scale knob resizes it about its
// centre by the ratio of the knob's distances from it (`object.move` with a
// matrix every frame, one undo step per drag).
#include <glm/vec3.hpp>
#include <string_view>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "game/gesture/drag_gesture_system.h"
#include "game/workbench/click.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::select {

struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "select.Outbox";
};

struct Selection {
  static constexpr std::string_view kTypeName = "select.Selection";
  document::ObjectId object = 0;
  glm::dvec3 grabbed_at_mm{0.0};  // where it was clicked
  bool dragging = false;
  // A grabbed passage point (curve: index i) or control point (surface: i, j); -1: none.
  int point_i = -1, point_j = -1;
  bool surface_point = false;
  // A handle drag: "rotate" or "scale", about centre_mm (document coordinates).
  std::string handle;
  glm::dvec3 centre_mm{0.0};
  glm::dvec3 handle_last_mm{0.0};
  game::Gesture last_gesture = game::Gesture::Undecided;  // of the last finished drag
  bool aux_pick = false;  // picked by the non-dominant hand: kept in Rough Sketch too, never dragged
};

// The highlight (one tool entity).
struct SelectionMarker {
  static constexpr std::string_view kTypeName = "select.Marker";
  glm::vec3 at_mm{0.0f};
  bool visible = false;
};

struct SelectSystem {
  static constexpr std::string_view kName = "select.drag";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<workbench::PenClick, workbench::Workbench, input::PenState, game::DragGesture,
                                document::Curve, document::Surface, document::DocObject, document::Guide,
                                workbench::Workspace, workbench::HandleKnob, workbench::ArmedSurfaceFunction,
                                workbench::LayerState>;
  using Writes = frame::TypeList<Selection, SelectionMarker, Outbox>;
  void run(frame::Context<SelectSystem>& ctx);

 private:
  void grab_point(frame::Context<SelectSystem>& ctx, Selection& sel, double radius);
  bool marker_made_ = false;
  double min_move_mm_ = 1.0;  // a click without a drag does not move
  std::uint64_t point_drags_ = 0;
  glm::dvec3 last_point_mm_{0.0};
};

// Modeling phase: places the handle's knobs for the selection (document
// geometry, through the workspace), for the next frame's clicks and the view.
struct HandleSystem {
  static constexpr std::string_view kName = "select.handles";
  static constexpr frame::Phase kPhase = frame::Phase::Modeling;
  using Reads = frame::TypeList<Selection, workbench::Workspace, document::Curve, document::Surface, document::DocObject>;
  using Writes = frame::TypeList<workbench::HandleKnob>;
  void run(frame::Context<HandleSystem>& ctx);

 private:
  bool made_ = false;
};

// The centre and radius of an object's control geometry (document coordinates); radius 0 if none.
std::pair<glm::dvec3, double> object_extent(const std::vector<glm::dvec3>& points);

void install_select(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::select
