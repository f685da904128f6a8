#pragma once
// eraser: Rough Sketch's eraser. While the pen's primary button is held with
// the eraser chosen, every stroke sample within eraser_radius_mm of the pen
// tip is rubbed out: the touched run of samples is removed and what remains
// before and after it stays as separate strokes (`stroke.erase_part`). One
// rub (press to release) is one undo step. The eraser shows as a disc of its
// radius at the pen tip. Objects on hidden or locked layers are out of its
// reach (nothing is queued for them).
#include <glm/vec3.hpp>
#include <string_view>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "game/document/document.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::eraser {

// The commands this tool queued this frame (drained by workbench::Session::apply).
struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "eraser.Outbox";
};

struct EraserCursor {
  static constexpr std::string_view kTypeName = "eraser.Cursor";
  glm::vec3 position_mm{0.0f};
  float radius_mm = 8.0f;
  bool visible = false;
};

struct EraserSystem {
  static constexpr std::string_view kName = "eraser.rub";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, workbench::Workbench, workbench::Workspace, document::Stroke,
                                document::Ribbon, document::DocObject, document::LayerRef, workbench::LayerState>;
  using Writes = frame::TypeList<Outbox, EraserCursor>;
  void run(frame::Context<EraserSystem>& ctx);

 private:
  bool cursor_made_ = false;
  bool rubbing_ = false;
  std::uint64_t rubs_ = 0;
};

// The first run of consecutive samples touched by a sphere of `radius` at
// `tip` (a sample, or a segment to a neighbour, within the radius), or nothing.
struct SampleRun {
  std::size_t from = 0, to = 0;
  bool found = false;
};
SampleRun touched_run(const std::vector<document::PenSample>& samples, const glm::dvec3& tip, double radius);

void install_eraser(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::eraser
