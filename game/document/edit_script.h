#pragma once
// Edit scripts: the JSON lists `spatial-sketch edit --commands FILE` applies.
//   [{"command": "curve.create", "params": {...}, "merge": "drag-1"},
//    {"undo": 2}, {"redo": 1}, ...]
// The whole script is read and every step checked before any runs, so a
// typo in step 9 changes nothing; errors name the step (counted from 1).
//
// Object ids are not 1, 2, 3... (document.h: they carry the document's site
// and the session's block), so a step names an object an earlier step of the
// same script made by a reference, {"created": N}: the Nth object the
// script's commands created (counted from 1, in order, those of undone steps
// included), wherever an id goes in its params:
//   [{"command": "curve.create", "params": {"points": [...]}},
//    {"command": "curve.create", "params": {"points": [...]}},
//    {"command": "surface.create_ruled", "params": {"curves": [{"created": 1}, {"created": 2}]}}]
// Objects already in the document are named by their ids.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/result.h"
#include "game/document/editor.h"

namespace spatial::document {

// The most undo or redo steps one step of a script may ask for.
inline constexpr std::int64_t kMaxScriptUndo = 1'000'000;

// What is wrong with one step, or "" when it is well formed.
std::string edit_step_problem(const nlohmann::json& step);

// Parses `text` (named `name` in messages) and checks every step.
Result<nlohmann::json> parse_edit_script(std::string_view text, const std::string& name);

// Runs one checked step. `created`: the objects the script's steps have
// created so far, which its references name; what this step creates is
// appended. Without it a step with references is refused.
Status run_edit_step(Editor& editor, const nlohmann::json& step, std::vector<ObjectId>* created = nullptr);

}  // namespace spatial::document
