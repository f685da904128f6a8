// Renderer benchmarks (issue 4): frames at 1280x720 per eye of 1k, 10k and 50k
// stroke segments plus 20 shaded surfaces, as mono, multiview stereo and two
// separate eye passes; and the CPU time to turn the ECS into draw lists.
// On a machine with a GPU, force lavapipe with
// VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json (or SPATIAL_GPU=software).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "engine/gpu/device.h"
#include "engine/render/scene_renderer.h"
#include "tests/engine/render/test_scenes.h"

#include <map>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/render/drawables.h"

namespace spatial::render {
namespace {

constexpr std::uint32_t kEyeWidth = 1280, kEyeHeight = 720;

struct Gpu {
  std::unique_ptr<gpu::Device> device;
  std::unique_ptr<SceneRenderer> renderer;
};

Gpu& gpu_once() {
  static Gpu g = [] {
    Gpu out;
    auto device = gpu::Device::create({});
    if (!device) {
      std::fprintf(stderr, "no Vulkan device: %s\n", device.error().message.c_str());
      return out;
    }
    out.device = std::move(*device);
    std::fprintf(stderr, "device: %s\n", out.device->info().summary().c_str());
    RendererOptions options;
    options.samples = std::getenv("BENCH_SAMPLES") ? std::uint32_t(std::atoi(std::getenv("BENCH_SAMPLES"))) : 4u;
    auto renderer = SceneRenderer::create(*out.device, options);
    if (renderer) out.renderer = std::move(*renderer);
    return out;
  }();
  return g;
}

// Arg 0: segments; arg 1: 0 mono, 1 multiview stereo, 2 one pass per eye;
// arg 2: surfaces; arg 3: 0 the wall layout, 1 the desk layout (test_scenes.h).
void BM_Frame(benchmark::State& state) {
  Gpu& g = gpu_once();
  if (!g.renderer) {
    state.SkipWithError("no Vulkan device");
    return;
  }
  ecs::Registry registry;
  const bool desk = state.range(3) == 1;
  test::build_load_scene(registry, static_cast<int>(state.range(0)), static_cast<int>(state.range(2)),
                         desk ? test::LoadLayout::Desk : test::LoadLayout::Wall);
  const StereoViews views = desk ? test::test_views() : test::wall_views();
  GeometryStore store;
  DrawableSync sync;
  test::sync_scene(registry, HudText{}, sync, store);
  const int mode = static_cast<int>(state.range(1));
  const StereoOutput output = mode == 0 ? StereoOutput::Mono : StereoOutput::QuadBuffer;
  g.renderer->set_path(mode == 2 ? StereoPath::PerEye : StereoPath::Multiview);
  FrameStats stats;
  // Warm up: pipelines are compiled at first draw, and the geometry uploaded.
  for (int i = 0; i < 2; ++i)
    (void)g.renderer->render_image(store, views, output, kEyeWidth, kEyeHeight, &stats, false);
  for (auto _ : state) {
    auto r = g.renderer->render_image(store, views, output, kEyeWidth, kEyeHeight, &stats, false);
    if (!r) state.SkipWithError(r.error().message.c_str());
  }
  state.counters["segments"] = double(store.live_segments());
  state.counters["mesh_draws"] = stats.mesh_draws;
  state.counters["uploaded_bytes"] = double(stats.uploaded_bytes);
  state.SetLabel(std::string(desk ? "desk, " : "wall, ") +
                 (mode == 0 ? "mono" : mode == 1 ? "stereo multiview" : "stereo per-eye passes"));
  g.renderer->set_path(StereoPath::Multiview);
}
// Where the time goes: an empty scene, surfaces only, strokes only (mono).
BENCHMARK(BM_Frame)
    ->ArgsProduct({{0, 10000}, {0}, {0, 20}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Name("BM_FrameParts");
BENCHMARK(BM_Frame)
    ->ArgsProduct({{1000, 10000, 50000}, {0, 1, 2}, {20}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

// The look's costs (issue 14), the wall layout with 10k segments + 20 surfaces,
// stereo, one pass per eye (what Auto picks on lavapipe):
// arg 0: samples per pixel (1 = anti-aliasing off, 4 the default);
// arg 1: the floor grid (a 3 x 2 m grid of 1 mm lines, semi-transparent, under the sketch);
// arg 2: surfaces 0 studio-lit (the default), 1 unlit (the lighting's share);
// arg 3: content 0 both (10k segments + 20 surfaces), 1 nothing, 2 surfaces only, 3 segments only.
SceneRenderer* renderer_with(std::uint32_t samples) {
  static std::map<std::uint32_t, std::unique_ptr<SceneRenderer>> renderers;
  Gpu& g = gpu_once();
  if (!g.device) return nullptr;
  auto& r = renderers[samples];
  if (!r) {
    RendererOptions options;
    options.samples = samples;
    options.path = StereoPath::PerEye;
    if (auto made = SceneRenderer::create(*g.device, options)) r = std::move(*made);
  }
  return r.get();
}

void add_floor_grid(ecs::Registry& registry) {
  MeshDrawable grid;  // as view::floor_grid_drawable makes it: 100 mm cells, 1 mm lines, below the working space
  const float z = -400.0f;
  for (float y = -1500.0f; y <= 1500.0f; y += 100.0f)
    for (const glm::vec3& p : {glm::vec3(-1000, y - 0.5f, z), glm::vec3(1000, y - 0.5f, z), glm::vec3(1000, y + 0.5f, z),
                               glm::vec3(-1000, y + 0.5f, z)})
      grid.positions_mm.push_back(p);
  for (float x = -1000.0f; x <= 1000.0f; x += 100.0f)
    for (const glm::vec3& p : {glm::vec3(x - 0.5f, -1500, z), glm::vec3(x + 0.5f, -1500, z), glm::vec3(x + 0.5f, 1500, z),
                               glm::vec3(x - 0.5f, 1500, z)})
      grid.positions_mm.push_back(p);
  for (std::uint32_t q = 0; q + 3 < grid.positions_mm.size(); q += 4)
    grid.indices.insert(grid.indices.end(), {q, q + 1, q + 2, q, q + 2, q + 3});
  grid.color = {0.35f, 0.38f, 0.44f, 0.45f};
  grid.material = Material::Unlit;
  grid.layer = DrawLayer::Transparent;
  grid.revision = 1;
  registry.emplace<MeshDrawable>(registry.create(), std::move(grid));
}

void BM_Look(benchmark::State& state) {
  SceneRenderer* renderer = renderer_with(static_cast<std::uint32_t>(state.range(0)));
  if (!renderer) {
    state.SkipWithError("no Vulkan device");
    return;
  }
  ecs::Registry registry;
  const int content = static_cast<int>(state.range(3));
  if (content != 1)
    test::build_load_scene(registry, content == 2 ? 0 : 10000, content == 3 ? 0 : 20, test::LoadLayout::Wall);
  if (state.range(1) == 1) add_floor_grid(registry);
  if (state.range(2) == 1)
    registry.view<MeshDrawable>().each([](MeshDrawable& m) {
      if (m.material == Material::Shaded) m.material = Material::Unlit;
    });
  const StereoViews views = test::wall_views();
  GeometryStore store;
  DrawableSync sync;
  test::sync_scene(registry, HudText{}, sync, store);
  FrameStats stats;
  for (int i = 0; i < 2; ++i)
    (void)renderer->render_image(store, views, StereoOutput::QuadBuffer, kEyeWidth, kEyeHeight, &stats, false);
  for (auto _ : state) {
    auto r = renderer->render_image(store, views, StereoOutput::QuadBuffer, kEyeWidth, kEyeHeight, &stats, false);
    if (!r) state.SkipWithError(r.error().message.c_str());
  }
  const char* what[] = {"wall 10k + 20", "empty", "wall 20 surfaces", "wall 10k segments"};
  state.SetLabel(std::string(what[content]) + ", stereo per-eye, " +
                 (renderer->samples() == 1 ? "AA off" : std::to_string(renderer->samples()) + "x MSAA") +
                 (state.range(1) ? ", floor grid" : "") + (state.range(2) ? ", unlit surfaces" : ", studio-lit"));
}
BENCHMARK(BM_Look)
    ->ArgsProduct({{1, 2, 4}, {0}, {0}, {0, 1, 2, 3}})
    ->Args({1, 0, 1, 0})
    ->Args({4, 0, 1, 0})
    ->Args({1, 1, 0, 0})
    ->Args({4, 1, 0, 0})
    ->Args({2, 1, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// The ECS -> draw lists step (render.prepare): nothing changed, one stroke changed, everything new.
void BM_PrepareUnchanged(benchmark::State& state) {
  ecs::Registry registry;
  test::build_load_scene(registry, static_cast<int>(state.range(0)), 20);
  GeometryStore store;
  DrawableSync sync;
  test::sync_scene(registry, HudText{}, sync, store);
  (void)store.take_changes();
  for (auto _ : state) {
    benchmark::DoNotOptimize(test::sync_scene(registry, HudText{}, sync, store));
    benchmark::DoNotOptimize(store.take_changes());
  }
}
BENCHMARK(BM_PrepareUnchanged)->Arg(50000)->Unit(benchmark::kMicrosecond);

void BM_PrepareOneStrokeChanged(benchmark::State& state) {
  ecs::Registry registry;
  test::build_load_scene(registry, static_cast<int>(state.range(0)), 20);
  GeometryStore store;
  DrawableSync sync;
  test::sync_scene(registry, HudText{}, sync, store);
  (void)store.take_changes();
  LineDrawable* first = nullptr;
  registry.view<LineDrawable>().each([&](LineDrawable& l) {
    if (!first) first = &l;
  });
  for (auto _ : state) {
    first->points_mm[0].x += 0.01f;
    ++first->revision;
    benchmark::DoNotOptimize(test::sync_scene(registry, HudText{}, sync, store));
    benchmark::DoNotOptimize(store.take_changes());
  }
}
BENCHMARK(BM_PrepareOneStrokeChanged)->Arg(50000)->Unit(benchmark::kMicrosecond);

void BM_PrepareEverythingNew(benchmark::State& state) {
  ecs::Registry registry;
  test::build_load_scene(registry, static_cast<int>(state.range(0)), 20);
  for (auto _ : state) {
    GeometryStore store;
    DrawableSync sync;
    benchmark::DoNotOptimize(test::sync_scene(registry, HudText{}, sync, store));
    benchmark::DoNotOptimize(store.take_changes());
  }
}
BENCHMARK(BM_PrepareEverythingNew)->Arg(50000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace spatial::render
