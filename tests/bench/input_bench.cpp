// Per-sample cost of the pen's input chain: the sample guard, the 1€ filters
// (position and orientation) and the gesture classifier. Target: <= 50 us.
#include <benchmark/benchmark.h>

#include "engine/input/one_euro_filter.h"
#include "engine/input/sample_guard.h"
#include "game/gesture/gesture_generator.h"

namespace {

using namespace spatial;

void BM_FilterAndClassifyPerSample(benchmark::State& state) {
  const auto drags = game::generate_dataset(3, 10, 2);
  input::SampleGuard guard;
  input::OneEuroFilter3 position({120.0, 1.0, 0.05, 1.0});
  input::OneEuroRotation rotation;
  game::GestureClassifier classifier;
  std::size_t d = 0, i = 0;
  double t_offset = 0.0;
  for (auto _ : state) {
    const auto& drag = drags[d];
    const double t = t_offset + drag.t[i];
    if (guard.check(t, drag.p[i], glm::dquat(1, 0, 0, 0)) != input::SampleVerdict::Jump) {
      benchmark::DoNotOptimize(position.filter(drag.p[i], t));
      benchmark::DoNotOptimize(rotation.filter(glm::angleAxis(0.001 * static_cast<double>(i), glm::dvec3(0, 0, 1)), t));
      benchmark::DoNotOptimize(classifier.add(t, drag.p[i]));
    }
    if (++i == drag.t.size()) {
      classifier.finish();
      classifier.reset();
      i = 0;
      t_offset = t + 1.0;
      d = (d + 1) % drags.size();
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FilterAndClassifyPerSample);

}  // namespace
