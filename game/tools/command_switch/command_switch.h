#pragma once
// command_switch: the paper's command switching (section 3.3) on the
// workbench. At each press of the pen's primary button it asks the
// game::CommandSwitcher what the click means: near the dominant shoulder it
// toggles Rough Sketch / Clean Up; in Clean Up a click on empty space starts
// or extends a curve (a double-click finishes it) and a click on a curve or
// surface (picked within Workbench::pick_radius_mm) selects it. The rough
// sketch (strokes, ribbons) is the reference Clean Up traces, so a click on it
// places a feature point rather than selecting it (the paper: "clicking
// points, referring to the rough sketch"). The meaning is
// published in the workbench::PenClick resource for the Clean Up tools, and presses that
// were commands are marked consumed so the drawing tools ignore them.
// Before all that, a press on a floating-menu icon (workbench::MenuIcon)
// applies the icon's action (workbench/menu.h) and is reported as a menu click.
//
// Where the press points (Workbench::picking): at the wall by the pen tip's 3D
// distance (Proximity); at the desktop (ViewRay) along the ray from the eye
// through the tip, so what is under the cursor is clicked at any pen depth:
// icons the ray passes through, knobs it passes within their radius of (or
// the pixel tolerance), objects by workbench::pick_along_ray. Snapping onto a
// curve's end stays by 3D distance in both.
//
// The non-dominant hand's click (kAuxPrimary, at the aux sensor; at the
// desktop shift+left at the pen): near its own shoulder it switches the
// Rough Sketch tool between sketching and the eraser, or leaves Clean Up (the
// paper, 3.3); elsewhere, in either mode, it picks the object there (strokes
// and ribbons first in Rough Sketch, curves and surfaces in Clean Up) so the
// menu's colour, width and TO LAYER icons change its properties.
#include <glm/vec3.hpp>
#include <string_view>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "engine/input/tracker_frame.h"
#include "game/document/document.h"
#include "game/switching/command_switcher.h"
#include "game/workbench/click.h"
#include "game/workbench/menu.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::command_switch {

// Document commands from menu icons (a new layer, mirror on/off).
struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "command_switch.Outbox";
};

struct CommandSwitchSystem {
  static constexpr std::string_view kName = "command_switch.click";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, input::EyePoints, document::Curve, document::Surface,
                                document::DocObject, workbench::MenuIcon, workbench::Workspace, workbench::HandleKnob,
                                workbench::LayerState, document::Stroke, document::Ribbon, document::LayerRef>;
  using Writes = frame::TypeList<workbench::Workbench, workbench::PenClick, Outbox>;
  void run(frame::Context<CommandSwitchSystem>& ctx);

  game::CommandSwitcher switcher;

 private:
  void aux_click(frame::Context<CommandSwitchSystem>& ctx, const input::PenState& pen, workbench::Workbench& bench,
                 workbench::PenClick& click);
  bool was_down_ = false, aux_was_down_ = false;
  workbench::ToolId last_sketch_tool_ = "line";  // the last Draws tool (pen_tools.h) chosen
};

void install_command_switch(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::command_switch
