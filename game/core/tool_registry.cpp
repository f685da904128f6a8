#include "game/core/tool_registry.h"

#include <algorithm>

namespace spatial::game {

std::vector<const ToolInfo*> registered_tools() {
  std::vector<const ToolInfo*> tools;
  for (const ToolInfo& t : ToolRegistry::entries()) tools.push_back(&t);
  std::sort(tools.begin(), tools.end(), [](auto* a, auto* b) { return a->name < b->name; });
  return tools;
}

void install_all_tools(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  for (const ToolInfo* t : registered_tools()) t->install(graph, resources);
}

}  // namespace spatial::game
