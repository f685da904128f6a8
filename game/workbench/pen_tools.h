#pragma once
// Pen tools describe themselves: every tool the designer can choose (draw a
// line, a ribbon, a tape line; erase; select) registers a PenToolDescriptor
// from its own source file, and the menu's tool row, the desktop's keys, the
// command switcher's shoulder toggles, the HUD and the saved workbench state
// all read the descriptors. Adding a tool edits none of them.
//
//   SPATIAL_REGISTER_PEN_TOOL({.id = "tape", .label = "TAPE", .summary = "...",
//                              .mode = workbench::Mode::RoughSketch, .role = workbench::PenRole::Draws,
//                              .menu_order = 100, .key = '5', .glyph = tape_glyph()})
//
// Who gets a press (the arbitration, in order; tools/command_switch):
//   1. the floating menu's icons,  2. the selection's handle knobs,
//   3. command switching (near the shoulder; Clean Up's clicks),
//   4. the chosen tool: Workbench::tool, in its descriptor's mode, while the
//      press was not taken above (Workbench::pen_consumed). A tool asks with
//      drawing_with(bench, "tape", pen) (workbench.h).
// Contract: ids are unique, keys are unique or 0; check_pen_tools() lists what
// breaks this (the application refuses to start on it, a test asserts none).
#include <cstdint>
#include <glm/vec2.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/static_registry.h"

namespace spatial::frame {
class Resources;
}

namespace spatial::workbench {

// Rough Sketch draws; Clean Up refines (the paper's two modes).
enum class Mode : std::uint8_t { RoughSketch, CleanUp };
const char* to_string(Mode mode);

// What the tool does with the pen, for the switches that name no tool.
enum class PenRole : std::uint8_t {
  Draws,    // makes strokes (line, ribbon, tape): the shoulder toggle goes back to the last one chosen
  Erases,   // the other side of the Rough Sketch shoulder toggle
  Selects,  // Clean Up's tool: the mode switch chooses it
  Inspects, // looks at the model without drawing (the section plane): no switch goes back to it
};

// A menu icon's drawing: polylines and dots in [-1, 1]^2 (u right, v up) of
// the icon's glyph box (game/tools/menu/menu_glyphs.h draws it in the menu's
// ink and accent colours). Plain data, so a plugin can give one. The lines are
// one connected drawing: each meets another at its ends (never in its
// middle: split a line where another begins); one that meets none is left out.
struct IconGlyph {
  std::vector<std::vector<glm::vec2>> lines;
  std::vector<glm::vec2> dots;
  [[nodiscard]] bool empty() const { return lines.empty() && dots.empty(); }
};

struct PenToolDescriptor {
  std::string_view id;       // Workbench::tool, the menu's "tool" icon value, the saved state's "tool"
  std::string_view label;    // the menu icon's label and the HUD's name ("TAPE")
  std::string_view summary;  // one line for --help and the docs
  Mode mode{};               // choosing the tool sets this mode
  PenRole role = PenRole::Draws;
  // Its place in the menu's tool row (ascending; ties by id). The built-in
  // tools hold 10..90, where recorded traces click them: new tools come after
  // (100 and on), and past the row's kMenuColumns icons on a row of their own
  // at the menu's end.
  int menu_order = 100;
  int key = 0;           // the desktop's key: a digit '1'..'9' (the letters are the application's), 0 for none
  IconGlyph glyph;       // empty: the menu's own glyph table (the built-in tools), else a blank icon
  // Esc, between frames: drops what the tool has in progress and says what
  // ("tape dropped"), or returns null when it had nothing. Null: nothing to drop.
  const char* (*cancel)(frame::Resources& resources) = nullptr;
};

using PenToolRegistry = core::StaticRegistry<PenToolDescriptor>;

// Esc: the first pen tool with something in progress drops it (its cancel
// hook); what it said, or null when none had anything.
const char* cancel_pen_tools(frame::Resources& resources);
// Every pen tool, in menu order.
std::vector<const PenToolDescriptor*> pen_tools();
const PenToolDescriptor* find_pen_tool(std::string_view id);
const PenToolDescriptor* pen_tool_for_key(int key);
// The tool a switch to `mode` chooses: Clean Up's Selects tool, Rough Sketch's first Draws tool.
const PenToolDescriptor* default_pen_tool(Mode mode);
// The first tool with `role` (the shoulder toggle's eraser).
const PenToolDescriptor* pen_tool_with_role(PenRole role);
// What is wrong with the registered tools (duplicate ids or keys, empty ids), or empty.
std::vector<std::string> check_pen_tools();
// The ids joined for messages, in menu order: "line, ribbon, eraser, select, tape or section".
std::string pen_tool_ids_text();

}  // namespace spatial::workbench

#define SPATIAL_PEN_TOOL_CONCAT_INNER(a, b) a##b
#define SPATIAL_PEN_TOOL_CONCAT(a, b) SPATIAL_PEN_TOOL_CONCAT_INNER(a, b)
#define SPATIAL_REGISTER_PEN_TOOL(...)                                                              \
  namespace {                                                                                       \
  [[maybe_unused]] const bool SPATIAL_PEN_TOOL_CONCAT(spatial_pen_tool_registered_, __LINE__) =     \
      ::spatial::workbench::PenToolRegistry::add(::spatial::workbench::PenToolDescriptor __VA_ARGS__); \
  }
