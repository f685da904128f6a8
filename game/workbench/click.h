#pragma once
// PenClick: what this frame's press of the pen meant, as decided by the
// command_switch tool (game::CommandSwitcher), for the Clean Up tools; a
// resource, action None when there was no press this frame.
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "game/document/document.h"
#include "game/switching/command_switcher.h"

namespace spatial::workbench {

struct PenClick {
  static constexpr std::string_view kTypeName = "workbench.PenClick";
  game::SwitchAction action = game::SwitchAction::None;
  glm::dvec3 position_mm{0.0};  // document coordinates (through the workspace); screen frame for menu clicks
  document::ObjectId object = 0;  // for Selected
  double time_s = 0.0;
  // A handle knob was pressed (action is then None): "rotate" or "scale".
  std::string handle;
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
  std::string kind;                // "rotate" or "scale"
  glm::dvec3 position_mm{0.0};     // the knob
  glm::dvec3 centre_mm{0.0};       // the selected object's centre
  double ring_radius_mm = 0.0;
  double knob_radius_mm = 8.0;
  bool visible = false;
};

// The surface function (menu: RULED, T-TYPE, SWEEP, LOFT, COONS) that is
// picking curves, if any: written by the surface_build tool, read by select,
// which then only marks what is clicked (a drag may be the sweep's path).
struct ArmedSurfaceFunction {
  static constexpr std::string_view kTypeName = "workbench.ArmedSurfaceFunction";
  std::string function;  // empty: none
};

}  // namespace spatial::workbench
