// Renderer benchmarks (issue 4): frames at 1280x720 per eye of 1k, 10k and 50k
// stroke segments plus 20 shaded surfaces, as mono, multiview stereo and two
// separate eye passes; and the CPU time to turn the ECS into draw lists.
// On a machine with a GPU, force lavapipe with
// VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json (or SPATIAL_GPU=software).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>

#include "engine/gpu/device.h"
#include "engine/render/scene_renderer.h"
#include "tests/engine/render/test_scenes.h"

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
    auto renderer = SceneRenderer::create(*out.device);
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
