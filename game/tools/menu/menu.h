#pragma once
// menu: the 3D floating menu (paper 3.2). Icons float in space as ECS
// entities (workbench::MenuIcon): tools, pencil colours, line widths, a new
// layer, mirror, snapping and the surface functions, each a labelled square
// facing the viewer; the current settings are framed. Clicking an icon with
// the pen applies it (command_switch tests icons first). Pressing the pen's
// secondary button calls the menu to the pen's side (its top-left icon
// placed MenuLayout::call_offset_mm from the tip).
#include <glm/vec3.hpp>
#include <string_view>
#include <vector>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "game/workbench/menu.h"

namespace spatial::tools::menu {

struct MenuLayout {
  static constexpr std::string_view kTypeName = "menu.Layout";
  glm::dvec3 anchor_mm{150.0, 250.0, 200.0};  // the top-left icon's centre
  double icon_mm = 30.0;
  double spacing_mm = 36.0;
  glm::dvec3 call_offset_mm{0.0, 60.0, 40.0};  // to the pen's right and up
  std::uint64_t revision = 0;                  // bumped when the menu moves
};

// Where an icon sits in the menu's grid; on the icon entity.
struct MenuSlot {
  static constexpr std::string_view kTypeName = "menu.Slot";
  int row = 0, column = 0;
};

// The default icons, row by row (tools, colours, widths, layer/mirror/snap, surfaces).
std::vector<std::vector<workbench::MenuIcon>> default_icons();

struct MenuSystem {
  static constexpr std::string_view kName = "menu.place";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState>;
  using Writes = frame::TypeList<workbench::MenuIcon, MenuSlot, MenuLayout>;
  void run(frame::Context<MenuSystem>& ctx);

 private:
  bool made_ = false;
  bool secondary_was_down_ = false;
  std::uint64_t placed_revision_ = ~std::uint64_t{0};
};

void install_menu(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::menu
