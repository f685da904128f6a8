// spatial-sketch commands [COMMAND...] [--json]: the document commands
// (editor.h) and their parameters, from the schemas their typed parameter
// structs generate (command_params.h). Plain text for people; --json gives
// {"commands": [{"id", "summary", "parameters": JSON Schema}, ...]} for tools.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "engine/cli/subcommand.h"
#include "engine/core/format.h"
#include "game/document/editor.h"

namespace spatial::document {
namespace {

using nlohmann::json;

std::string bound(const json& v) { return v.is_number() ? format_number(v.get<double>()) : v.dump(); }

// A field's type in a few words, from its schema.
std::string type_of(const json& s) {
  if (s.contains("oneOf")) return "an object id, or a list of them";
  const std::string t = s.value("type", "");
  auto range = [&](const json& j) {
    std::string lo, hi = j.contains("maximum") ? bound(j["maximum"]) + "]" : "inf)";
    if (j.contains("exclusiveMinimum")) lo = "(" + bound(j["exclusiveMinimum"]);
    else if (j.contains("minimum")) lo = "[" + bound(j["minimum"]);
    else lo = "(-inf";
    return lo + ", " + hi;
  };
  if (t == "boolean") return "true or false";
  if (t == "string") return "a string";
  if (t == "integer") {
    if (s.value("maximum", 0.0) > 1e15) return "an object id";
    return s.contains("maximum") ? "an integer in " + range(s) : "an integer >= 0";
  }
  if (t == "number") return "a number in " + range(s);
  if (t == "array") {
    const json& item = s.value("items", json::object());
    const std::string limit = s.contains("maxItems") && !s.contains("minItems") &&
                                      s["maxItems"].get<double>() < 1e15
                                  ? " (at most " + bound(s["maxItems"]) + ")"
                                  : "";
    if (s.contains("minItems") && s["minItems"] == s.value("maxItems", json())) {
      const int n = s["minItems"].get<int>();
      if (n == 3) return "[x, y, z]";
      if (n == 4 && item.value("maximum", 0.0) == 1.0) return "[r, g, b, a], each in [0, 1]";
      if (n == 4) return "[nx, ny, nz, d]";
      return std::to_string(n) + " numbers";
    }
    if (item.value("type", "") == "array" && item.value("minItems", 0) == 3) return "a list of [x, y, z]" + limit;
    if (item.value("type", "") == "array") return "a list of pen samples" + limit;
    if (item.value("type", "") == "number") return "a list of numbers in " + range(item) + limit;
    return "a list" + limit;
  }
  return "any JSON";
}

void print_text(const CommandInfo& c) {
  std::printf("%.*s\n  %.*s\n", static_cast<int>(c.id.size()), c.id.data(), static_cast<int>(c.summary.size()),
              c.summary.data());
  if (!c.schema) {
    std::printf("  (its parameters are read by the command itself)\n");
    return;
  }
  const json s = c.schema();
  const json& props = s["properties"];
  if (props.empty()) std::printf("  (no parameters)\n");
  std::vector<std::string> required;
  if (s.contains("required")) required = s["required"].get<std::vector<std::string>>();
  // Required ones first, then the others, each group by name.
  for (bool want : {true, false})
    for (auto it = props.begin(); it != props.end(); ++it) {
      const bool req = std::find(required.begin(), required.end(), it.key()) != required.end();
      if (req != want) continue;
      std::printf("  %-22s %s%s: %s\n", it.key().c_str(), req ? "required, " : "", type_of(*it).c_str(),
                  it->value("description", "").c_str());
    }
}

class CommandsCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("COMMAND", names_, "Commands to describe (default: all)");
    app.add_flag("--json", json_, "Print the commands' parameter schemas (JSON Schema) as JSON");
  }
  int run() override {
    std::vector<const CommandInfo*> all;
    for (const CommandInfo& c : CommandRegistry::entries()) all.push_back(&c);
    std::sort(all.begin(), all.end(), [](const CommandInfo* a, const CommandInfo* b) { return a->id < b->id; });
    std::vector<const CommandInfo*> chosen;
    for (const std::string& n : names_) {
      const CommandInfo* c = find_command(n);
      if (!c) {
        std::cerr << "spatial-sketch commands: error: there is no command '" << n
                  << "' (spatial-sketch commands lists them)\n";
        return cli::kExitFailure;
      }
      chosen.push_back(c);
    }
    if (names_.empty()) chosen = all;
    if (json_) {
      json out = json::array();
      for (const CommandInfo* c : chosen)
        out.push_back({{"id", c->id}, {"summary", c->summary}, {"parameters", c->schema ? c->schema() : json()}});
      std::printf("%s\n", json{{"commands", out}}.dump(2).c_str());
      return cli::kExitOk;
    }
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      if (k) std::printf("\n");
      print_text(*chosen[k]);
    }
    return cli::kExitOk;
  }

 private:
  std::vector<std::string> names_;
  bool json_ = false;
};

}  // namespace
}  // namespace spatial::document

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "commands",
                            "The document commands and their parameters (the schemas edit scripts follow)",
                            spatial::document::CommandsCommand)
