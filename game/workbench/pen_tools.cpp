#include "game/workbench/pen_tools.h"

#include <algorithm>
#include <map>

namespace spatial::workbench {

std::vector<const PenToolDescriptor*> pen_tools() {
  std::vector<const PenToolDescriptor*> tools;
  for (const PenToolDescriptor& t : PenToolRegistry::entries()) tools.push_back(&t);
  std::stable_sort(tools.begin(), tools.end(), [](const PenToolDescriptor* a, const PenToolDescriptor* b) {
    return a->menu_order != b->menu_order ? a->menu_order < b->menu_order : a->id < b->id;
  });
  return tools;
}

const char* cancel_pen_tools(frame::Resources& resources) {
  for (const PenToolDescriptor* t : pen_tools())
    if (t->cancel)
      if (const char* said = t->cancel(resources)) return said;
  return nullptr;
}

const PenToolDescriptor* find_pen_tool(std::string_view id) {
  for (const PenToolDescriptor& t : PenToolRegistry::entries())
    if (t.id == id) return &t;
  return nullptr;
}

const PenToolDescriptor* pen_tool_for_key(int key) {
  if (key == 0) return nullptr;
  for (const PenToolDescriptor& t : PenToolRegistry::entries())
    if (t.key == key) return &t;
  return nullptr;
}

const PenToolDescriptor* default_pen_tool(Mode mode) {
  const PenRole role = mode == Mode::CleanUp ? PenRole::Selects : PenRole::Draws;
  for (const PenToolDescriptor* t : pen_tools())
    if (t->mode == mode && t->role == role) return t;
  for (const PenToolDescriptor* t : pen_tools())
    if (t->mode == mode) return t;
  return nullptr;
}

const PenToolDescriptor* pen_tool_with_role(PenRole role) {
  for (const PenToolDescriptor* t : pen_tools())
    if (t->role == role) return t;
  return nullptr;
}

std::vector<std::string> check_pen_tools() {
  std::vector<std::string> problems;
  std::map<std::string_view, int> ids;
  std::map<int, std::string_view> keys;
  for (const PenToolDescriptor& t : PenToolRegistry::entries()) {
    if (t.id.empty()) problems.push_back("a pen tool has no id (label \"" + std::string(t.label) + "\")");
    if (++ids[t.id] == 2) problems.push_back("two pen tools have the id \"" + std::string(t.id) + "\"");
    if (t.key != 0 && (t.key < '1' || t.key > '9'))
      problems.push_back("pen tool \"" + std::string(t.id) + "\" claims a key other than a digit 1..9 (" +
                         std::to_string(t.key) + "): the letters are the application's");
    if (t.key != 0) {
      const auto [at, fresh] = keys.emplace(t.key, t.id);
      if (!fresh)
        problems.push_back("pen tools \"" + std::string(at->second) + "\" and \"" + std::string(t.id) +
                           "\" both claim the key '" + std::string(1, char(t.key)) + "'");
    }
  }
  return problems;
}

std::string pen_tool_ids_text() {
  const auto tools = pen_tools();
  std::string text;
  for (std::size_t i = 0; i < tools.size(); ++i) {
    if (i > 0) text += i + 1 == tools.size() ? " or " : ", ";
    text += tools[i]->id;
  }
  return text;
}

}  // namespace spatial::workbench
