// The frame graph's own cost: 100 empty systems per frame, serial and with a
// worker thread, in a chain (every system depends on the previous one) and
// fully independent.
#include <benchmark/benchmark.h>

#include <string>

#include "engine/frame/frame_graph.h"

namespace {

using namespace spatial;

frame::FrameGraph make_graph(bool independent, unsigned workers, double min_parallel_us = 50.0) {
  frame::FrameGraphBuilder b;
  for (int i = 0; i < 100; ++i) {
    const frame::Phase phase = frame::kAllPhases[static_cast<std::size_t>(i) % frame::kPhaseCount];
    frame::SystemDesc d{"empty" + std::to_string(i), phase, {}, {}, {}};
    if (independent) {
      d.reads.push_back(frame::named_access("bench.shared_input"));
      d.writes.push_back(frame::named_access("bench.output" + std::to_string(i)));
    } else {
      d.writes.push_back(frame::named_access("bench.chain"));
      if (i >= static_cast<int>(frame::kPhaseCount)) d.after.push_back("empty" + std::to_string(i - 6));
    }
    b.add(std::move(d), [](frame::SystemContext&) {});
  }
  auto g = b.compile({.worker_threads = workers, .min_parallel_phase_us = min_parallel_us});
  if (!g) std::abort();
  return std::move(g).value();
}

void run(benchmark::State& state, bool independent, unsigned workers, double min_parallel_us = 50.0) {
  frame::FrameGraph g = make_graph(independent, workers, min_parallel_us);
  ecs::Registry r;
  frame::Resources res;
  std::uint64_t i = 0;
  for (auto _ : state) {
    g.run_frame(r, res, {i, static_cast<double>(i) / 90.0, 1.0 / 90.0});
    ++i;
  }
  state.SetItemsProcessed(state.iterations() * 100);  // systems run
}

void BM_100EmptySystems_Chain_Serial(benchmark::State& s) { run(s, false, 0); }
void BM_100EmptySystems_Independent_Serial(benchmark::State& s) { run(s, true, 0); }
void BM_100EmptySystems_Independent_1Worker(benchmark::State& s) { run(s, true, 1); }
void BM_100EmptySystems_Chain_1Worker(benchmark::State& s) { run(s, false, 1); }
// Forced hand-off to the pool in every phase: the raw cost of parallel dispatch.
void BM_100EmptySystems_Independent_1Worker_Forced(benchmark::State& s) { run(s, true, 1, 0.0); }
BENCHMARK(BM_100EmptySystems_Chain_Serial)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_100EmptySystems_Independent_Serial)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_100EmptySystems_Independent_1Worker)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_100EmptySystems_Chain_1Worker)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_100EmptySystems_Independent_1Worker_Forced)->Unit(benchmark::kMicrosecond);

void BM_Compile100Systems(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(make_graph(true, 0).system_count());
}
BENCHMARK(BM_Compile100Systems)->Unit(benchmark::kMicrosecond);

}  // namespace
