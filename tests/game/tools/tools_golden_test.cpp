// Golden images of the tools at work (ctest label "golden"): the floating
// menu, a mirrored stroke, a ribbon, a Clean Up curve with its passage points
// and the selection's handle, drawn by the renderer from the drawables the
// workbench and the document view attach.
#include "tests/engine/render/golden_fixture.h"

#include "engine/input/pen_state.h"
#include "game/core/tool_registry.h"
#include "game/workbench/menu.h"
#include "game/workbench/workbench.h"
#include "tests/game/tools/tool_world.h"

namespace spatial::render {
namespace {

struct ToolWorld : tools::test::ToolWorld {
  void click(glm::dvec3 p) {
    pen(p, true);
    pen(p, false);
    for (int i = 0; i < 10; ++i) pen(p, false);
  }
  glm::dvec3 icon(const std::string& label) {
    glm::dvec3 at(0.0);
    registry.view<const workbench::MenuIcon>().each([&](const workbench::MenuIcon& i) {
      if (i.label == label) at = i.centre_mm;
    });
    return at;
  }
};

TEST_F(GoldenTest, ToolsAtWork) {
  ToolWorld w;
  w.pen({0, 0, 0}, false);
  w.pen({0, 0, 0}, false);
  // Rough Sketch: a red mirrored wave, then a ribbon.
  w.click(w.icon("RED"));
  w.click(w.icon("MIRROR"));
  for (int i = 0; i <= 40; ++i) w.pen({60.0, 40.0 + 2.5 * i, -120.0 + 40.0 * std::sin(i / 6.0)}, true);
  w.pen({60.0, 140.0, -100.0}, false);
  w.click(w.icon("MIRROR"));
  w.click(w.icon("RIBBON"));
  for (int i = 0; i <= 30; ++i) w.pen({40.0, -150.0 + 4.0 * i, 40.0 + 0.05 * i * i}, true);
  w.pen({40.0, -30.0, 85.0}, false);
  // Clean Up: a blue curve by clicks, selected, with its handle.
  w.click(w.icon("BLUE"));
  w.click(w.icon("CLEAN"));
  const glm::dvec3 pts[] = {{80, -200, -200}, {90, -120, -170}, {85, -40, -190}};
  for (const glm::dvec3& p : pts) w.click(p);
  w.pen(pts[2], true);
  w.pen(pts[2], false);
  w.pen(pts[2], true);
  w.pen(pts[2], false);
  w.click({86, -80, -181});  // on the curve: selects it
  w.pen({86, -80, -181}, false);

  GeometryStore store;
  DrawableSync sync;
  HudText hud;
  hud.lines = {"CLEAN UP  SELECT  BLUE"};
  hud.line_height_fraction = 1.0f / 16.0f;
  const ScreenRect screen{800.0, 600.0, 0.0};
  sync.sync(store, w.registry.view<const LineDrawable>(), w.registry.view<const PointsDrawable>(),
            w.registry.view<const MeshDrawable>(), w.registry.view<const LabelDrawable>());
  sync.sync_hud(store, hud, screen);
  const StereoViews views = stereo_views(screen, {800, -32, 50}, {800, 32, 50});
  renderer_->set_path(StereoPath::Multiview);
  auto image = renderer_->render_image(store, views, StereoOutput::Mono, 320, 240);
  ASSERT_TRUE(image.ok()) << image.error().message;
  expect_golden("tools_at_work", *image);
}

}  // namespace
}  // namespace spatial::render
