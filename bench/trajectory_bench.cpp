// Shortening and time parameterization of Experiment II's path (scenarios/paper-experiment-2.yaml,
// planned once by apf-astar with the scenario's settings): what `apfstar plan` adds after the
// planner. The target of issue #7 is shortening plus time parameterization within 1 ms
// (BM_ShortenAndTimeExperiment2; on a loaded machine read the CPU column). The pieces are timed
// too: the shortcut pass, the smoothing pass, and the trajectory (blend certification and
// TOPP-RA) of the final path and of the raw one. Run: build/<preset>/bench/trajectory_bench.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "apfstar/io/scenario_file.hpp"
#include "apfstar/planning/path_metrics.hpp"
#include "apfstar/planning/planner.hpp"
#include "apfstar/registry/planners.hpp"
#include "apfstar/trajectory/shortening.hpp"
#include "apfstar/trajectory/time_parameterization.hpp"
#include "bench_support.hpp"

namespace {

using namespace apfstar;

struct Experiment2 {
  Problem problem;
  std::vector<Joints> raw;
  PathMetrics raw_metrics;
  std::vector<Joints> shortened;   // after the shortcut pass
  std::vector<Joints> final_path;  // after smoothing too
  TimingSettings timing;
};

const Experiment2& experiment2() {
  static const Experiment2 e = [] {
    Experiment2 x;
    x.problem = bench::paper_experiment2();
    x.raw = plan(x.problem).path;
    x.raw_metrics = measure_path(*x.problem.model, x.raw, x.problem.goal_position_m);
    PlannerSettings no_smoothing = x.problem.settings;
    no_smoothing.shortening.smoothing_deviation_deg = 0.0;
    x.shortened = shorten_path(*x.problem.model, x.raw, x.raw_metrics, no_smoothing).path;
    x.final_path = shorten_path(*x.problem.model, x.raw, x.raw_metrics, x.problem.settings).path;
    x.timing.motion.margin_m = clearance_to_keep_m(x.raw_metrics.min_clearance_m, x.problem.settings.shortening,
                                                   x.problem.settings.clearance_margin_m);
    return x;
  }();
  return e;
}

void BM_ShortenAndTimeExperiment2(benchmark::State& state) {
  const Experiment2& e = experiment2();
  for (auto _ : state) {
    const ShortenedPath s = shorten_path(*e.problem.model, e.raw, e.raw_metrics, e.problem.settings);
    benchmark::DoNotOptimize(plan_trajectory(*e.problem.model, s.path, e.timing).trajectory.duration_s());
  }
  state.counters["raw_waypoints"] = static_cast<double>(e.raw.size());
  state.counters["final_waypoints"] = static_cast<double>(e.final_path.size());
}
BENCHMARK(BM_ShortenAndTimeExperiment2)->Unit(benchmark::kMicrosecond);

void BM_ShortcutExperiment2(benchmark::State& state) {
  const Experiment2& e = experiment2();
  ShortcutSettings s;
  s.random_attempts = static_cast<int>(e.problem.settings.shortening.shortcut_attempts);
  s.seed = e.problem.settings.seed;
  s.motion.margin_m = e.timing.motion.margin_m;
  for (auto _ : state) benchmark::DoNotOptimize(shortcut_path(*e.problem.model, e.raw, s).path.size());
}
BENCHMARK(BM_ShortcutExperiment2)->Unit(benchmark::kMicrosecond);

void BM_SmoothExperiment2(benchmark::State& state) {
  const Experiment2& e = experiment2();
  SmoothingSettings s;
  s.deviation_rad = deg_to_rad(e.problem.settings.shortening.smoothing_deviation_deg);
  s.motion.margin_m = e.timing.motion.margin_m;
  for (auto _ : state) benchmark::DoNotOptimize(smooth_path(*e.problem.model, e.shortened, s).path.size());
}
BENCHMARK(BM_SmoothExperiment2)->Unit(benchmark::kMicrosecond);

void BM_TimeFinalPathExperiment2(benchmark::State& state) {
  const Experiment2& e = experiment2();
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan_trajectory(*e.problem.model, e.final_path, e.timing).trajectory.duration_s());
  }
}
BENCHMARK(BM_TimeFinalPathExperiment2)->Unit(benchmark::kMicrosecond);

void BM_TimeRawPathExperiment2(benchmark::State& state) {
  const Experiment2& e = experiment2();
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan_trajectory(*e.problem.model, e.raw, e.timing).trajectory.duration_s());
  }
}
BENCHMARK(BM_TimeRawPathExperiment2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
