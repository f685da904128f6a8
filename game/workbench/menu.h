#pragma once
// The 3D floating menu's icons: ECS entities with a MenuIcon each (made and
// placed by the menu tool), clicked with the pen. command_switch tests a
// press against the icons before anything else, applies the icon's action to
// the workbench (or queues a document command) and reports it in PenClick.
//
// Actions (MenuIcon::action, MenuIcon::value):
//   "tool"      a pen tool's id ("line", "ribbon", "eraser", "select", "tape", ...: pen_tools.h)
//               chooses it, and its mode
//   "colour"    [r, g, b, a]
//   "colour.hue" | "colour.lightness" | "colour.saturation"  -
//               the custom colour, with the pen only: each is a strip across its
//               icon (hue round the wheel; dark to light; grey to vivid) and the
//               click's place along it (left to right, over the middle
//               kStripSpan of the icon's width: strip_value) sets that part of
//               the pencil colour (HSL), keeping the other two. A hue clicked
//               while the colour is a grey (saturation < 0.15) comes vivid
//               (saturation 0.8), and on a colour too dark or too light to show
//               a hue (lightness outside [0.2, 0.8]) at lightness 0.5. The
//               result is the pencil colour, named on the HUD (#RRGGBB).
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
//   "history.previous" | "history.next"  -  the previous / next alternative of the undo
//                       tree (`history.alternative` {"step": -1 | +1}, done by the Session)
// View settings (Workbench::view; no document command, nothing to undo):
//   "view.frame_all" -  frames the whole model (Workbench::view_request = FrameAll)
//   "view.reset" -      the workspace and view as they start (view_request = ResetView)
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
// object.to_layer, guides.car, history.*, view.frame_all, view.reset), the
// custom colour's strips and view.zebra_density never are.
//
// Clicking: at the wall the pen tip must be on the icon (on_icon: within its
// square and half its size in depth); at the desktop (Workbench::Picking::
// ViewRay) the ray from the eye through the pen tip must pass through the
// square, at any pen depth (ray_on_icon).
#include <glm/vec2.hpp>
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
// Whether the ray from `eye` through `tip` passes through the icon's square (in front of the eye).
bool ray_on_icon(const MenuIcon& icon, const glm::dvec3& eye, const glm::dvec3& tip);

// Where on the icon a click is, across and up its square: (Y, Z) offsets from
// its centre over half its size, each in [-1, 1] on the icon. For the pen tip
// (the wall) and for the ray from `eye` through `tip` (the desktop: where it
// meets the icon's plane).
glm::dvec2 place_on_icon(const MenuIcon& icon, const glm::dvec3& p);
glm::dvec2 place_on_icon(const MenuIcon& icon, const glm::dvec3& eye, const glm::dvec3& tip);

// The custom colour's strips run across the middle kStripSpan of an icon's
// width; the value (0 at the left end, 1 at the right) at `across` (place_on_icon().x).
inline constexpr double kStripSpan = 0.8;
double strip_value(double across);
// HSL (each in [0, 1]) to RGB and back.
glm::vec3 hsl_to_rgb(const glm::vec3& hsl);
glm::vec3 rgb_to_hsl(const glm::vec3& rgb);

// Applies an icon's action; document commands go to `outbox`. `place` is
// where on the icon the click was (place_on_icon; the colour strips read it).
// Returns false (and changes nothing) for an unknown action or a malformed value.
bool apply_menu_action(const MenuIcon& icon, Workbench& bench, CommandOutbox& outbox, const LayerState& layers = {},
                       const Workspace& workspace = {}, const glm::dvec2& place = {0.0, 0.0});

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
