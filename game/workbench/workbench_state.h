#pragma once
// The designer's choices that come back when a document is reopened: mode,
// tool, pencil colour and width, snapping and the view cues. They are not
// part of the design (choosing a colour is no undo step), so they live in the
// document file's top-level "workbench" field, written by `run` when it saves
// and kept as they are by `edit` (an unknown top-level field to every other
// reader):
//   "workbench": {"mode": "clean_up", "tool": "select", "colour": [r, g, b, a],
//                 "width_mm": 2, "snapping": false, "view": {"grid": true, "shadow": true,
//                 "mirror_plane": true, "zebra": false, "zebra_stripes": 14}}
// Reading is lenient: a field that is missing keeps the workbench's value, and
// one that is malformed is skipped and named in the returned problems (the
// document still opens).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "game/workbench/workbench.h"

namespace spatial::workbench {

inline constexpr const char* kWorkbenchField = "workbench";

nlohmann::json workbench_state_json(const Workbench& bench);

// Applies what `state` holds to `bench`; returns what was wrong (nothing: empty).
std::vector<std::string> restore_workbench_state(const nlohmann::json& state, Workbench& bench);

}  // namespace spatial::workbench
