// Golden-image tests of the renderer on lavapipe (ctest label "golden").
//
// Every scene goes the application's way: drawable components -> the drawable
// sync -> the GeometryStore -> SceneRenderer, under the Khronos validation
// layer (synchronization validation on); any validation warning or error fails
// the test. The image must match tests/golden/<name>.png: exactly (hash), or
// else within kChannelTolerance on every channel for all but
// kMaxDifferingFraction of the pixels. Those bounds are measured, not guessed:
// MultiviewMatchesPerEyePasses renders the same scene through two different
// code paths (one multiview pass vs one pass per eye) and on lavapipe 22.3.6
// they agree exactly; the slack covers other LLVM/Mesa builds rounding the
// shading differently (1-2 LSB) and edge pixels flipping where a triangle edge
// passes through a pixel centre (a fraction of the outline pixels).
//
// On a mismatch the actual and the diff images are written next to the
// actual images in the build tree; scripts/bless_goldens.sh copies reviewed
// actual images into tests/golden/.
#include "tests/engine/render/golden_fixture.h"

namespace spatial::render {
namespace {

TEST_F(GoldenTest, Strokes) { expect_golden("strokes", render("strokes", StereoOutput::Mono, 320, 240)); }
TEST_F(GoldenTest, ThickStrokesAreContinuousTubes) {
  expect_golden("thick_strokes", render("thick_strokes", StereoOutput::Mono, 320, 240));
}
TEST_F(GoldenTest, PlanarSurfacesCoverTheirCurves) {
  expect_golden("planar_surfaces", render("planar_surfaces", StereoOutput::Mono, 320, 240));
}
TEST_F(GoldenTest, Ribbons) { expect_golden("ribbons", render("ribbons", StereoOutput::Mono, 320, 240)); }
TEST_F(GoldenTest, NurbsPatchWithControlNet) {
  expect_golden("nurbs_patch", render("nurbs_patch", StereoOutput::Mono, 320, 240));
}
TEST_F(GoldenTest, ZebraHighlight) { expect_golden("zebra", render("zebra", StereoOutput::Mono, 320, 240)); }
TEST_F(GoldenTest, HandlesMenuCursorHud) {
  expect_golden("handles_menu", render("handles_menu", StereoOutput::Mono, 320, 240));
}
TEST_F(GoldenTest, GuideStructure) {
  expect_golden("guide_structure", render("guide_structure", StereoOutput::Mono, 320, 240));
}

class StereoOutputGolden : public GoldenTest, public ::testing::WithParamInterface<StereoOutput> {};

TEST_P(StereoOutputGolden, EveryOutput) {
  const StereoOutput output = GetParam();
  // Eye images sized so every output is at most 320 x 240.
  std::uint32_t w = 160, h = 120;
  if (output == StereoOutput::SideBySide) h = 240;
  if (output == StereoOutput::TopBottom) w = 320;
  const RgbaImage image = render("stereo", output, w, h);
  const OutputLayout layout = output_layout(output, w, h);
  EXPECT_EQ(image.width, layout.width);
  EXPECT_EQ(image.height, layout.height * layout.layers);
  std::string name = std::string("stereo_") + to_string(output);
  for (char& c : name)
    if (c == '-') c = '_';
  expect_golden(name, image);
}

INSTANTIATE_TEST_SUITE_P(Outputs, StereoOutputGolden, ::testing::ValuesIn(kAllStereoOutputs),
                         [](const auto& info) {
                           std::string n = to_string(info.param);
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST_F(GoldenTest, MultiviewMatchesPerEyePasses) {
  const RgbaImage mv = render("stereo", StereoOutput::SideBySide, 160, 120, StereoPath::Multiview);
  const RgbaImage pe = render("stereo", StereoOutput::SideBySide, 160, 120, StereoPath::PerEye);
  const ImageDiff diff = compare_images(mv, pe, 0);
  ASSERT_TRUE(diff.same_size);
  std::cout << "multiview vs per-eye: " << diff.differing_pixels << " differing pixels, max delta "
            << diff.max_channel_delta << "\n";
  EXPECT_LE(diff.max_channel_delta, kChannelTolerance);
  EXPECT_LE(diff.differing_fraction, kMaxDifferingFraction);
}

TEST_F(GoldenTest, ShaderCompositionMatchesCopiesAndBlits) {
  // The shader pass composes every layout too (targets without TRANSFER_DST);
  // it must show what the copies and blits show.
  RendererOptions options;
  options.transfer_composite = false;
  auto shader_renderer = SceneRenderer::create(*device_, options);
  ASSERT_TRUE(shader_renderer.ok());
  ecs::Registry registry;
  HudText hud;
  test::build_scene("stereo", registry, hud);
  GeometryStore a, b;
  DrawableSync sa, sb;
  test::sync_scene(registry, hud, sa, a);
  test::sync_scene(registry, hud, sb, b);
  for (StereoOutput output : kAllStereoOutputs) {
    auto by_transfer = renderer_->render_image(a, test::test_views(), output, 160, 120);
    auto by_shader = (*shader_renderer)->render_image(b, test::test_views(), output, 160, 120);
    ASSERT_TRUE(by_transfer.ok() && by_shader.ok());
    const ImageDiff diff = compare_images(*by_transfer, *by_shader, kChannelTolerance);
    EXPECT_TRUE(diff.same_size) << to_string(output);
    EXPECT_LE(diff.differing_fraction, kMaxDifferingFraction) << to_string(output) << ": max delta " << diff.max_channel_delta;
  }
}

TEST_F(GoldenTest, AutoPathTakesPerEyeOnSoftwareAndMultiviewOnGpus) {
  auto r = SceneRenderer::create(*device_);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ((*r)->path(), device_->info().software ? StereoPath::PerEye : StereoPath::Multiview);
}

TEST_F(GoldenTest, EyesDifferAndMonoIsBetweenThem) {
  // The two halves of side-by-side are different images (parallax), each a real render.
  const RgbaImage sbs = render("stereo", StereoOutput::SideBySide, 160, 120);
  std::uint64_t differing = 0;
  for (std::uint32_t y = 0; y < sbs.height; ++y)
    for (std::uint32_t x = 0; x < 160; ++x)
      if (std::memcmp(sbs.at(x, y), sbs.at(x + 160, y), 4) != 0) ++differing;
  EXPECT_GT(differing, 200u);
  // Not a blank image: the clear colour is not everywhere.
  std::uint64_t background = 0;
  for (std::uint32_t y = 0; y < sbs.height; ++y)
    for (std::uint32_t x = 0; x < sbs.width; ++x) background += sbs.at(x, y)[0] == sbs.at(0, 0)[0];
  EXPECT_LT(background, std::uint64_t(sbs.width) * sbs.height * 9 / 10);
}

TEST_F(GoldenTest, UnchangedSceneUploadsNothing) {
  ecs::Registry registry;
  HudText hud;
  test::build_scene("stereo", registry, hud);
  GeometryStore store;
  DrawableSync sync;
  test::sync_scene(registry, hud, sync, store);
  FrameStats first, second, third;
  ASSERT_TRUE(renderer_->render_image(store, test::test_views(), StereoOutput::Mono, 64, 48, &first).ok());
  EXPECT_GT(first.uploaded_bytes, 0u);
  EXPECT_EQ(test::sync_scene(registry, hud, sync, store), 0u);
  ASSERT_TRUE(renderer_->render_image(store, test::test_views(), StereoOutput::Mono, 64, 48, &second).ok());
  EXPECT_EQ(second.uploaded_bytes, 0u);
  // Change one stroke: only its instances go up.
  registry.view<LineDrawable>().each([&, done = false](LineDrawable& l) mutable {
    if (done) return;
    l.points_mm[0].x += 5.0f;
    ++l.revision;
    done = true;
  });
  EXPECT_EQ(test::sync_scene(registry, hud, sync, store), 1u);
  ASSERT_TRUE(renderer_->render_image(store, test::test_views(), StereoOutput::Mono, 64, 48, &third).ok());
  EXPECT_GT(third.uploaded_bytes, 0u);
  EXPECT_LE(third.uploaded_bytes, 2 * 60 * sizeof(SegmentInstance) + 64);
}

TEST_F(GoldenTest, RendersFromTheFrameGraphWithTrackedEyes) {
  ecs::Registry registry;
  frame::Resources resources;
  OffscreenSink sink(*renderer_);
  frame::FrameGraphBuilder builder;
  install_renderer(builder, resources, sink);
  auto graph = builder.compile({.worker_threads = 0});
  ASSERT_TRUE(graph.ok()) << graph.error().message;
  const auto order = graph->execution_order();
  ASSERT_EQ(order.size(), 2u);
  EXPECT_EQ(order[0], "render.prepare");
  EXPECT_EQ(order[1], "render.frame");
  resources.get<ViewSetup>().screen = test::kTestScreen;
  auto& settings = resources.get<RenderSettings>();
  settings.output = StereoOutput::SideBySide;
  settings.eye_width = 160;
  settings.eye_height = 120;
  settings.keep_image = true;
  test::build_scene("stereo", registry, resources.get<HudText>());
  auto& eyes = resources.get<input::EyePoints>();
  eyes.tracked = true;
  eyes.left_mm = {600, -32, 20};
  eyes.right_mm = {600, 32, 20};
  graph->run_frame(registry, resources, {});
  const RenderedFrame& out = resources.get<RenderedFrame>();
  ASSERT_TRUE(out.error.empty()) << out.error;
  EXPECT_EQ(out.frames, 1u);
  EXPECT_GT(out.stats.uploaded_bytes, 0u);
  // The same eyes as the golden's views: the same picture.
  const RgbaImage first = out.image;
  EXPECT_EQ(image_hash(first), image_hash(render("stereo", StereoOutput::SideBySide, 160, 120)));
  graph->run_frame(registry, resources, {.index = 1, .time_s = 1.0 / 60, .delta_s = 1.0 / 60});
  EXPECT_EQ(out.stats.uploaded_bytes, 0u);
  EXPECT_EQ(image_hash(out.image), image_hash(first));
  // The head moves right: the picture changes.
  eyes.left_mm.y += 80;
  eyes.right_mm.y += 80;
  graph->run_frame(registry, resources, {.index = 2, .time_s = 2.0 / 60, .delta_s = 1.0 / 60});
  EXPECT_NE(image_hash(out.image), image_hash(first));
  EXPECT_TRUE(resources.get<RenderViews>().head_tracked);
}

}  // namespace
}  // namespace spatial::render
