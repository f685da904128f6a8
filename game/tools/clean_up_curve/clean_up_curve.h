#pragma once
// clean_up_curve: Clean Up's Generate Curve. Clicks on empty space (told by
// command_switch through workbench::PenClick) are the curve's passage points, shown as they are placed;
// the double-click on the last one makes the interpolating NURBS curve
// (`curve.create`, degree 3, or lower for fewer points). Switching mode or
// selecting an object drops an unfinished curve. With snapping on, points
// near another curve's end land exactly on it (and a click there starts a
// curve rather than selecting that one: how a Coons loop is closed), else
// points near a guide snap onto it (workbench/guides.h).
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

// The curve being placed (on one tool entity).
struct CurveDraft {
  static constexpr std::string_view kTypeName = "clean_up_curve.Draft";
  std::vector<glm::dvec3> points_mm;
};

struct CleanUpCurveSystem {
  static constexpr std::string_view kName = "clean_up_curve.place";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<workbench::PenClick, workbench::Workbench, workbench::Workspace, document::Guide,
                                document::Curve>;
  using Writes = frame::TypeList<CurveDraft, Outbox>;
  void run(frame::Context<CleanUpCurveSystem>& ctx);

 private:
  bool entity_made_ = false;
  std::uint64_t curves_ = 0;
};

void install_clean_up_curve(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::clean_up_curve
