// Window mode under Xvfb: a GLFW window, a swapchain, frames presented; the
// presented image (captured before presenting) equals the offscreen render of
// the same scene; resizing rebuilds the swapchain; quad-buffer falls back with
// a message where the surface has one layer. Validation on throughout.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <iostream>

#include "engine/gpu/window.h"
#include "engine/render/image_io.h"
#include "engine/render/scene_renderer.h"
#include "engine/render/window_presenter.h"
#include "tests/engine/render/test_scenes.h"

namespace spatial::render {
namespace {

// Destroyed bottom-up: the renderer, then the window (its surface belongs to
// the device's instance), then the device.
struct WindowWorld {
  std::unique_ptr<gpu::Device> device;
  std::unique_ptr<gpu::Window> window;
  std::unique_ptr<SceneRenderer> renderer;
};

WindowWorld open(std::uint32_t w, std::uint32_t h) {
  WindowWorld world;
  auto window = gpu::Window::create({.title = "window test", .width = w, .height = h, .fullscreen = false, .visible = true});
  if (!window) {
    ADD_FAILURE() << window.error().message;
    return world;
  }
  world.window = std::move(*window);
  gpu::DeviceOptions options;
  options.validation = true;
  options.instance_extensions = gpu::Window::required_instance_extensions();
  options.want_swapchain = true;
  options.present_check = gpu::Window::present_check();
  auto device = gpu::Device::create(options);
  if (!device) {
    ADD_FAILURE() << device.error().message;
    return world;
  }
  world.device = std::move(*device);
  std::cout << "Vulkan device: " << world.device->info().summary() << "\n";
  auto renderer = SceneRenderer::create(*world.device);
  if (!renderer) {
    ADD_FAILURE() << renderer.error().message;
    return world;
  }
  world.renderer = std::move(*renderer);
  return world;
}

void expect_no_validation_messages(gpu::Device& device) {
  device.wait_idle();
  for (const auto& m : device.validation().messages()) ADD_FAILURE() << "validation: " << m.text;
}

TEST(WindowMode, PresentsFramesThatMatchTheOffscreenRender) {
  WindowWorld world = open(320, 120);
  ASSERT_TRUE(world.renderer);
  {
    std::string notice;
    auto presenter = WindowPresenter::create(*world.device, *world.window, *world.renderer,
                                             {.output = StereoOutput::SideBySide, .vsync = true, .capture = true}, &notice);
    ASSERT_TRUE(presenter.ok()) << presenter.error().message;
    EXPECT_TRUE(notice.empty());
    ecs::Registry registry;
    HudText hud;
    test::build_scene("stereo", registry, hud);
    GeometryStore store;
    DrawableSync sync;
    test::sync_scene(registry, hud, sync, store);
    for (int frame = 0; frame < 5; ++frame) {
      world.window->poll_events();
      auto stats = (*presenter)->draw(store, test::test_views());
      ASSERT_TRUE(stats.ok()) << stats.error().message;
      if (frame > 0) {
        EXPECT_EQ(stats->uploaded_bytes, 0u);
      }
    }
    auto shown = (*presenter)->last_capture();
    ASSERT_TRUE(shown.ok()) << shown.error().message;
    ASSERT_EQ(shown->width, (*presenter)->swapchain().width());
    (void)write_png(std::string(SPATIAL_WINDOW_OUT) + "/window_side_by_side.png", *shown);
    auto offscreen = world.renderer->render_image(store, test::test_views(), StereoOutput::SideBySide,
                                                  shown->width / 2, shown->height);
    ASSERT_TRUE(offscreen.ok());
    const ImageDiff diff = compare_images(*shown, *offscreen, 0);
    ASSERT_TRUE(diff.same_size);
    EXPECT_EQ(diff.differing_pixels, 0u) << "the window shows something else than the offscreen render";

    // Resize: the swapchain follows the framebuffer.
    glfwSetWindowSize(world.window->handle(), 200, 100);
    for (int i = 0; i < 20; ++i) {
      world.window->poll_events();
      std::uint32_t w = 0, h = 0;
      world.window->framebuffer_size(w, h);
      if (w == 200) break;
    }
    auto stats = (*presenter)->draw(store, test::test_views());
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    EXPECT_EQ((*presenter)->swapchain().width(), 200u);
  }
  expect_no_validation_messages(*world.device);
}

TEST(WindowMode, QuadBufferFallsBackWithAMessageWhereTheSurfaceHasOneLayer) {
  WindowWorld world = open(160, 120);
  ASSERT_TRUE(world.renderer);
  {
    std::string notice;
    auto presenter = WindowPresenter::create(*world.device, *world.window, *world.renderer,
                                             {.output = StereoOutput::QuadBuffer, .vsync = true, .capture = false}, &notice);
    ASSERT_TRUE(presenter.ok()) << presenter.error().message;
    if ((*presenter)->output() == StereoOutput::QuadBuffer) {
      EXPECT_TRUE(notice.empty());  // a stereo-capable display
    } else {
      EXPECT_EQ((*presenter)->output(), StereoOutput::SideBySide);
      EXPECT_NE(notice.find("quad-buffer stereo needs a window surface with 2 image layers"), std::string::npos) << notice;
      std::cout << "notice: " << notice << "\n";
    }
    ecs::Registry registry;
    HudText hud;
    test::build_scene("strokes", registry, hud);
    GeometryStore store;
    DrawableSync sync;
    test::sync_scene(registry, hud, sync, store);
    for (int frame = 0; frame < 3; ++frame) ASSERT_TRUE((*presenter)->draw(store, test::test_views()).ok());
  }
  expect_no_validation_messages(*world.device);
}

}  // namespace
}  // namespace spatial::render
