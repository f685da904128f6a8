#include "game/document/edit_script.h"

#include "engine/core/json_text.h"

namespace spatial::document {

using nlohmann::json;

namespace {

// {"created": N}: a reference to the Nth object the script created.
bool is_reference(const json& v) { return v.is_object() && v.size() == 1 && v.contains("created"); }

constexpr std::int64_t kMaxReference = 1'000'000'000;

// What is wrong with the references in `v`, or "".
std::string reference_problem(const json& v) {
  if (is_reference(v)) {
    const json& n = v["created"];
    const bool whole = n.is_number_unsigned()  ? n.get<std::uint64_t>() >= 1 && n.get<std::uint64_t>() <= kMaxReference
                       : n.is_number_integer() ? n.get<std::int64_t>() >= 1 && n.get<std::int64_t>() <= kMaxReference
                                               : false;
    return whole ? ""
                 : "{\"created\": N} names the Nth object the script created: N must be a whole number from 1, got " +
                       n.dump();
  }
  if (v.is_structured())
    for (const json& x : v)
      if (std::string p = reference_problem(x); !p.empty()) return p;
  return "";
}

// `v` with every reference replaced by the id it names.
Result<json> resolve_references(const json& v, const std::vector<ObjectId>* created) {
  if (is_reference(v)) {
    const auto n = v["created"].get<std::uint64_t>();
    if (!created) return make_error("a reference {\"created\": N} needs the script it is part of");
    if (n > created->size())
      return make_error("{\"created\": " + std::to_string(n) + "} names the script's object " + std::to_string(n) +
                        ", but its steps have created " + std::to_string(created->size()) + " so far");
    return json((*created)[n - 1]);
  }
  if (!v.is_structured()) return v;
  json out = v;
  if (v.is_array()) {
    for (std::size_t k = 0; k < v.size(); ++k) {
      auto r = resolve_references(v[k], created);
      if (!r) return r.error();
      out[k] = std::move(*r);
    }
  } else {
    for (auto it = v.begin(); it != v.end(); ++it) {
      auto r = resolve_references(it.value(), created);
      if (!r) return r.error();
      out[it.key()] = std::move(*r);
    }
  }
  return out;
}

}  // namespace

std::string edit_step_problem(const json& step) {
  if (!step.is_object()) return "must be an object like {\"command\": ..., \"params\": {...}} or {\"undo\": n}";
  for (const char* key : {"undo", "redo"}) {
    if (!step.contains(key)) continue;
    const json& n = step[key];
    const bool whole = n.is_number_unsigned() ? n.get<std::uint64_t>() <= std::uint64_t(kMaxScriptUndo)
                       : n.is_number_integer() ? n.get<std::int64_t>() >= 0 && n.get<std::int64_t>() <= kMaxScriptUndo
                                               : false;
    if (!whole)
      return std::string("\"") + key + "\" must be a whole number of steps from 0 to " +
             std::to_string(kMaxScriptUndo) + ", got " + n.dump();
    if (step.size() != 1) return std::string("a step with \"") + key + "\" takes nothing else";
    return "";
  }
  for (auto it = step.begin(); it != step.end(); ++it)
    if (it.key() != "command" && it.key() != "params" && it.key() != "merge")
      return "unknown field \"" + it.key() + "\" (a step has \"command\", \"params\" and \"merge\", or \"undo\" or \"redo\")";
  if (!step.contains("command") || !step["command"].is_string())
    return "needs a \"command\" name (or \"undo\" / \"redo\")";
  if (!find_command(step["command"].get<std::string>()))
    return "there is no command \"" + step["command"].get<std::string>() + "\"";
  if (step.contains("params") && !step["params"].is_object()) return "\"params\" must be an object";
  if (step.contains("params"))
    if (std::string problem = reference_problem(step["params"]); !problem.empty()) return problem;
  if (step.contains("merge") && !step["merge"].is_string()) return "\"merge\" must be a string";
  return "";
}

Result<json> parse_edit_script(std::string_view text, const std::string& name) {
  auto script = core::parse_json_text(text, name);
  if (!script) return script.error();
  if (!script->is_array()) return make_error(name + " must hold a JSON list of commands");
  for (std::size_t k = 0; k < script->size(); ++k)
    if (std::string problem = edit_step_problem((*script)[k]); !problem.empty())
      return make_error(name + " step " + std::to_string(k + 1) + ": " + problem + " (nothing was run)");
  return script;
}

Status run_edit_step(Editor& editor, const json& step, std::vector<ObjectId>* created) {
  if (std::string problem = edit_step_problem(step); !problem.empty()) return make_error(problem);
  Status s;
  if (step.contains("undo")) {
    for (std::int64_t i = 0; i < step["undo"].get<std::int64_t>() && s; ++i) s = editor.undo();
  } else if (step.contains("redo")) {
    for (std::int64_t i = 0; i < step["redo"].get<std::int64_t>() && s; ++i) s = editor.redo();
  } else {
    auto params = resolve_references(step.value("params", json::object()), created);
    if (!params) return params.error();
    auto r = editor.execute(step["command"].get<std::string>(), *params, step.value("merge", ""));
    if (!r)
      s = r.error();
    else if (created)
      created->insert(created->end(), r->created.begin(), r->created.end());
  }
  return s;
}

}  // namespace spatial::document
