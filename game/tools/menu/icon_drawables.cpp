#include "game/tools/menu/icon_drawables.h"

#include <algorithm>
#include <string>
#include <vector>

namespace spatial::tools::menu {

namespace {
// stb_easy_font (render::LabelDrawable): a line is 12 units high, its capitals
// fill the top 7, and a text's width counts the 2-unit gap after its last letter.
constexpr float kLineUnits = 12.0f;
constexpr float kCapitalUnits = 7.0f;
constexpr float kTrailingUnits = 2.0f;

float size_of(const workbench::MenuIcon& icon) { return static_cast<float>(icon.size_mm); }

// The corners of a square of half side h about c in the icon's plane, clockwise from the top left.
std::vector<glm::vec3> square(const glm::vec3& c, float h) {
  return {c + glm::vec3(0, -h, h), c + glm::vec3(0, h, h), c + glm::vec3(0, h, -h), c + glm::vec3(0, -h, -h)};
}

render::MeshDrawable unlit_overlay_mesh() {
  render::MeshDrawable m;
  m.material = render::Material::Unlit;
  m.layer = render::DrawLayer::Overlay;
  return m;
}
}  // namespace

GlyphBox glyph_box(const workbench::MenuIcon& icon) {
  const float s = size_of(icon);
  GlyphBox box;
  box.centre_mm = glm::vec3(icon.centre_mm) + glm::vec3(0.0f, 0.0f, 0.10f * s);
  box.half_mm = 0.33f * s;
  box.icon_mm = s;
  return box;
}

float label_height_mm(std::string_view text, float icon_mm) {
  const float room = icon_mm * (1.0f - 2.0f * kIconMargin);
  float height = kLabelMaxHeight * icon_mm;
  const float per_mm = render::label_width_mm(text, 1.0f);  // the width is proportional to the height
  if (per_mm * height > room) height = room / per_mm;
  while (height > 0.0f && render::label_width_mm(text, height) > room) height *= 0.98f;  // rounding
  return height;
}

float label_top_mm(const workbench::MenuIcon& icon) {
  const float s = size_of(icon);
  const float height = label_height_mm(icon.label, s);
  return static_cast<float>(icon.centre_mm.z) - 0.5f * s + kIconMargin * s + height * kCapitalUnits / kLineUnits;
}

render::LabelDrawable icon_label(const workbench::MenuIcon& icon) {
  const float s = size_of(icon);
  render::LabelDrawable label;
  // Padded with as many spaces: render::label_mesh gives stb_easy_font 300
  // bytes per character, and letters like B, R or 8 need up to 576 (64 a
  // stroke), so RIBBON, MIRROR or ZEBRA lost their last strokes. Spaces draw
  // nothing and widen the buffer; the label is measured and placed without them.
  label.text = icon.label + std::string(icon.label.size(), ' ');
  label.height_mm = label_height_mm(icon.label, s);
  const float letters = std::max(
      0.0f, render::label_width_mm(icon.label, label.height_mm) - label.height_mm * kTrailingUnits / kLineUnits);
  // The origin is the top left of the line; the letters hang below it.
  label.origin_mm = glm::vec3(static_cast<float>(icon.centre_mm.x),
                              static_cast<float>(icon.centre_mm.y) - 0.5f * letters, label_top_mm(icon));
  label.color = kPalette.label;
  label.layer = render::DrawLayer::Overlay;
  return label;
}

render::MeshDrawable icon_background(const workbench::MenuIcon& icon) {
  render::MeshDrawable m = unlit_overlay_mesh();
  m.positions_mm = square(glm::vec3(icon.centre_mm), 0.5f * size_of(icon));
  m.indices = {0, 1, 2, 0, 2, 3};
  m.color = icon.highlighted ? kPalette.panel_lit : icon.colour;
  return m;
}

render::MeshDrawable icon_frame(const workbench::MenuIcon& icon) {
  const float s = size_of(icon);
  render::MeshDrawable m = unlit_overlay_mesh();
  m.positions_mm = square(glm::vec3(icon.centre_mm), 0.5f * s);  // inner corners 0-3
  for (const glm::vec3& p : square(glm::vec3(icon.centre_mm), (0.5f + kFrameWidth) * s)) m.positions_mm.push_back(p);
  for (std::uint32_t k = 0; k < 4; ++k) {  // one quad per side, between the squares
    const std::uint32_t a = k, b = (k + 1) % 4, outer_a = a + 4, outer_b = b + 4;
    for (std::uint32_t i : {a, outer_a, outer_b, a, outer_b, b}) m.indices.push_back(i);
  }
  m.color = kPalette.frame;
  m.visible = icon.highlighted;
  return m;
}

}  // namespace spatial::tools::menu
