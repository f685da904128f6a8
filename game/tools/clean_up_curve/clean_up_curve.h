#pragma once
// clean_up_curve: Clean Up's Generate Curve. Clicks on empty space (told by
// command_switch through workbench::PenClick) are the curve's passage points,
// shown as they are placed; the double-click on the last one makes the
// interpolating NURBS curve (`curve.create`, degree 3, or lower for fewer
// points). With snapping on, points near another curve's end land exactly on
// it (and a click there starts a curve rather than selecting that one: how a
// Coons loop is closed), else points near a guide snap onto it
// (workbench/guides.h).
//
// What happens to a curve in progress:
// - With an object selected, a click on empty space only drops the selection
//   (select says so through workbench::CleanUpClick): no point is placed.
// - Leaving Clean Up (the shoulder click, Tab, the menu) keeps the clicked
//   points: they stay shown, the designer is told ("curve in progress kept: 3
//   points"), and the next click on empty space back in Clean Up continues
//   the curve. Selecting an object meanwhile keeps it too.
// - Esc (the application calls cancel_curve_in_progress between frames)
//   drops it.
#include <glm/vec3.hpp>
#include <string_view>
#include <vector>

#include "engine/frame/frame_graph.h"
#include "game/workbench/click.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::clean_up_curve {

struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "clean_up_curve.Outbox";
};

// The curve being placed (a resource, so the application can cancel it between frames).
struct CurveDraft {
  static constexpr std::string_view kTypeName = "clean_up_curve.Draft";
  std::vector<glm::dvec3> points_mm;  // document coordinates
  bool kept = false;                  // kept over a spell out of Clean Up (told once)
};

// What the preview shows of the draft (on one tool entity), in the screen frame.
struct DraftPreview {
  static constexpr std::string_view kTypeName = "clean_up_curve.DraftPreview";
  std::vector<glm::vec3> points_mm;
  bool kept = false;  // out of Clean Up: drawn fainter
};

struct CleanUpCurveSystem {
  static constexpr std::string_view kName = "clean_up_curve.place";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<workbench::PenClick, workbench::Workbench, workbench::Workspace, document::Guide,
                                document::Curve, workbench::CleanUpClick>;
  using Writes = frame::TypeList<CurveDraft, DraftPreview, Outbox>;
  void run(frame::Context<CleanUpCurveSystem>& ctx);

 private:
  bool entity_made_ = false;
  bool was_clean_up_ = false;
  std::uint64_t curves_ = 0;
};

// Esc: drops the curve being clicked, if any (between frames). Returns whether there was one.
bool cancel_curve_in_progress(frame::Resources& resources);

void install_clean_up_curve(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::clean_up_curve
