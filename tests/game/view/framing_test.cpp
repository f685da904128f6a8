#include "game/view/framing.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/render/stereo_projection.h"
#include "game/view/floor_grid.h"

namespace spatial::view {
namespace {

// A car-sized box off to the side of the screen, as the demo's model is drawn.
Box car_box() {
  Box b;
  b.add({-210.0, -450.0, -250.0});
  b.add({150.0, 460.0, 20.0});
  b.add({0.0, 300.0, 40.0});
  return b;
}

// The NDC extent of the box's corners seen from the framing's head (cyclopean eye).
ViewExtent projected(const Box& box, const Framing& f, double w, double h) {
  const auto e = projected_extent(box, f.transform, render::ScreenRect{w, h, 0.0}, f.head_mm);
  EXPECT_TRUE(e.has_value());
  return e.value_or(ViewExtent{});
}

TEST(Framing, EveryPresetFillsThePictureWithoutCuttingTheModel) {
  const double w = 1000.0, h = 562.0;
  for (ViewPreset p :
       {ViewPreset::Saved, ViewPreset::Side, ViewPreset::Front, ViewPreset::Top, ViewPreset::ThreeQuarter}) {
    const Framing f = frame_box(car_box(), p, w, h, 1.6 * w);
    const ViewExtent e = projected(car_box(), f, w, h);
    EXPECT_GE(e.x0, -1.0) << to_string(p);
    EXPECT_LE(e.x1, 1.0) << to_string(p);
    EXPECT_GE(e.y0, -1.0) << to_string(p);
    EXPECT_LE(e.y1, 1.0) << to_string(p);
    // At least 65% of the width or of the height is model (the fill is 80% of the turned box, whose
    // corners stand out beyond the model in the oblique views).
    EXPECT_GT(std::max(e.x1 - e.x0, e.y1 - e.y0), 1.3) << to_string(p);
    // Centred.
    EXPECT_NEAR(0.5 * (e.x0 + e.x1), 0.0, 0.15) << to_string(p);
    EXPECT_NEAR(0.5 * (e.y0 + e.y1), 0.0, 0.15) << to_string(p);
  }
}

TEST(Framing, PresetsTurnTheCarAsNamed) {
  // The car's front (-Y) faces the viewer (+X) in the front view; its roof (+Z) in the top view.
  const glm::dvec3 front = glm::dvec3(preset_rotation(ViewPreset::Front) * glm::dvec4(0, -1, 0, 0));
  EXPECT_NEAR(front.x, 1.0, 1e-12);
  const glm::dvec3 roof = glm::dvec3(preset_rotation(ViewPreset::Top) * glm::dvec4(0, 0, 1, 0));
  EXPECT_NEAR(roof.x, 1.0, 1e-12);
  // The three-quarter view shows the side, the front and the roof at once.
  const glm::dmat4 tq = preset_rotation(ViewPreset::ThreeQuarter);
  EXPECT_GT(glm::dvec3(tq * glm::dvec4(1, 0, 0, 0)).x, 0.5);   // the near side
  EXPECT_GT(glm::dvec3(tq * glm::dvec4(0, -1, 0, 0)).x, 0.3);  // the front
  EXPECT_GT(glm::dvec3(tq * glm::dvec4(0, 0, 1, 0)).x, 0.2);   // the roof
  EXPECT_FALSE(parse_view_preset("isometric").ok());
  EXPECT_EQ(*parse_view_preset("three-quarter"), ViewPreset::ThreeQuarter);
}

TEST(Framing, AnEmptyModelKeepsTheDefaultHead) {
  const Framing f = frame_box(Box{}, ViewPreset::Front, 1000.0, 562.0, 1600.0);
  EXPECT_EQ(f.transform, glm::dmat4(1.0));
  EXPECT_EQ(f.head_mm, glm::dvec3(1600.0, 0.0, 0.0));
}

TEST(FloorGrid, LiesOnTheGroundAndKeepsItsScreenWidthAtAnyScale) {
  FloorGridPlacement at;
  for (double scale : {1.0, 0.5, 0.1}) {
    const glm::dmat4 ws = glm::scale(glm::dmat4(1.0), glm::dvec3(scale));
    const render::MeshDrawable grid = floor_grid_drawable(at, ws, 1.0);
    ASSERT_FALSE(grid.positions_mm.empty());
    EXPECT_EQ(grid.indices.size() % 6, 0u);
    for (const glm::vec3& p : grid.positions_mm) EXPECT_NEAR(p.z, at.ground_z_mm * scale, 1e-3);
    // A minor line's quad is 1 mm wide on the screen.
    const glm::vec3 a = grid.positions_mm[4], d = grid.positions_mm[7];  // the second line across the car
    EXPECT_NEAR(glm::length(d - a), 1.0, 1e-3) << scale;
    EXPECT_EQ(grid.layer, render::DrawLayer::Transparent);
  }
}

}  // namespace
}  // namespace spatial::view
