// Registration cost per corrected sample (pose: position and orientation,
// tracker -> screen frame), for each correction method fitted on the
// simulator's data. Target: <= 10 us per sample on one core.
#include <benchmark/benchmark.h>

#include <random>

#include "calib/fit_correction.h"
#include "calib/registration.h"
#include "calib/tracker_simulator.h"

namespace {

using namespace spatial::calib;

void run(benchmark::State& state, Method method) {
  const TrackerSimulator sim;
  std::mt19937 rng(1);
  const auto eye = sim.eye_set(rng), pen = sim.pen_set(rng);
  auto fit = fit_correction(eye, pen, method);
  if (!fit) {
    state.SkipWithError(fit.error().message.c_str());
    return;
  }
  const Registration reg(std::shared_ptr<const PositionCorrection>(std::move(fit->correction)), Mat4(1.0), EyeModel{},
                         DepthCorrection{});
  std::vector<Pose> poses;
  for (const PointPair& p : sim.sample_box(sim.options().pen_centre, sim.options().pen_size, 256, rng))
    poses.push_back({p.magnetic, glm::angleAxis(0.3, glm::normalize(p.magnetic))});
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(reg.to_screen(poses[k++ & 255]));
  }
  state.SetLabel(fit->chosen);
  state.SetItemsProcessed(state.iterations());
}

void BM_RegisterSample_Paper(benchmark::State& s) { run(s, Method::Paper); }
void BM_RegisterSample_Polynomial(benchmark::State& s) { run(s, Method::Polynomial); }
void BM_RegisterSample_Rbf(benchmark::State& s) { run(s, Method::Rbf); }
void BM_RegisterSample_Best(benchmark::State& s) { run(s, Method::Best); }
BENCHMARK(BM_RegisterSample_Paper);
BENCHMARK(BM_RegisterSample_Polynomial);
BENCHMARK(BM_RegisterSample_Rbf);
BENCHMARK(BM_RegisterSample_Best);

}  // namespace
