#pragma once
// The golden-image fixture shared by the renderer's and the tools' golden
// tests: a validated Vulkan device and renderer for the suite, failure on any
// validation message, and expect_golden() (see golden_test.cpp for the
// tolerance and how it was measured).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "engine/gpu/device.h"
#include "engine/render/image_io.h"
#include "engine/render/render_system.h"
#include "engine/render/scene_renderer.h"
#include "tests/engine/render/test_scenes.h"

namespace spatial::render {

inline constexpr std::uint32_t kChannelTolerance = 3;
inline constexpr double kMaxDifferingFraction = 0.003;

inline std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

class GoldenTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    gpu::DeviceOptions options;
    options.validation = true;
    auto device = gpu::Device::create(options);
    if (!device) {
      setup_error_ = device.error().message;
      return;
    }
    device_ = std::move(*device).release();
    std::cout << "Vulkan device: " << device_->info().summary() << "\n";
    auto renderer = SceneRenderer::create(*device_);
    if (!renderer) {
      setup_error_ = renderer.error().message;
      return;
    }
    renderer_ = std::move(*renderer).release();
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
    delete device_;
    device_ = nullptr;
  }
  void SetUp() override {
    if (!renderer_) {
      if (env_or("CI", "") == "true") FAIL() << "no Vulkan device (CI=true requires one): " << setup_error_;
      GTEST_SKIP() << "no Vulkan device: " << setup_error_;
    }
    RecordProperty("vulkan_device", device_->info().summary());
    device_->validation().clear();
  }
  void TearDown() override {
    if (!device_) return;
    device_->wait_idle();
    for (const auto& m : device_->validation().messages())
      ADD_FAILURE() << "validation " << (m.error ? "error" : "warning") << ": " << m.text;
  }

  RgbaImage render(const std::string& scene, StereoOutput output, std::uint32_t w, std::uint32_t h,
                   StereoPath path = StereoPath::Multiview) {
    ecs::Registry registry;
    HudText hud;
    test::build_scene(scene, registry, hud);
    GeometryStore store;
    DrawableSync sync;
    test::sync_scene(registry, hud, sync, store);
    renderer_->set_path(path);
    auto image = renderer_->render_image(store, test::test_views(), output, w, h);
    renderer_->set_path(StereoPath::Multiview);
    EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().message);
    return image.ok() ? *image : RgbaImage{};
  }

  void expect_golden(const std::string& name, const RgbaImage& actual) {
    const std::string out_dir = env_or("SPATIAL_GOLDEN_OUT", SPATIAL_GOLDEN_OUT_DEFAULT);
    const std::string golden_dir = env_or("SPATIAL_GOLDEN_DIR", SPATIAL_GOLDEN_DIR_DEFAULT);
    ASSERT_TRUE(write_png(out_dir + "/" + name + ".png", actual).ok());
    const std::string golden_path = golden_dir + "/" + name + ".png";
    auto golden = read_png(golden_path);
    ASSERT_TRUE(golden.ok()) << "no golden image " << golden_path << " (" << golden.error().message
                             << "); look at " << out_dir << "/" << name
                             << ".png and bless it with scripts/bless_goldens.sh";
    if (image_hash(actual) == image_hash(*golden)) return;  // exact
    const ImageDiff diff = compare_images(actual, *golden, kChannelTolerance);
    ASSERT_TRUE(diff.same_size) << name << ": " << actual.width << "x" << actual.height << " vs golden "
                                << golden->width << "x" << golden->height;
    if (diff.differing_fraction > kMaxDifferingFraction) {
      (void)write_png(out_dir + "/" + name + ".diff.png", diff.diff);
      ADD_FAILURE() << name << ": " << diff.differing_pixels << " pixels (" << diff.differing_fraction * 100
                    << "%) differ by more than " << kChannelTolerance << " (max delta " << diff.max_channel_delta
                    << "); see " << out_dir << "/" << name << ".png and .diff.png";
    }
  }

  static inline gpu::Device* device_ = nullptr;
  static inline SceneRenderer* renderer_ = nullptr;
  static inline std::string setup_error_;
};


}  // namespace spatial::render
