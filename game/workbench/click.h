#pragma once
// PenClick: what this frame's press of the pen meant, as decided by the
// command_switch tool (game::CommandSwitcher), for the Clean Up tools; a
// resource, action None when there was no press this frame.
#include <cstdint>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "game/document/document.h"
#include "game/switching/command_switcher.h"

namespace spatial::workbench {

// A knob of the selection's handle (select tool): turn the object about its
// centre, or scale it. A typed event between command_switch (which finds the
// knob under the press) and select (which drags it).
enum class HandleKind : std::uint8_t { None, Rotate, Scale };
[[nodiscard]] constexpr const char* to_string(HandleKind kind) {
  return kind == HandleKind::Rotate ? "rotate" : kind == HandleKind::Scale ? "scale" : "none";
}

struct PenClick {
  static constexpr std::string_view kTypeName = "workbench.PenClick";
  game::SwitchAction action = game::SwitchAction::None;
  glm::dvec3 position_mm{0.0};  // document coordinates (through the workspace); screen frame for menu clicks
  document::ObjectId object = 0;  // for Selected
  double time_s = 0.0;
  // A handle knob was pressed (action is then None).
  HandleKind handle = HandleKind::None;
  // A menu icon was clicked (action is then None): its action and value.
  std::string menu_action;
  nlohmann::json menu_value;
  // The non-dominant hand's click (aux): action Selected with the object it
  // picked (either mode), None with object 0 on empty space (drops the pick),
  // ToggledTool / ToggledMode near its shoulder.
  bool aux = false;
};

// A knob of the selection's handle (select tool), in the screen frame;
// command_switch tests presses against knobs right after the menu icons.
struct HandleKnob {
  static constexpr std::string_view kTypeName = "workbench.HandleKnob";
  HandleKind kind = HandleKind::None;
  glm::dvec3 position_mm{0.0};     // the knob
  glm::dvec3 centre_mm{0.0};       // the selected object's centre
  double ring_radius_mm = 0.0;
  double knob_radius_mm = 8.0;
  bool visible = false;
};

// The surface function (menu: RULED, T-TYPE, SWEEP, LOFT, COONS) that is
// picking curves, if any: written by the surface_build tool, read by select,
// which then only marks what is clicked (a drag may be the sweep's path).
// In the frame whose click completes the surface it still names the function
// (that click was a pick too); empty from the next frame on.
struct ArmedSurfaceFunction {
  static constexpr std::string_view kTypeName = "workbench.ArmedSurfaceFunction";
  std::string function;  // empty: none
};

// How select and clean_up_curve share a Clean Up click on empty space.
// command_switch's switcher (game::CommandSwitcher) counts a curve as begun
// after any click on empty space, but with an object selected that click only
// drops the selection (or grabs the selected object's point), and Esc may
// cancel a curve being clicked. select writes this (interaction phase), and
// clean_up_curve, which runs after it, reads it.
struct CleanUpClick {
  static constexpr std::string_view kTypeName = "workbench.CleanUpClick";
  // This frame's click, for clean_up_curve: AsSwitched: PenClick::action
  // stands; NoPoint: select took it (no curve point); Point: a curve point
  // there, whatever the action (a click select judged afresh, below).
  enum class Curve : std::uint8_t { AsSwitched, NoPoint, Point };
  Curve curve = Curve::AsSwitched;
  // Across frames: the switcher counts a curve that is not there, so select
  // judges the next AddedCurvePoint / FinishedCurve click afresh, as the
  // switcher would with no curve begun (an object there is selected; empty
  // space drops a selection, or else is a curve's first point).
  bool switcher_counts_a_curve = false;
};

}  // namespace spatial::workbench
