#pragma once
// surface_build: Clean Up's surface functions. Choosing one from the menu
// (ruled, T-type, sweep, loft, Coons) arms it; then clicking curves picks
// them, in order, and as soon as the function has what it needs the surface
// is made (`surface.create_<function>` with the picked curves):
//   ruled 2 (the two edges), t_type 2 (profile, rail), sweep 2 (profile,
//   path), coons 4 (the boundary loop), loft 2 or more: clicking an already
//   picked curve again finishes the loft.
// The sweep also works as the paper has it: press on the basis curve and
// drag; the drag's path (from the press, resampled every path_spacing_mm)
// becomes the path curve and the surface in one undo step.
// Clicking something that is not a curve is ignored; leaving Clean Up or
// choosing another function starts over; Esc (the application calls disarm
// between frames) drops the armed function and its picks. The picked curves
// are marked where they were clicked.
#include <string>
#include <string_view>
#include <vector>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "game/document/document.h"
#include "game/workbench/click.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::surface_build {

struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "surface_build.Outbox";
};

struct SurfaceBuild {
  static constexpr std::string_view kTypeName = "surface_build.State";
  std::string function;  // empty: nothing armed
  std::vector<document::ObjectId> curves;
  std::vector<glm::dvec3> marks_mm;  // where each was clicked
  bool dragging_path = false;        // sweep: the press on the basis is still held
  std::vector<glm::dvec3> path_mm;   // ... and where the pen went (document)
};

// A dragged path as passage points: the first and last sample and points
// about `spacing` apart along it in between (at most `max_points`).
std::vector<glm::dvec3> resample_path(const std::vector<glm::dvec3>& path, double spacing, int max_points = 12);

// How many curves a function takes (0: open-ended, the loft).
int curves_needed(std::string_view function);

// The marks of the picked curves (one tool entity), in the screen frame.
struct PickMarks {
  static constexpr std::string_view kTypeName = "surface_build.PickMarks";
  std::vector<glm::vec3> points_mm;
};

struct SurfaceBuildSystem {
  static constexpr std::string_view kName = "surface_build.pick";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<workbench::PenClick, workbench::Workbench, document::Curve, document::DocObject,
                                input::PenState, workbench::Workspace>;
  using Writes = frame::TypeList<SurfaceBuild, Outbox, workbench::ArmedSurfaceFunction, PickMarks>;
  void run(frame::Context<SurfaceBuildSystem>& ctx);
  void pick(frame::Context<SurfaceBuildSystem>& ctx);
  bool marks_made = false;
  double min_path_mm = 20.0;  // shorter drags are clicks
  double path_spacing_mm = 25.0;
};

// Esc: drops the armed function and the curves it picked (between frames).
// Returns whether one was armed.
bool disarm(frame::Resources& resources);

void install_surface_build(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::surface_build
