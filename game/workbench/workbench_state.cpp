#include "game/workbench/workbench_state.h"

#include <cmath>

namespace spatial::workbench {
namespace {

const char* mode_name(Mode m) { return m == Mode::RoughSketch ? "rough_sketch" : "clean_up"; }

bool finite_in(const nlohmann::json& v, double lo, double hi) {
  return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() >= lo && v.get<double>() <= hi;
}

}  // namespace

nlohmann::json workbench_state_json(const Workbench& bench) {
  return {{"mode", mode_name(bench.mode)},
          {"tool", bench.tool},
          {"colour", {bench.colour.r, bench.colour.g, bench.colour.b, bench.colour.a}},
          {"width_mm", bench.width_mm},
          {"snapping", bench.snapping},
          {"view",
           {{"grid", bench.view.floor_grid},
            {"shadow", bench.view.pen_shadow},
            {"mirror_plane", bench.view.mirror_plane},
            {"zebra", bench.view.zebra},
            {"zebra_stripes", bench.view.zebra_stripes}}}};
}

std::vector<std::string> restore_workbench_state(const nlohmann::json& state, Workbench& bench) {
  std::vector<std::string> problems;
  if (!state.is_object()) return {"\"workbench\" is not an object; the default tool and colour are used"};
  auto bad = [&](const std::string& field, const nlohmann::json& v, const char* want) {
    problems.push_back("workbench." + field + " " + v.dump() + " is not " + want + "; kept the default");
  };
  if (auto it = state.find("mode"); it != state.end()) {
    if (*it == "rough_sketch")
      bench.mode = Mode::RoughSketch;
    else if (*it == "clean_up")
      bench.mode = Mode::CleanUp;
    else
      bad("mode", *it, "rough_sketch or clean_up");
  }
  if (auto it = state.find("tool"); it != state.end()) {
    if (!it->is_string() || !choose_tool(bench, it->get<std::string>()))
      bad("tool", *it, ("a pen tool of this build (" + pen_tool_ids_text() + ")").c_str());
  }
  // The mode follows the tool (its descriptor's), as the menu and the keys set them.
  if (const PenToolDescriptor* tool = find_pen_tool(bench.tool)) bench.mode = tool->mode;
  if (auto it = state.find("colour"); it != state.end()) {
    bool ok = it->is_array() && it->size() == 4;
    for (std::size_t k = 0; ok && k < 4; ++k) ok = finite_in((*it)[k], 0.0, 1.0);
    if (ok)
      bench.colour = {(*it)[0].get<float>(), (*it)[1].get<float>(), (*it)[2].get<float>(), (*it)[3].get<float>()};
    else
      bad("colour", *it, "[r, g, b, a] in [0, 1]");
  }
  if (auto it = state.find("width_mm"); it != state.end()) {
    if (finite_in(*it, 0.05, 200.0) && it->get<double>() > 0.0)
      bench.width_mm = it->get<double>();
    else
      bad("width_mm", *it, "a width in (0.05, 200] mm");
  }
  if (auto it = state.find("snapping"); it != state.end()) {
    if (it->is_boolean())
      bench.snapping = it->get<bool>();
    else
      bad("snapping", *it, "true or false");
  }
  if (auto it = state.find("view"); it != state.end()) {
    if (!it->is_object()) {
      bad("view", *it, "an object");
    } else {
      const std::pair<const char*, bool*> toggles[] = {{"grid", &bench.view.floor_grid},
                                                       {"shadow", &bench.view.pen_shadow},
                                                       {"mirror_plane", &bench.view.mirror_plane},
                                                       {"zebra", &bench.view.zebra}};
      for (const auto& [name, flag] : toggles)
        if (auto f = it->find(name); f != it->end()) {
          if (f->is_boolean())
            *flag = f->get<bool>();
          else
            bad(std::string("view.") + name, *f, "true or false");
        }
      if (auto f = it->find("zebra_stripes"); f != it->end()) {
        if (finite_in(*f, 2.0, 64.0))
          bench.view.zebra_stripes = f->get<double>();
        else
          bad("view.zebra_stripes", *f, "a number of stripes in [2, 64]");
      }
    }
  }
  return problems;
}

}  // namespace spatial::workbench
