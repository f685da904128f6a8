#include "game/tools/menu/menu.h"

#include <unordered_map>

#include "game/core/tool_registry.h"
#include "game/tools/menu/icon_drawables.h"
#include "game/tools/menu/menu_glyphs.h"

namespace spatial::tools::menu {

std::vector<std::vector<workbench::MenuIcon>> default_icons() {
  using workbench::MenuIcon;
  auto icon = [](std::string action, nlohmann::json value, std::string label) {
    MenuIcon i;
    i.action = std::move(action);
    i.value = std::move(value);
    i.label = std::move(label);
    i.colour = kPalette.panel;
    return i;
  };
  // The first row: the pen tools, as their descriptors say (workbench/pen_tools.h);
  // those past kMenuColumns on rows of their own at the end.
  std::vector<std::vector<MenuIcon>> tool_rows(1);
  for (const workbench::PenToolDescriptor* tool : workbench::pen_tools()) {
    if (tool_rows.back().size() == std::size_t(kMenuColumns)) tool_rows.emplace_back();
    tool_rows.back().push_back(icon("tool", std::string(tool->id), std::string(tool->label)));
  }
  std::vector<std::vector<MenuIcon>> rows = {
      std::move(tool_rows[0]),
      {icon("colour", {0.1, 0.1, 0.1, 1.0}, "BLACK"), icon("colour", {0.85, 0.15, 0.1, 1.0}, "RED"),
       icon("colour", {0.1, 0.35, 0.85, 1.0}, "BLUE"), icon("colour", {0.1, 0.6, 0.2, 1.0}, "GREEN"),
       icon("colour", {0.5, 0.5, 0.5, 1.0}, "GREY"), icon("colour", {0.95, 0.95, 0.95, 1.0}, "WHITE")},
      {icon("width", 1.0, "1 MM"), icon("width", 2.0, "2 MM"), icon("width", 4.0, "4 MM"), icon("width", 8.0, "8 MM")},
      {icon("layer.new", "layer", "LAYER+"), icon("layer.next", nullptr, "LAYER>"), icon("layer.hide", nullptr, "HIDE"),
       icon("layer.lock", nullptr, "LOCK"), icon("object.to_layer", nullptr, "TO LAYER")},
      {icon("mirror", nullptr, "MIRROR"), icon("mirror.unlink", nullptr, "UNLINK"), icon("snap", nullptr, "SNAP"),
       icon("guides.car", nullptr, "GUIDES"), icon("workspace.scale", 0.5, "1:2"), icon("workspace.scale", 1.0, "1:1")},
      {icon("surface", "ruled", "RULED"), icon("surface", "t_type", "T-TYPE"), icon("surface", "sweep", "SWEEP"),
       icon("surface", "loft", "LOFT"), icon("surface", "coons", "COONS")},
      {icon("view.grid", nullptr, "GRID"), icon("view.shadow", nullptr, "SHADOW"),
       icon("view.mirror_plane", nullptr, "PLANE"), icon("view.zebra", nullptr, "ZEBRA"),
       icon("view.zebra_density", nullptr, "STRIPES")},
      {icon("view.frame_all", nullptr, "FRAME"), icon("view.reset", nullptr, "RESET"),
       icon("history.previous", nullptr, "< ALT"), icon("history.next", nullptr, "ALT >")},
      {icon("colour", {0.95, 0.55, 0.1, 1.0}, "ORANGE"), icon("colour", {0.95, 0.85, 0.15, 1.0}, "YELLOW"),
       icon("colour", {0.55, 0.2, 0.75, 1.0}, "PURPLE"), icon("colour", {0.1, 0.75, 0.85, 1.0}, "CYAN"),
       icon("colour", {0.5, 0.3, 0.15, 1.0}, "BROWN"), icon("colour", {0.95, 0.5, 0.7, 1.0}, "PINK")},
      {icon("colour", {0.3, 0.3, 0.3, 1.0}, "DK GREY"), icon("colour", {0.75, 0.75, 0.75, 1.0}, "SILVER"),
       icon("colour.hue", nullptr, "HUE"), icon("colour.lightness", nullptr, "LIGHT"),
       icon("colour.saturation", nullptr, "SAT")},
  };
  rows.insert(rows.end(), std::make_move_iterator(tool_rows.begin() + 1), std::make_move_iterator(tool_rows.end()));
  return rows;
}

void MenuSystem::run(frame::Context<MenuSystem>& ctx) {
  MenuLayout& layout = ctx.resource<MenuLayout>();
  const input::PenState& pen = ctx.resource<const input::PenState>();
  if (!made_) {
    made_ = true;
    const auto rows = default_icons();
    for (int r = 0; r < int(rows.size()); ++r)
      for (int c = 0; c < int(rows[std::size_t(r)].size()); ++c) {
        auto e = ctx.create();
        workbench::MenuIcon icon = rows[std::size_t(r)][std::size_t(c)];
        icon.size_mm = layout.icon_mm;
        icon.centre_mm = layout.anchor_mm + glm::dvec3(0.0, c * layout.spacing_mm, -r * layout.spacing_mm);
        ctx.emplace(e, std::move(icon));
        ctx.emplace(e, MenuSlot{r, c});
      }
    placed_revision_ = layout.revision;
    return;
  }
  if (!parts_made_) {  // the icons exist now: their parts can name them
    parts_made_ = true;
    ctx.view<const workbench::MenuIcon, const MenuSlot>().each(
        [&](ecs::Entity e, const workbench::MenuIcon& icon, const MenuSlot&) {
          const std::size_t dot_sets = icon_glyph(icon, glyph_box(icon)).dots.size();
          for (std::size_t i = 0; i <= dot_sets; ++i) ctx.emplace(ctx.create(), MenuIconPart{e, std::uint32_t(i)});
        });
  }
  const bool secondary = pen.tracked && pen.pressed(input::kPenSecondary);
  if (secondary && !secondary_was_down_) {
    layout.anchor_mm = pen.position_mm + layout.call_offset_mm;
    ++layout.revision;
  }
  secondary_was_down_ = secondary;
  if (placed_revision_ == layout.revision) return;
  placed_revision_ = layout.revision;
  ctx.view<workbench::MenuIcon, const MenuSlot>().each([&](workbench::MenuIcon& icon, const MenuSlot& slot) {
    icon.size_mm = layout.icon_mm;
    icon.centre_mm = layout.anchor_mm + glm::dvec3(0.0, slot.column * layout.spacing_mm, -slot.row * layout.spacing_mm);
  });
}

void MenuHighlightSystem::run(frame::Context<MenuHighlightSystem>& ctx) {
  const auto& bench = ctx.resource<const workbench::Workbench>();
  const auto& layers = ctx.resource<const workbench::LayerState>();
  const auto& workspace = ctx.resource<const workbench::Workspace>();
  const auto& armed = ctx.resource<const workbench::ArmedSurfaceFunction>();
  ctx.view<workbench::MenuIcon>().each([&](workbench::MenuIcon& icon) {
    icon.highlighted = workbench::icon_is_current(icon, bench, layers, workspace, armed);
  });
}

namespace {
// The icon's own drawables: its background, label and the glyph's polyline (all Overlay).
void show_icons(workbench::PreviewContext& p) {
  p.view<workbench::MenuIcon>().each([&](ecs::Entity e, const workbench::MenuIcon& icon) {
    p.mesh(e, icon_background(icon));
    p.label(e, icon_label(icon));
    p.line(e, icon_glyph(icon, glyph_box(icon)).stroke);
  });
}

// The parts: the highlight frame and the glyph's dots. (The icons are read
// through the MenuIcon preview's declaration: both run in workbench.previews.)
void show_icon_parts(workbench::PreviewContext& p) {
  std::unordered_map<std::uint64_t, const workbench::MenuIcon*> icons;
  p.view<workbench::MenuIcon>().each(
      [&](ecs::Entity e, const workbench::MenuIcon& icon) { icons.emplace(e.raw(), &icon); });
  std::unordered_map<std::uint64_t, Glyph> glyphs;  // each icon's, made once
  p.view<MenuIconPart>().each([&](ecs::Entity e, const MenuIconPart& part) {
    const auto found = icons.find(part.icon.raw());
    if (found == icons.end()) return;
    const workbench::MenuIcon& icon = *found->second;
    if (part.index == 0) {
      p.mesh(e, icon_frame(icon));
      return;
    }
    auto glyph = glyphs.find(part.icon.raw());
    if (glyph == glyphs.end()) glyph = glyphs.emplace(part.icon.raw(), icon_glyph(icon, glyph_box(icon))).first;
    if (part.index <= glyph->second.dots.size()) p.points(e, glyph->second.dots[part.index - 1]);
  });
}
}  // namespace

void install_menu(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<MenuLayout, input::PenState, workbench::Workbench, workbench::LayerState,
                              workbench::Workspace, workbench::ArmedSurfaceFunction>(resources);
  graph.add(MenuSystem{});
  graph.add(MenuHighlightSystem{});
}

}  // namespace spatial::tools::menu

SPATIAL_REGISTER_TOOL("menu", "The 3D floating menu: tools, colours, widths, layers, mirror, snapping, surfaces, view",
                      spatial::tools::menu::install_menu)
SPATIAL_REGISTER_PREVIEW("menu", spatial::workbench::MenuIcon, spatial::tools::menu::show_icons)
SPATIAL_REGISTER_PREVIEW("menu.parts", spatial::tools::menu::MenuIconPart, spatial::tools::menu::show_icon_parts)
