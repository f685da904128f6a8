// "compound": several commands as one transaction, so one undo step, all or
// nothing (editor.h). A tool that makes several things at once (the car
// package's guides), or a script that wants one step, sends
//
//   {"name": "car package guides",
//    "steps": [{"command": "guide.create", "params": {...}}, {"command": ...}]}
//
// Each step runs as its command does on its own (its parameters decoded and
// checked), in order, against the one transaction; the first refusal refuses
// the whole compound, naming the step, and nothing is changed. Mirror twins
// are kept once, after the last step (Editor::execute). A step cannot refer to
// what an earlier step made (its id is not known when the compound is sent):
// use an edit script's {"created": N} for that.
#include <string>
#include <tuple>

#include "game/document/editor.h"

namespace spatial::document {
namespace {

constexpr std::size_t kMaxSteps = 10'000;
constexpr int kMaxDepth = 4;  // a compound of compounds of ...

struct Compound {
  std::string name;
  nlohmann::json steps;
  static constexpr auto fields() {
    return std::tuple{
        param::text("name", &Compound::name, "what the undo step is called (the history lists it)").required(),
        param::any("steps", &Compound::steps,
                   "[{\"command\": ID, \"params\": {...}}, ...]: the commands, run in order as one undo step")
            .required()};
  }
};

int depth = 0;  // compounds running inside one another (the main thread only, as the editor)

Status compound(CommandContext& ctx, const Compound& p) {
  const nlohmann::json& steps = p.steps;
  if (p.name.empty()) return make_error("name must not be empty");
  if (!steps.is_array() || steps.empty())
    return make_error("steps must be a non-empty list of {\"command\": ID, \"params\": {...}}, got " +
                      steps.dump().substr(0, 80));
  if (steps.size() > kMaxSteps)
    return make_error("steps has " + std::to_string(steps.size()) + " commands, more than the " +
                      std::to_string(kMaxSteps) + " allowed");
  if (depth >= kMaxDepth) return make_error("compounds nest at most " + std::to_string(kMaxDepth) + " deep");
  struct Nest {
    Nest() { ++depth; }
    ~Nest() { --depth; }
  } nest;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const nlohmann::json& step = steps[k];
    const std::string where = "steps[" + std::to_string(k) + "]";
    if (!step.is_object() || !step.contains("command") || !step["command"].is_string())
      return make_error(where + " must be {\"command\": ID, \"params\": {...}}, got " + step.dump().substr(0, 80));
    for (auto it = step.begin(); it != step.end(); ++it)
      if (it.key() != "command" && it.key() != "params")
        return make_error(where + " has '" + it.key() + "'; a step has only \"command\" and \"params\"");
    const std::string command = step["command"].get<std::string>();
    const CommandInfo* info = find_command(command);
    if (!info) return make_error(where + ": unknown command '" + command + "' (spatial-sketch commands lists them)");
    const nlohmann::json params = step.value("params", nlohmann::json::object());
    CommandContext inner{ctx.doc, ctx.tx, params, {}};
    if (Status s = info->run(inner); !s) return make_error(where + " (" + command + "): " + s.error().message);
    ctx.created.insert(ctx.created.end(), inner.created.begin(), inner.created.end());
  }
  return {};
}

}  // namespace
}  // namespace spatial::document

SPATIAL_REGISTER_TYPED_COMMAND("compound", "Several commands as one undo step, all or nothing",
                               spatial::document::Compound, spatial::document::compound)
