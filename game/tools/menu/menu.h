#pragma once
// menu: the 3D floating menu (paper 3.2). Icons float in space as ECS
// entities (workbench::MenuIcon): tools, pencil colours (14 and a custom
// one), line widths, layers, mirror, snapping, the surface functions, what the
// view shows, framing, and the undo tree's alternatives, each a
// square facing the viewer with a glyph and a label (icon_drawables.h,
// menu_glyphs.h), drawn in the Overlay layer so the model never hides it.
// The current settings and the toggles that are on are lit and framed
// (workbench::icon_is_current). Clicking an icon with the pen applies it
// (command_switch tests icons first). Pressing the pen's secondary button
// calls the menu to the pen's side (its top-left icon placed
// MenuLayout::call_offset_mm from the tip).
//
// Each icon's entity holds its background (MeshDrawable), label
// (LabelDrawable) and the glyph's polyline (LineDrawable); the highlight frame
// and the glyph's dots are on part entities (MenuIconPart), one drawable of a
// kind per entity.
#include <cstdint>
#include <glm/vec3.hpp>
#include <string_view>
#include <vector>

#include "engine/ecs/entity.h"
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

// A drawing of an icon that needs an entity of its own: index 0 is the
// highlight frame, index i > 0 the glyph's dot set i - 1 (Glyph::dots).
struct MenuIconPart {
  static constexpr std::string_view kTypeName = "menu.IconPart";
  ecs::Entity icon;
  std::uint32_t index = 0;
};

// The default icons, row by row: tools, colours, widths, layers, mirror / snap /
// guides / scale, surfaces, view, then frame all / reset view / the undo tree's
// previous and next alternative, more colours, and the greys and the custom
// colour's strips (HUE, LIGHT, SAT: workbench/menu.h). Rows and columns are
// where traces click (scripts/story.py's icon(row, column)): add icons at the
// ends, at most kMenuColumns to a row (the desktop places the menu by that).
inline constexpr int kMenuColumns = 6;
std::vector<std::vector<workbench::MenuIcon>> default_icons();

// Makes the icons (first frame) and their parts (the next), places them, and
// calls the menu to the pen.
struct MenuSystem {
  static constexpr std::string_view kName = "menu.place";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState>;
  using Writes = frame::TypeList<workbench::MenuIcon, MenuSlot, MenuLayout, MenuIconPart>;
  void run(frame::Context<MenuSystem>& ctx);

 private:
  bool made_ = false;
  bool parts_made_ = false;
  bool secondary_was_down_ = false;
  std::uint64_t placed_revision_ = ~std::uint64_t{0};
};

// Marks the icons whose setting is current (MenuIcon::highlighted, from
// workbench::icon_is_current). In the modeling phase, after the interaction
// phase has applied this frame's clicks and armed any surface function, and
// before workbench.previews draws the icons.
struct MenuHighlightSystem {
  static constexpr std::string_view kName = "menu.highlight";
  static constexpr frame::Phase kPhase = frame::Phase::Modeling;
  using Reads = frame::TypeList<workbench::Workbench, workbench::LayerState, workbench::Workspace,
                                workbench::ArmedSurfaceFunction>;
  using Writes = frame::TypeList<workbench::MenuIcon>;
  void run(frame::Context<MenuHighlightSystem>& ctx);
};

void install_menu(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::menu
