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
  // A menu icon was clicked (action is then None): its action and value.
  std::string menu_action;
  nlohmann::json menu_value;
};

}  // namespace spatial::workbench
