#pragma once
// The menu icons' glyphs: a small drawing on each icon (a stroke of the
// icon's width, a colour swatch, a ribbon's band, a ruled patch, ...) that
// says what the icon does where its label is too small to read.
//
// A glyph lies in the icon's plane (Y to the right, Z up, facing +X) inside
// its GlyphBox, in the Overlay layer, and is made of
// - one flat polyline (`stroke`, drawn on the icon's own entity); a glyph
//   made of several lines that meet at their ends is one polyline that goes
//   back over what it drew to reach the next branch, and
// - sets of dots (`dots`, each drawn on an entity of its own): points,
//   dotted lines, and the few strokes of another colour.
// Segments (lines and dots) are drawn after every Overlay mesh, so a glyph is
// always on its icon's background (engine/render/scene_renderer.cpp draws each
// layer's meshes, then its segments); meshes would be drawn in the order of
// their place in the index pool, which nothing here controls.
//
// Adding a glyph: write a `Glyph f(const MenuIcon&, const GlyphBox&)` in
// menu_glyphs.cpp and add its action (and value, where one action has several
// glyphs) to the table there.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "engine/render/drawables.h"
#include "game/workbench/menu.h"

namespace spatial::tools::menu {

// Where a glyph is drawn. Glyph coordinates (u, v) run over [-1, 1] across the
// box, u to the right (+Y), v up (+Z); a glyph may reach a little past its
// sides (|u| <= 1.3: the box is the icon's upper part, its label below).
struct GlyphBox {
  glm::vec3 centre_mm{0.0f};
  float half_mm = 10.0f;
  float icon_mm = 30.0f;  // the icon's size: line widths and dot sizes are fractions of it
  [[nodiscard]] glm::vec3 at(glm::vec2 uv) const { return centre_mm + glm::vec3(0.0f, uv.x * half_mm, uv.y * half_mm); }
};

struct Glyph {
  render::LineDrawable stroke;               // flat, Overlay; may be empty
  std::vector<render::PointsDrawable> dots;  // Overlay, one colour and size each
  [[nodiscard]] bool empty() const;          // nothing to draw
};

using GlyphFunction = Glyph (*)(const workbench::MenuIcon& icon, const GlyphBox& box);

// The glyph function for an icon: by its action and, where one action has
// several glyphs ("tool", "surface"), its value; null for an icon without one.
GlyphFunction glyph_function(const workbench::MenuIcon& icon);

// The icon's glyph drawn in `box` (empty for an icon without one).
Glyph icon_glyph(const workbench::MenuIcon& icon, const GlyphBox& box);

// The menu's colours.
struct MenuPalette {
  glm::vec4 panel{0.15f, 0.16f, 0.19f, 1.0f};      // an icon's background
  glm::vec4 panel_lit{0.20f, 0.33f, 0.53f, 1.0f};  // ... when it is current (a toggle that is on)
  glm::vec4 frame{1.0f, 0.78f, 0.18f, 1.0f};       // the highlight frame around a current icon
  glm::vec4 label{0.86f, 0.88f, 0.92f, 1.0f};
  glm::vec4 ink{0.93f, 0.94f, 0.96f, 1.0f};    // a glyph's strokes
  glm::vec4 muted{0.56f, 0.61f, 0.70f, 1.0f};  // construction lines: rulings, control polygons, shadows
  glm::vec4 accent{1.0f, 0.62f, 0.20f, 1.0f};  // points, arrows, the mirror axis
};
inline const MenuPalette kPalette{};

}  // namespace spatial::tools::menu
