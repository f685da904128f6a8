#pragma once
// The 3D floating menu's icons: ECS entities with a MenuIcon each (made and
// placed by the menu tool), clicked with the pen. command_switch tests a
// press against the icons before anything else, applies the icon's action to
// the workbench (or queues a document command) and reports it in PenClick.
//
// Actions (MenuIcon::action, MenuIcon::value):
//   "tool"      "line" | "ribbon" | "eraser" | "select"  (also sets the mode)
//   "colour"    [r, g, b, a]
//   "width"     mm
//   "layer.new" name    -> `layer.create` (it becomes the active layer)
//   "layer.next" -      makes the next layer active (`layer.set_active`)
//   "layer.hide" -      shows or hides the active layer (`layer.set_visible`)
//   "layer.lock" -      locks or unlocks the active layer (`layer.set_locked`)
//   "mirror"    -       toggles mirror drawing (and records it: `mirror.toggle`)
//   "mirror.unlink" -   the selected object and its twin stop following each other (select tool)
//   "snap"      -       toggles snapping to guides
//   "guides.car" -      adds the car's package guides (ground, wheels, wheelbase)
//   "workspace.scale" s  sets the workspace's scale to s (e.g. 0.5 for rough sketching, 1 to
//                       evaluate) about the middle of the pen's working space (`workspace.set`)
//   "surface"   "ruled" | "loft" | "sweep" | "t_type" | "coons" | "extrude"
//                       arms the surface function (the surface_build tool)
// View settings (Workbench::view; no document command, nothing to undo):
//   "view.grid" -       shows or hides the floor grid (ViewCues::floor_grid)
//   "view.shadow" -     shows or hides the pen's drop line and shadow (ViewCues::pen_shadow)
//   "view.mirror_plane" - shows or hides the mirror plane while mirroring (ViewCues::mirror_plane)
//   "view.zebra" -      reflection lines on the surfaces, or the studio (ViewCues::zebra)
//   "view.zebra_density" - the next reflection-line density: 8 -> 14 -> 24 -> 8 stripes
//
// An icon is current (icon_is_current: highlighted) when it names the current
// tool, colour, width or workspace scale, the armed surface function, or a
// toggle that is on: mirror, snap, the view toggles, and the active layer
// hidden or locked. Commands (layer.new, layer.next, mirror.unlink,
// object.to_layer, guides.car) and view.zebra_density never are.
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "game/workbench/click.h"
#include "game/workbench/workbench.h"

namespace spatial::workbench {

struct MenuIcon {
  static constexpr std::string_view kTypeName = "workbench.MenuIcon";
  std::string action;
  nlohmann::json value;
  std::string label;
  glm::dvec3 centre_mm{0.0};  // the icon faces the viewer (+X): a square in the Y-Z plane
  double size_mm = 40.0;
  glm::vec4 colour{0.5f, 0.5f, 0.55f, 1.0f};  // its background (a colour icon shows its value as a swatch)
  bool highlighted = false;  // its setting is the current one (icon_is_current; the menu tool keeps it)
};

// Whether a pen tip at `p` is on the icon (within the square, +-size/2 in depth).
bool on_icon(const MenuIcon& icon, const glm::dvec3& p);

// Applies an icon's action; document commands go to `outbox`. Returns false
// (and changes nothing) for an unknown action or a malformed value.
bool apply_menu_action(const MenuIcon& icon, Workbench& bench, CommandOutbox& outbox, const LayerState& layers = {},
                       const Workspace& workspace = {});

// The workspace scaled to `scale` about `pivot` (screen frame), keeping its rotation and the pivot's image.
glm::dmat4 rescaled_workspace(const Workspace& workspace, double scale, const glm::dvec3& pivot);

// Whether the icon shows the current setting (for its highlight); see above.
bool icon_is_current(const MenuIcon& icon, const Workbench& bench, const LayerState& layers = {},
                     const Workspace& workspace = {}, const ArmedSurfaceFunction& armed = {});

// The reflection-line densities view.zebra_density steps through, and the one after `stripes`
// (the next larger step; the first after the last, or after a value past it).
inline constexpr double kZebraStripeSteps[] = {8.0, 14.0, 24.0};
double next_zebra_stripes(double stripes);

}  // namespace spatial::workbench
