#pragma once
// The plugins a session loads, shared by `run` and `replay`
// (game/plugins/plugin_loader.h):
//   --plugin FILE.so ...     a plugin to load (repeat for more)
//   --no-plugin-folder       not the plugins folder's (SPATIAL_SKETCH_PLUGIN_DIR,
//                            else <bin>/../lib/spatial-sketch/plugins)
// A plugin that cannot be used is refused with a message on stderr (and the
// HUD, in `run`); the session goes on without it.
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "game/plugins/plugin_loader.h"

namespace spatial::game {

struct PluginOptions {
  std::vector<std::string> files;
  bool no_folder = false;

  void add_options(CLI::App& app) {
    app.add_option("--plugin", files, "A tool plugin to load (a shared library; repeat for more)");
    app.add_flag("--no-plugin-folder", no_folder, "Do not load the plugins folder's plugins");
  }

  // Loads them (before the frame graph is built), saying on stderr what was loaded and what refused.
  plugin::PluginReport load() const {
    std::vector<std::filesystem::path> paths(files.begin(), files.end());
    const plugin::PluginReport report = plugin::load_plugins(paths, !no_folder);
    for (const plugin::LoadedPlugin& p : report.loaded) {
      std::string tools;
      for (const std::string& t : p.pen_tools) tools += (tools.empty() ? "" : ", ") + t;
      std::cerr << "plugin " << p.name << " " << p.version << " loaded from " << p.file.string()
                << (tools.empty() ? "" : ": pen tools " + tools) << "\n";
    }
    for (const std::string& why : report.refused) std::cerr << "plugin " << why << "\n";
    return report;
  }

  // The report as summary.json has it: {"loaded": [{"name", "version", "file", "pen_tools"}], "refused": [why]}.
  static nlohmann::json report_json(const plugin::PluginReport& report) {
    nlohmann::json loaded = nlohmann::json::array();
    for (const plugin::LoadedPlugin& p : report.loaded)
      loaded.push_back({{"name", p.name}, {"version", p.version}, {"file", p.file.string()}, {"pen_tools", p.pen_tools}});
    return {{"loaded", loaded}, {"refused", report.refused}};
  }
};

}  // namespace spatial::game
