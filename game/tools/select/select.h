#pragma once
// select: Clean Up's Select Object. A click on an object (told by
// command_switch through workbench::PenClick) selects it; dragging on without
// releasing does what the drag gesture says (game::DragGestureSystem): a plain
// drag moves the object by the pen's displacement (`object.move`), a loop at
// the start copies it to where the button is released (`object.copy`), a
// shake deletes it (`object.delete`). Each is one undo step. When the gesture
// fell back to a move (game::DragGesture::fallback: a loop not closed, a
// shake too weak), the designer is told so (outbox notice).
//
// The selected object is highlighted in the selection colour: a rim around a
// curve, stroke or ribbon (a wider tube just behind it, as the eyes see it);
// a surface's boundary, and its control points (drawn on top, to be grabbed). A marker
// at the pen shows what is held while an object or a point is dragged, and
// only then. A selection whose object is gone (undone, deleted) is dropped.
//
// With an object selected, a click on empty space only drops the selection:
// no curve point is placed (workbench::CleanUpClick tells clean_up_curve).
// Esc drops the selection (the application calls deselect between frames).
//
// A press within Workbench::point_grab_mm of the selected object's passage
// point (curve) or control point (surface) grabs that point, even where
// another object (a surface's edge curve) or empty space is under the pen;
// a press on an object's point selects it and grabs the point. The drag edits
// it live (`curve.move_point` / `surface.move_point` every frame, merged into
// one undo step; the surface re-tessellated incrementally by the view).
// With an object selected, the menu's colour and width icons restyle it
// (`object.set_style`) and TO LAYER moves it to the active layer
// (`object.set_layer`). The non-dominant hand's click (command_switch) picks
// an object for that in either mode: a stroke or ribbon in Rough Sketch too.
// While a surface function is armed (surface_build is picking curves, and a
// drag may be the sweep's path) a click only marks the curve: nothing is
// moved, copied or deleted; once the function is done (or disarmed) the mark
// is dropped, so the click after a surface is made starts a curve.
//
// A selected curve or surface shows a handle: a ring around it (in the plane
// of the screen) with a rotate knob on the ring's right and a scale knob on
// its top. Dragging the rotate knob turns the object about its centre around
// the viewing axis; dragging the scale knob resizes it about its centre by
// the ratio of the knob's distances from it (`object.move` with a matrix
// every frame, one undo step per drag). The handle is sized to the view: the
// knobs subtend a constant angle at the eyes, the ring fits the object but
// spans at most kMaxRingFraction of the screen's smaller side, and the knobs
// are kept inside the screen rectangle (as the eyes see them). A dragged knob
// stays under the pen.
#include <glm/vec3.hpp>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "engine/input/tracker_frame.h"
#include "engine/render/render_prep.h"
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
  // A handle drag (Rotate or Scale, about centre_mm, document coordinates), or None.
  workbench::HandleKind handle = workbench::HandleKind::None;
  glm::dvec3 centre_mm{0.0};
  glm::dvec3 handle_last_mm{0.0};
  game::Gesture last_gesture = game::Gesture::Undecided;  // of the last finished drag
  bool aux_pick = false;  // picked by the non-dominant hand: kept in Rough Sketch too, never dragged
  bool mark = false;      // a curve picked for the armed surface function: dropped when it is done
  // At the desktop (ViewRay picking) a grabbed point moves under the cursor at
  // its own depth: the screen X of the plane it is dragged in; NaN at the wall
  // (it follows the pen tip).
  double drag_depth_x = std::numeric_limits<double>::quiet_NaN();
};

// What is held while dragging (one tool entity): at the pen, hidden otherwise.
struct SelectionMarker {
  static constexpr std::string_view kTypeName = "select.Marker";
  glm::vec3 at_mm{0.0f};
  bool visible = false;
};

// The selected object's highlight (one tool entity), in the screen frame.
struct SelectionHighlight {
  static constexpr std::string_view kTypeName = "select.Highlight";
  std::vector<glm::vec3> outline_mm;  // along the object (a surface: around its boundary)
  bool closed = false;
  float width_mm = 4.0f;                     // the halo's width as drawn
  std::vector<glm::vec3> control_points_mm;  // a surface's control points
  float point_diameter_mm = 5.0f;
  bool visible = false;
  friend bool operator==(const SelectionHighlight&, const SelectionHighlight&) = default;
};

