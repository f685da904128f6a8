#pragma once
// Edit scripts: the JSON lists `spatial-sketch edit --commands FILE` applies.
//   [{"command": "curve.create", "params": {...}, "merge": "drag-1"},
//    {"undo": 2}, {"redo": 1}, ...]
// The whole script is read and every step checked before any runs, so a
// typo in step 9 changes nothing; errors name the step (counted from 1).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "engine/core/result.h"
#include "game/document/editor.h"

namespace spatial::document {

// The most undo or redo steps one step of a script may ask for.
inline constexpr std::int64_t kMaxScriptUndo = 1'000'000;

// What is wrong with one step, or "" when it is well formed.
std::string edit_step_problem(const nlohmann::json& step);

// Parses `text` (named `name` in messages) and checks every step.
Result<nlohmann::json> parse_edit_script(std::string_view text, const std::string& name);

// Runs one checked step.
Status run_edit_step(Editor& editor, const nlohmann::json& step);

}  // namespace spatial::document
