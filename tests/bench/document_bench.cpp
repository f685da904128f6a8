// The document's costs: saving and loading a document of 2,000 strokes (200
// samples each) and 50 surfaces, its file size, and executing and undoing a
// command.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "game/document/document_file.h"
#include "game/document/editor.h"
#include "game/document/ribbon_cage.h"
#include "engine/geom/subdivision_surface.h"

namespace {

using namespace spatial;
using namespace spatial::document;
using nlohmann::json;

void fill(Document& doc) {
  (void)doc.put({{"id", 1}, {"kind", "layer"}, {"name", "body"}, {"visible", true}, {"locked", false}});
  for (int s = 0; s < 2000; ++s) {
    json samples = json::array();
    std::vector<geom::Vec3> pts;
    for (int k = 0; k < 200; ++k) {
      const geom::Vec3 p(2.0 * k, 100.0 * std::sin(0.01 * k + s), 0.1 * s);
      samples.push_back({k / 120.0, p.x, p.y, p.z, 1.0, 0.0, 0.0, 0.0});
    }
    geom::NurbsCurve c = geom::make_clamped_curve(3, {{0, 0, 0.1 * s},
                                                      {100, 50, 0.1 * s},
                                                      {200, -50, 0.1 * s},
                                                      {300, 0, 0.1 * s},
                                                      {400, 20, 0.1 * s},
                                                      {500, 0, 0.1 * s},
                                                      {600, 10, 0.1 * s},
                                                      {700, 0, 0.1 * s}});
    (void)doc.put(
        {{"id", 10 + s}, {"kind", "stroke"}, {"layer", 1}, {"samples", samples}, {"curve", curve_to_json(c)}});
  }
  for (int s = 0; s < 50; ++s) {
    std::vector<geom::Vec3> net;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) net.emplace_back(40.0 * i, 40.0 * j, 10.0 * std::sin(i + j + s));
    (void)doc.put({{"id", 5000 + s},
                   {"kind", "surface"},
                   {"layer", 1},
                   {"surface", surface_to_json(geom::make_clamped_surface(3, 3, 8, 8, net))},
                   {"construction", "imported"}});
  }
}

std::string bench_path() {
  return (std::filesystem::temp_directory_path() / ("bench_doc_" + std::to_string(::getpid()) + ".ssk")).string();
}

void BM_SaveDocument_2000Strokes50Surfaces(benchmark::State& state) {
  ecs::Registry reg;
  Document doc(reg);
  fill(doc);
  History history;
  const std::string path = bench_path();
  for (auto _ : state) {
    if (!save_document(path, doc, history, {.backups = 0})) state.SkipWithError("save failed");
  }
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}
BENCHMARK(BM_SaveDocument_2000Strokes50Surfaces)->Unit(benchmark::kMillisecond);

void BM_LoadDocument_2000Strokes50Surfaces(benchmark::State& state) {
  const std::string path = bench_path();
  {
    ecs::Registry reg;
    Document doc(reg);
    fill(doc);
    (void)save_document(path, doc, History(), {.backups = 0});
  }
  for (auto _ : state) {
    ecs::Registry reg;
    Document doc(reg);
    History history;
    if (!load_document(path, doc, history)) state.SkipWithError("load failed");
    benchmark::DoNotOptimize(doc.size());
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_LoadDocument_2000Strokes50Surfaces)->Unit(benchmark::kMillisecond);

void BM_ExecuteAndUndo_CurveCreate(benchmark::State& state) {
  ecs::Registry reg;
  Document doc(reg);
  Editor editor(doc);
  const json params = {{"points", {{0, 0, 0}, {100, 50, 0}, {200, 0, 30}, {300, 20, 10}}}};
  for (auto _ : state) {
    auto r = editor.execute("curve.create", params);
    benchmark::DoNotOptimize(r);
    (void)editor.undo();
  }
}
BENCHMARK(BM_ExecuteAndUndo_CurveCreate)->Unit(benchmark::kMicrosecond);

void BM_Execute_StrokeDraw200Samples(benchmark::State& state) {
  ecs::Registry reg;
  Document doc(reg);
  Editor editor(doc);
  json samples = json::array();
  for (int k = 0; k < 200; ++k) samples.push_back({k / 120.0, 2.0 * k, 30.0 * std::sin(0.05 * k), 0.0});
  const json params = {{"samples", samples}};
  for (auto _ : state) {
    auto r = editor.execute("stroke.draw", params);
    benchmark::DoNotOptimize(r);
    state.PauseTiming();
    (void)editor.undo();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_Execute_StrokeDraw200Samples)->Unit(benchmark::kMicrosecond);

void BM_Undo_StrokeDraw200Samples(benchmark::State& state) {
  ecs::Registry reg;
  Document doc(reg);
  Editor editor(doc);
  json samples = json::array();
  for (int k = 0; k < 200; ++k) samples.push_back({k / 120.0, 2.0 * k, 30.0 * std::sin(0.05 * k), 0.0});
  (void)editor.execute("stroke.draw", {{"samples", samples}});
  for (auto _ : state) {
    (void)editor.undo();
    state.PauseTiming();
    (void)editor.redo();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_Undo_StrokeDraw200Samples)->Unit(benchmark::kMicrosecond);

// The ribbon tool's live preview, rebuilt every frame while drawing: the cage
// of the samples so far and its OpenSubdiv limit surface, tessellated as the
// preview does (4 per face up to 64 samples, 2 beyond).
void BM_LiveRibbonPreview(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<PenSample> samples;
  std::vector<double> widths;
  for (int i = 0; i < n; ++i) {
    samples.push_back({i / 120.0, {100.0, -200.0 + 4.0 * i, 20.0 * std::sin(0.05 * i)}, glm::dquat(1, 0, 0, 0)});
    widths.push_back(10.0 + 20.0 * std::sin(0.03 * i) * std::sin(0.03 * i));
  }
  for (auto _ : state) {
    auto sub = geom::SubdivisionSurface::create(geom::grid_cage(2, n, ribbon_cage(samples, widths)));
    auto mesh = sub->tessellate(n > 64 ? 2 : 4);
    benchmark::DoNotOptimize(mesh);
  }
}
BENCHMARK(BM_LiveRibbonPreview)->Arg(30)->Arg(60)->Arg(120)->Arg(240)->Unit(benchmark::kMicrosecond);

}  // namespace
