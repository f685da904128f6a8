#pragma once
// tape_line: the car designer's tape drawing, in Rough Sketch (pen tool
// "tape", key 5, the menu's TAPE icon).
//
// How the pen lays tape:
// - A click (press and release without moving more than kClickTravelMm on
//   the screen) pins the tape there: the first click starts it, every further
//   click adds a corner, and the tape runs straight between them. Between the
//   last pin and the pen a straight piece follows the pen, as a taut tape does.
// - Pressing and dragging bends the tape: the piece from the last pin to
//   where the button is released is a smooth curve through where the pen went
//   (the pressed point and the path, thinned to a few passage points).
// - A double-click (a second click within kDoubleClickS, where the first
//   was) ends the tape: its pieces become NURBS curves in one undo step
//   (`compound` of `curve.create`: consecutive straight pieces one degree-1
//   curve through their pins, each bent piece a cubic through its points), in
//   the pencil's colour and width, on the workbench's layer, mirrored when
//   mirror drawing is on. They are curves like any other: Clean Up selects,
//   drags, moves, copies and deletes them; undo takes the whole tape back.
// - With snapping on, every pin and passage point lands on the nearest curve
//   end or guide (workbench/guides.h), and a straight piece within
//   kAxisSnapDeg of a document axis (the car's length, width, height) is laid
//   exactly along it.
// - Choosing another tool keeps the tape (drawn fainter; the next click with
//   the tape goes on with it); Esc drops it (the descriptor's cancel hook).
// - A locked or hidden layer refuses every press (and the double-click's
//   end), and says why; the tape is kept for when the layer is editable again.
#include <cstdint>
#include <glm/vec3.hpp>
#include <string_view>
#include <vector>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "game/document/document.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::tape_line {

inline constexpr double kClickTravelMm = 4.0;  // screen mm: a press that moves less is a click
inline constexpr double kDoubleClickS = 0.45;
inline constexpr double kDoubleClickMm = 6.0;  // screen mm between the two clicks
inline constexpr double kAxisSnapDeg = 4.0;
inline constexpr std::size_t kMaxBendPoints = 5;  // passage points kept of a bend's path

struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "tape_line.Outbox";
};

// The tape being laid (a resource, so Esc can drop it between frames), in
// document coordinates. bends[i] holds the passage points between pins i and
// i + 1 (empty: straight).
struct TapeDraft {
  static constexpr std::string_view kTypeName = "tape_line.Draft";
  std::vector<glm::dvec3> pins_mm;
  std::vector<std::vector<glm::dvec3>> bends_mm;
  std::uint64_t dropped = 0;  // counts Esc's drops: a press held across one lays nothing on release
  [[nodiscard]] bool empty() const { return pins_mm.empty(); }
};

// One curve of a finished tape.
struct TapePiece {
  std::vector<glm::dvec3> points_mm;  // passage points
  int degree = 1;                     // 1: straight pieces through pins; 3: a bend
};
// A tape's curves: runs of straight pieces become one degree-1 curve, each bend a cubic.
std::vector<TapePiece> tape_pieces(const TapeDraft& draft);

// The passage points a bend from `start` to `end` keeps of the pen's path
// (the pressed point first): at most kMaxBendPoints, evenly spaced along the
// path, none within `min_gap_mm` of the one before it (`start` included) or of `end`.
std::vector<glm::dvec3> thin_bend(const glm::dvec3& start, const std::vector<glm::dvec3>& path, const glm::dvec3& end,
                                  double min_gap_mm);

// `to` moved so the straight piece from `from` lies along a document axis,
// when it is within kAxisSnapDeg of one; else `to`.
glm::dvec3 snap_along_axis(const glm::dvec3& from, const glm::dvec3& to);

// What the preview shows (on the tool's entity), in the screen frame.
struct TapePreview {
  static constexpr std::string_view kTypeName = "tape_line.Preview";
  std::vector<glm::vec3> laid_mm;  // the tape so far (bends evaluated)
  std::vector<glm::vec3> live_mm;  // from the last pin to the pen
  std::vector<glm::vec3> pins_mm;
  glm::vec4 colour{0.1f, 0.1f, 0.1f, 1.0f};
  float width_mm = 2.0f;
  bool chosen = false;  // the tape tool is the chosen one (else the kept tape, fainter)
};

struct TapeLineSystem {
  static constexpr std::string_view kName = "tape_line.lay";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, workbench::Workbench, workbench::Workspace, workbench::LayerState,
                                document::Guide, document::Curve>;
  using Writes = frame::TypeList<TapeDraft, TapePreview, Outbox>;
  void run(frame::Context<TapeLineSystem>& ctx);

 private:
  void release(frame::Context<TapeLineSystem>& ctx, const input::PenState& pen);
  void finish(frame::Context<TapeLineSystem>& ctx, double time_s);
  bool entity_made_ = false;
  bool was_down_ = false;
  bool press_ignored_ = false;  // refused (a locked layer) or the double-click that ended the tape
  glm::dvec3 press_screen_mm{0.0};
  double travel_mm_ = 0.0;                 // screen mm the pen moved while held
  std::vector<glm::dvec3> held_path_mm_;   // document coordinates, snapped
  glm::dvec3 last_click_screen_mm_{1e300};
  double last_click_s_ = -1e9;
  std::uint64_t dropped_at_press_ = 0;  // TapeDraft::dropped when the press began
};

// Esc: drops the tape being laid; "tape dropped", or null when there was none.
const char* cancel_tape(frame::Resources& resources);

void install_tape_line(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::tape_line
