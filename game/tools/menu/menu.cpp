#include "game/tools/menu/menu.h"

#include "game/core/tool_registry.h"

namespace spatial::tools::menu {

std::vector<std::vector<workbench::MenuIcon>> default_icons() {
  using workbench::MenuIcon;
  auto icon = [](std::string action, nlohmann::json value, std::string label, glm::vec4 colour) {
    MenuIcon i;
    i.action = std::move(action);
    i.value = std::move(value);
    i.label = std::move(label);
    i.colour = colour;
    return i;
  };
  const glm::vec4 grey(0.55f, 0.57f, 0.62f, 1.0f);
  return {
      {icon("tool", "line", "LINE", grey), icon("tool", "ribbon", "RIBBON", grey), icon("tool", "eraser", "ERASE", grey),
       icon("tool", "select", "CLEAN", grey)},
      {icon("colour", {0.1, 0.1, 0.1, 1.0}, "BLACK", {0.1f, 0.1f, 0.1f, 1.0f}),
       icon("colour", {0.85, 0.15, 0.1, 1.0}, "RED", {0.85f, 0.15f, 0.1f, 1.0f}),
       icon("colour", {0.1, 0.35, 0.85, 1.0}, "BLUE", {0.1f, 0.35f, 0.85f, 1.0f}),
       icon("colour", {0.1, 0.6, 0.2, 1.0}, "GREEN", {0.1f, 0.6f, 0.2f, 1.0f})},
      {icon("width", 1.0, "1 MM", grey), icon("width", 2.0, "2 MM", grey), icon("width", 4.0, "4 MM", grey),
       icon("width", 8.0, "8 MM", grey)},
      {icon("layer.new", "layer", "LAYER+", grey), icon("layer.next", nullptr, "LAYER>", grey),
       icon("layer.hide", nullptr, "HIDE", grey), icon("layer.lock", nullptr, "LOCK", grey),
       icon("object.to_layer", nullptr, "TO LAYER", grey)},
      { icon("mirror", nullptr, "MIRROR", grey), icon("mirror.unlink", nullptr, "UNLINK", grey),
       icon("snap", nullptr, "SNAP", grey), icon("guides.car", nullptr, "GUIDES", grey),
       icon("workspace.scale", 0.5, "1:2", grey), icon("workspace.scale", 1.0, "1:1", grey)},
      {icon("surface", "ruled", "RULED", grey), icon("surface", "t_type", "T-TYPE", grey),
       icon("surface", "sweep", "SWEEP", grey), icon("surface", "loft", "LOFT", grey),
       icon("surface", "coons", "COONS", grey)},
  };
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

namespace {
void show_icons(workbench::PreviewContext& p) {
  const workbench::Workbench& bench = p.workbench();
  p.view<workbench::MenuIcon>().each([&](ecs::Entity e, const workbench::MenuIcon& icon) {
    const glm::vec3 c(icon.centre_mm);
    const float h = 0.5f * static_cast<float>(icon.size_mm);
    render::MeshDrawable square;
    square.positions_mm = {c + glm::vec3(0, -h, h), c + glm::vec3(0, h, h), c + glm::vec3(0, h, -h),
                           c + glm::vec3(0, -h, -h)};
    square.indices = {0, 1, 2, 0, 2, 3};
    square.color = icon.colour;
    square.material = render::Material::Unlit;
    p.mesh(e, std::move(square));
    render::LabelDrawable label;
    label.text = icon.label;
    label.height_mm = 0.3f * static_cast<float>(icon.size_mm);
    label.origin_mm = c + glm::vec3(1.0f, -h + 1.5f, -h + label.height_mm + 1.0f);  // along the icon's bottom edge
    label.color = {1.0f, 1.0f, 1.0f, 1.0f};
    label.layer = render::DrawLayer::Opaque;
    p.label(e, std::move(label));
    render::LineDrawable frame;
    frame.points_mm = {c + glm::vec3(0.5f, -h, h), c + glm::vec3(0.5f, h, h), c + glm::vec3(0.5f, h, -h),
                       c + glm::vec3(0.5f, -h, -h)};
    frame.closed = true;
    frame.width_mm = 2.5f;
    frame.color = {1.0f, 0.8f, 0.1f, 1.0f};
    frame.flat = true;
    frame.visible = workbench::icon_is_current(icon, bench, p.layers(), p.workspace());
    p.line(e, std::move(frame));
  });
}
}  // namespace

void install_menu(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<MenuLayout, input::PenState>(resources);
  graph.add(MenuSystem{});
}

}  // namespace spatial::tools::menu

SPATIAL_REGISTER_TOOL("menu", "The 3D floating menu: tools, colours, widths, layers, mirror, snapping, surfaces",
                      spatial::tools::menu::install_menu)
SPATIAL_REGISTER_PREVIEW("menu", spatial::workbench::MenuIcon, spatial::tools::menu::show_icons)
