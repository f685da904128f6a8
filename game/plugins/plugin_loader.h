#pragma once
// Loading plugins (plugin_abi.h) at start: `run` and `replay` take
// --plugin FILE.so (repeatable) and every *.so in the plugins folder
// (SPATIAL_SKETCH_PLUGIN_DIR, else <the executable's folder>/../lib/spatial-sketch/plugins),
// before the frame graph is built, so a plugin's tools are installed, in the
// menu and on the keys like the tree's own.
//
// A plugin is refused, with a message naming the file, and the application
// goes on without it, when
// - the file cannot be read or is no ELF shared library for this machine;
// - it has no ".spatial_plugin" record (it is no plugin) or a malformed one;
// - its ABI version or its build fingerprint differ from the application's
//   (it was built against other headers, another compiler): nothing of it is
//   loaded, none of its code runs;
// - the dynamic loader refuses it (a missing symbol: dlerror's words);
// - what it registers clashes with what is there (a tool or pen tool id, a
//   key already taken): its registrations are taken back out again (the
//   library stays mapped; its code is never called).
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "game/plugins/plugin_abi.h"

namespace spatial::plugin {

// The record read from a plugin file, without loading it.
Result<PluginAbi> read_plugin_record(const std::filesystem::path& file);

// Why a record does not fit this build, or empty when it does.
std::string record_mismatch(const PluginAbi& record);

struct LoadedPlugin {
  std::filesystem::path file;
  std::string name, version;
  std::vector<std::string> tools, pen_tools;  // what it registered
};

// Checks and loads one plugin.
Result<LoadedPlugin> load_plugin(const std::filesystem::path& file);

struct PluginReport {
  std::vector<LoadedPlugin> loaded;
  std::vector<std::string> refused;  // one message per refused file (the log's, stderr's)
  std::vector<std::string> refused_briefly;  // the same for the HUD: "circle_tool.so: built for another build: rebuild it"
};

// A refusal in a few words, for the HUD: the file's name and why.
std::string brief_refusal(const std::filesystem::path& file, const std::string& message);

// The plugins folder's *.so files (sorted), or none when it does not exist.
std::vector<std::filesystem::path> plugins_in_folder(const std::filesystem::path& folder);
// Where plugins are looked for: $SPATIAL_SKETCH_PLUGIN_DIR, else next to the executable.
std::filesystem::path default_plugin_folder();
// Loads the folder's plugins and then `files`; never fails: a refusal is a message.
PluginReport load_plugins(const std::vector<std::filesystem::path>& files, bool use_folder = true);

}  // namespace spatial::plugin
