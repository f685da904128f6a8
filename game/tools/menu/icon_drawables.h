#pragma once
// How one menu icon is drawn, all in the Overlay layer (on top, no depth
// test: the model never hides the menu), in the icon's plane:
//
//   +----------------+   the background: a square, lit while the icon is current
//   |     glyph      |   the glyph (menu_glyphs.h) in the upper part
//   |    (GlyphBox)  |
//   |     LABEL      |   the label below it, as high as fits the icon's width
//   +----------------+   the highlight frame: a ring just outside the square
//
// The background and the frame are meshes and do not overlap (the frame lies
// outside the square), so their order does not matter; the glyph is made of
// segments, drawn after every Overlay mesh. The label is a mesh too, and
// Overlay meshes are drawn in the order of their place in the index pool: the
// label is made after its background (render.prepare syncs meshes before
// labels), and a mesh made again at the same size (the background lit or
// dimmed) never moves later in that first-fit pool, so the label stays on top
// -- unless, in a frame where the menu moves, another mesh frees room before
// the background after the background found its new place. Drawing Overlay
// labels after Overlay meshes in the renderer would make it certain.
#include <string_view>

#include "engine/render/drawables.h"
#include "game/tools/menu/menu_glyphs.h"
#include "game/workbench/menu.h"

namespace spatial::tools::menu {

// Fractions of the icon's size.
inline constexpr float kIconMargin = 0.06f;      // kept free inside each edge (the label's sides and bottom)
inline constexpr float kLabelMaxHeight = 0.26f;  // a label's line height at most
inline constexpr float kFrameWidth = 0.07f;      // the highlight frame's width, outside the square

// The glyph's box on an icon: the upper part of the square, above the label.
GlyphBox glyph_box(const workbench::MenuIcon& icon);

// The label's line height (mm) on an icon of `icon_mm`: kLabelMaxHeight, or
// less, so that its width (render::label_width_mm) leaves kIconMargin free on
// both sides.
float label_height_mm(std::string_view text, float icon_mm);

// The label: centred below the glyph, its letters kIconMargin above the bottom edge.
render::LabelDrawable icon_label(const workbench::MenuIcon& icon);
// Where the label's letters end at the top (Z, mm): the glyph stays above it.
float label_top_mm(const workbench::MenuIcon& icon);

// The square (the icon's colour; kPalette.panel_lit while highlighted).
render::MeshDrawable icon_background(const workbench::MenuIcon& icon);
// The ring around the square, visible while the icon is highlighted.
render::MeshDrawable icon_frame(const workbench::MenuIcon& icon);

}  // namespace spatial::tools::menu
