// ECS iteration: a view over 1e6 entities with two components, against a plain
// loop over two std::vectors of the same data (the floor any ECS can reach).
#include <benchmark/benchmark.h>

#include <vector>

#include "engine/ecs/registry.h"

namespace {

struct Position {
  static constexpr std::string_view kTypeName = "bench.Position";
  double x = 0, y = 0, z = 0;
};
struct Velocity {
  static constexpr std::string_view kTypeName = "bench.Velocity";
  double dx = 1, dy = 2, dz = 3;
};

constexpr int kEntities = 1'000'000;

void BM_ViewTwoComponents(benchmark::State& state) {
  spatial::ecs::Registry r;
  for (int i = 0; i < kEntities; ++i) {
    const auto e = r.create();
    r.emplace<Position>(e);
    r.emplace<Velocity>(e);
  }
  for (auto _ : state) {
    r.view<Position, const Velocity>().each([](Position& p, const Velocity& v) {
      p.x += v.dx;
      p.y += v.dy;
      p.z += v.dz;
    });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kEntities);
}
BENCHMARK(BM_ViewTwoComponents)->Unit(benchmark::kMillisecond);

// Half the entities lack Velocity and the pools are in different orders: the
// view must look entities up in the second pool.
void BM_ViewTwoComponentsSparse(benchmark::State& state) {
  spatial::ecs::Registry r;
  std::vector<spatial::ecs::Entity> es;
  for (int i = 0; i < kEntities; ++i) {
    es.push_back(r.create());
    r.emplace<Position>(es.back());
  }
  for (int i = kEntities - 1; i >= 0; i -= 2) r.emplace<Velocity>(es[static_cast<std::size_t>(i)]);
  for (auto _ : state) {
    r.view<Position, const Velocity>().each([](Position& p, const Velocity& v) { p.x += v.dx; });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kEntities / 2);
}
BENCHMARK(BM_ViewTwoComponentsSparse)->Unit(benchmark::kMillisecond);

void BM_PlainVectorsReference(benchmark::State& state) {
  std::vector<Position> ps(kEntities);
  std::vector<Velocity> vs(kEntities);
  for (auto _ : state) {
    for (std::size_t i = 0; i < ps.size(); ++i) {
      ps[i].x += vs[i].dx;
      ps[i].y += vs[i].dy;
      ps[i].z += vs[i].dz;
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kEntities);
}
BENCHMARK(BM_PlainVectorsReference)->Unit(benchmark::kMillisecond);

void BM_CreateEmplaceDestroy(benchmark::State& state) {
  for (auto _ : state) {
    spatial::ecs::Registry r;
    std::vector<spatial::ecs::Entity> es;
    es.reserve(100'000);
    for (int i = 0; i < 100'000; ++i) {
      es.push_back(r.create());
      r.emplace<Position>(es.back());
      r.emplace<Velocity>(es.back());
    }
    for (auto e : es) r.destroy(e);
    benchmark::DoNotOptimize(r.alive_count());
  }
  state.SetItemsProcessed(state.iterations() * 100'000);
}
BENCHMARK(BM_CreateEmplaceDestroy)->Unit(benchmark::kMillisecond);

}  // namespace
