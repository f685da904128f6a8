#pragma once
// What `run` at the desktop sets up that a replay of its recording must set up
// the same way: the fixed head and pen plane, the home view a new document
// opens with, the menu's place and picking along the eye's ray. A recording made at the desktop
// carries them in one trace directive,
//   # desktop: SCREEN_W_MM SCREEN_H_MM MM_PER_PIXEL PICK_PIXELS
// which `replay` reads (engine/input/trace.h, Trace::directives).
#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "engine/core/result.h"
#include "engine/input/trace.h"
#include "game/document/document.h"
#include "game/tools/menu/menu.h"
#include "game/workbench/car_package.h"

namespace spatial::game {

// The desktop's fixed head and pen plane (screen frame, mm).
inline constexpr double kDeskHeadMm = 700.0, kDeskPlaneMm = 150.0;
inline constexpr const char* kDesktopDirective = "desktop";
static_assert(input::kPointerDirective == std::string_view(kDesktopDirective), "the engine knows a desktop trace by it");

// The view a new document opens with and Home (reset view) returns to. At the
// wall: the identity workspace, 1:1 and upright (the car package where the
// wall shows it). At the desktop's smaller screen: 1:2, upright, with the
// package's near side on the pen plane, its ground line a fifth of the way
// up from the bottom of what the head sees there and its middle a tenth of
// the width left of the centre (clear of the menu at the top right), so the
// package guides (a 1:5 car) are in view at the default scale.
inline glm::dmat4 home_workspace(bool desktop, double screen_width_mm, double screen_height_mm) {
  if (!desktop) return glm::dmat4(1.0);
  const workbench::CarPackage car;
  const double scale = 0.5;
  const double seen = (kDeskHeadMm - kDeskPlaneMm) / kDeskHeadMm;  // screen -> pen plane
  const double half_w = 0.5 * screen_width_mm * seen, half_h = 0.5 * screen_height_mm * seen;
  const glm::dvec3 from(car.x_mm, car.centre_y_mm, car.ground_z_mm), to(kDeskPlaneMm, -0.2 * half_w, -0.6 * half_h);
  return glm::translate(glm::dmat4(1.0), to) * glm::scale(glm::dmat4(1.0), glm::dvec3(scale)) *
         glm::translate(glm::dmat4(1.0), -from);
}

// At the desktop the window shows less than a wall: the floating menu goes,
// smaller, into the top right of what the fixed head sees at the pen plane
// (about 40 px icons at 1280 px: the menu keeps to a corner, a fifth of the
// width, its glyphs still legible).
inline void place_menu_in_view(tools::menu::MenuLayout& menu, double screen_width_mm, double screen_height_mm) {
  const double shrink = (kDeskHeadMm - kDeskPlaneMm) / kDeskHeadMm;  // screen -> pen plane
  const double half_w = 0.5 * screen_width_mm * shrink, half_h = 0.5 * screen_height_mm * shrink;
  menu.icon_mm = std::clamp(half_w / 16.0, 8.0, 30.0);
  menu.spacing_mm = 1.2 * menu.icon_mm;
  const double columns = tools::menu::kMenuColumns, rows = double(tools::menu::default_icons().size());
  menu.anchor_mm = {kDeskPlaneMm, half_w - (columns - 0.5) * menu.spacing_mm, half_h - 0.5 * menu.spacing_mm};
  if (rows * menu.spacing_mm > 2.0 * half_h) menu.anchor_mm.z = (rows - 0.5) * menu.spacing_mm - half_h;
  ++menu.revision;
}

// A workspace matrix as document settings and `workspace.set` hold it: 16 numbers, column-major.
inline nlohmann::json matrix_json(const glm::dmat4& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a.push_back(m[c][r]);
  return a;
}

// A new document opens at `home`: its saved workspace, not an undo step (there is nothing to undo to).
inline Status open_new_document_at(document::Document& doc, const glm::dmat4& home) {
  nlohmann::json settings = doc.settings_json();
  settings["workspace"] = matrix_json(home);
  return doc.set_settings(settings);
}

struct DesktopSetup {
  double screen_width_mm = 0.0, screen_height_mm = 0.0;
  double mm_per_pixel = 0.0, pick_pixels = 0.0;
};

inline std::string desktop_directive(const DesktopSetup& d) {
  std::ostringstream out;
  out.precision(17);
  out << d.screen_width_mm << ' ' << d.screen_height_mm << ' ' << d.mm_per_pixel << ' ' << d.pick_pixels;
  return out.str();
}

inline Result<DesktopSetup> parse_desktop_directive(const std::string& text) {
  std::istringstream in(text);
  DesktopSetup d;
  std::string rest;
  if (!(in >> d.screen_width_mm >> d.screen_height_mm >> d.mm_per_pixel >> d.pick_pixels) || (in >> rest))
    return make_error("'# desktop: " + text +
                      "' needs four numbers: screen width and height (mm), mm per pixel, "
                      "pick pixels");
  for (const double v : {d.screen_width_mm, d.screen_height_mm, d.mm_per_pixel, d.pick_pixels})
    if (!std::isfinite(v) || v <= 0.0 || v > 1e5)
      return make_error("'# desktop: " + text + "': each number must be in (0, 100000]");
  return d;
}

}  // namespace spatial::game
