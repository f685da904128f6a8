#pragma once
// The tool registry: every tool under game/tools/<tool>/ registers an install
// function here from its own source file, so adding a tool edits no shared file.
//
//   SPATIAL_REGISTER_TOOL("pen_trail", "fading trail behind the pen", install_pen_trail);
//
// install() adds the tool's systems to the frame graph and its resources to
// the world. It runs once, before the graph is compiled. Tools are installed
// in name order (stable across link orders).
#include <string_view>
#include <vector>

#include "engine/core/static_registry.h"
#include "engine/frame/frame_graph.h"

namespace spatial::game {

struct ToolInfo {
  std::string_view name;
  std::string_view summary;
  void (*install)(frame::FrameGraphBuilder& graph, frame::Resources& resources);
};

using ToolRegistry = core::StaticRegistry<ToolInfo>;

// All registered tools, sorted by name.
std::vector<const ToolInfo*> registered_tools();
// Installs every registered tool.
void install_all_tools(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::game

#define SPATIAL_TOOL_CONCAT_INNER(a, b) a##b
#define SPATIAL_TOOL_CONCAT(a, b) SPATIAL_TOOL_CONCAT_INNER(a, b)
#define SPATIAL_REGISTER_TOOL(name, summary, install_fn)                                                         \
  namespace {                                                                                                    \
  [[maybe_unused]] const bool SPATIAL_TOOL_CONCAT(spatial_tool_registered_,                                      \
                                                  __LINE__) = ::spatial::game::ToolRegistry::add({name, summary, \
                                                                                                  install_fn});  \
  }