struct SelectSystem {
  static constexpr std::string_view kName = "select.drag";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads =
      frame::TypeList<workbench::PenClick, workbench::Workbench, input::PenState, game::DragGesture, document::Curve,
                      document::Surface, document::DocObject, document::Guide, document::LayerRef, workbench::Workspace,
                      workbench::HandleKnob, workbench::ArmedSurfaceFunction, workbench::LayerState, input::EyePoints>;
  using Writes = frame::TypeList<Selection, SelectionMarker, Outbox, workbench::CleanUpClick>;
  void run(frame::Context<SelectSystem>& ctx);

 private:
  struct Grab {
    int i = -1, j = -1;
    bool surface = false;
    glm::dvec3 point{0.0};  // where the grabbed point is (document)
  };
  Grab grab_point(frame::Context<SelectSystem>& ctx, document::ObjectId object, const glm::dvec3& at,
                  double radius) const;
  // What command_switch would pick at `at` (document) with no curve begun: 0 for empty space.
  document::ObjectId pick_afresh(frame::Context<SelectSystem>& ctx, const glm::dvec3& at) const;
  void start_point_drag(Selection& sel, const Grab& g, const glm::dvec3& at, double drag_depth_x);
  void handle_click(frame::Context<SelectSystem>& ctx, Selection& sel);
  bool marker_made_ = false;
  double min_move_mm_ = 1.0;  // a click without a drag does not move
  std::uint64_t point_drags_ = 0;
  bool point_moved_ = false;  // the grabbed point has followed the pen (it moved far enough)
  glm::dvec3 last_point_mm_{0.0};
};

// How big the handle is drawn (see the header comment).
inline constexpr double kKnobAngle = 0.011;      // the knob's radius over its distance from the eyes (0.63 degrees)
inline constexpr double kMaxRingFraction = 0.4;  // the ring's diameter, as the eyes see it on the screen
inline constexpr double kRingMarginKnobs = 2.0;  // the ring clears the object by this many knob radii

// Modeling phase: places the handle's knobs for the selection (document
// geometry, through the workspace, sized to the view), for the next frame's
// clicks and the view, and the selection's highlight.
// Publishes the selection as the workspace's navigation focus (modeling
// phase, so the workspace tool reads it in the next frame's interaction).
struct FocusSystem {
  static constexpr std::string_view kName = "select.focus";
  static constexpr frame::Phase kPhase = frame::Phase::Modeling;
  using Reads = frame::TypeList<Selection>;
  using Writes = frame::TypeList<workbench::NavigationFocus>;
  void run(frame::Context<FocusSystem>& ctx) {
    const Selection& sel = ctx.resource<const Selection>();
    ctx.resource<workbench::NavigationFocus>().object = sel.mark || sel.aux_pick ? 0 : sel.object;
  }
};

struct HandleSystem {
  static constexpr std::string_view kName = "select.handles";
  static constexpr frame::Phase kPhase = frame::Phase::Modeling;
  using Reads = frame::TypeList<Selection, workbench::Workspace, document::Curve, document::Surface, document::Stroke,
                                document::Ribbon, document::Style, document::DocObject, input::PenState,
                                input::EyePoints, render::ViewSetup>;
  using Writes = frame::TypeList<workbench::HandleKnob, SelectionHighlight>;
  void run(frame::Context<HandleSystem>& ctx);

 private:
  bool made_ = false;
  double drag_ring_mm_ = 0.0;  // the ring's radius when a handle drag began
  bool was_handle_drag_ = false;
};

// Where the handle goes for an object of this centre and radius (screen frame)
// seen from `eye` on `screen`: the ring's radius, the knobs' radius and
// positions (rotate, scale), each kept inside the screen as seen from the eye.
struct HandleLayout {
  double ring_radius_mm = 0.0, knob_radius_mm = 0.0;
  glm::dvec3 rotate_mm{0.0}, scale_mm{0.0};
};
HandleLayout handle_layout(const glm::dvec3& centre, double radius, const glm::dvec3& eye,
                           const render::ScreenRect& screen);
// `p` moved, at its own depth (X), so that the eyes see it inside the screen
// rectangle shrunk by `margin_mm` (measured on the screen).
glm::dvec3 keep_on_screen(const glm::dvec3& p, const glm::dvec3& eye, const render::ScreenRect& screen,
                          double margin_mm);

// The centre and radius of an object's control geometry (document coordinates); radius 0 if none.
std::pair<glm::dvec3, double> object_extent(const std::vector<glm::dvec3>& points);

// Esc: drops the selection (between frames). Returns whether something was selected.
bool deselect(frame::Resources& resources);

void install_select(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::select
