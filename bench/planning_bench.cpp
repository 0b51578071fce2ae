// The planners on the paper's Experiment II (scenarios/paper-experiment-2.yaml, obstacles at
// z = 0.4 m), each planned repeatedly in one process, and their inner steps:
//   BM_Plan/<planner>/<max_iterations>   a whole plan (500 = the paper's budget, 200000 = the default)
//   BM_ModifiedApfStep                   gradient of Eqs. 18-21 + limited step + its certified segment
//   BM_ClassicalApfStep                  J^T F of Eqs. 11-14 + limited step + its certified segment
//   BM_PotentialGradient                 the gradient alone
//   BM_AStarExpansion                    one A* expansion: pop the start, certify its 12 neighbours
// Inputs are seeded; results go through benchmark::DoNotOptimize. Each plan reports its path
// length (flange, m), target error (m), iterations and success as counters; the repetitions
// report the median and the spread (5 repetitions unless --benchmark_repetitions says otherwise).
// Run: build/<preset>/bench/planning_bench
#include <benchmark/benchmark.h>

#include <limits>
#include <random>
#include <string>
#include <vector>

#include "apfstar/io/scenario_file.hpp"
#include "apfstar/kinematics/workspace.hpp"
#include "apfstar/planning/apf.hpp"
#include "apfstar/planning/astar.hpp"
#include "apfstar/planning/path_metrics.hpp"
#include "apfstar/planning/planner.hpp"
#include "apfstar/registry/planners.hpp"
#include "apfstar/trajectory/shortening.hpp"
#include "bench_support.hpp"

namespace {

using namespace apfstar;

/// Seeded collision-free configurations of Experiment II with their repulsion active (some link
/// within d_o of an obstacle), where the planners spend their steps.
const std::vector<Joints>& near_configurations() {
  static const std::vector<Joints> qs = [] {
    const CollisionModel& model = *bench::paper_experiment2().model;
    const Robot& robot = model.robot();
    std::mt19937_64 rng(20240612);
    std::vector<Joints> out;
    while (out.size() < 256) {
      Joints q;
      for (int i = 0; i < kDof; ++i) {
        q[i] = robot.joints[i].min_rad + (robot.joints[i].max_rad - robot.joints[i].min_rad) * unit_uniform(rng());
      }
      const double c = model.clearance_m(q);
      if (c > 0.01 && c < 0.15) out.push_back(q);
    }
    return out;
  }();
  return qs;
}

void BM_Plan(benchmark::State& state, const char* planner) {
  Problem p = bench::paper_experiment2();
  p.settings.name = planner;
  p.settings.budget.max_iterations = state.range(0);
  PlanResult r;
  for (auto _ : state) {
    r = plan(p);
    benchmark::DoNotOptimize(r.path.data());
  }
  const PathMetrics m = measure_path(*p.model, r.path, p.goal_position_m);
  state.counters["reached"] = r.success() ? 1 : 0;
  state.counters["iterations"] = static_cast<double>(r.iterations);
  state.counters["local_minima"] = r.local_minima;
  state.counters["path_m"] = m.path_length_m;
  state.counters["target_error_m"] = m.target_error_m;
}
// Medians and spread over repetitions by default (--benchmark_repetitions overrides).
#define APFSTAR_PLAN_BENCH(name, planner) \
  BENCHMARK_CAPTURE(BM_Plan, name, planner)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true)
APFSTAR_PLAN_BENCH(apf_astar, "apf-astar")->Arg(500)->Arg(200000);
APFSTAR_PLAN_BENCH(apf_joint, "apf-joint")->Arg(500);
APFSTAR_PLAN_BENCH(apf, "apf")->Arg(500);
APFSTAR_PLAN_BENCH(astar, "astar")->Arg(500)->Arg(200000);

/// What `apfstar plan` returns by default: the planner's path, measured, then shortened and
/// smoothed (every new segment certified) and measured again; files aside.
void BM_PlanAndShorten(benchmark::State& state) {
  const Problem& p = bench::paper_experiment2();
  PlanResult r;
  ShortenedPath s;
  PathMetrics raw, final_metrics;
  for (auto _ : state) {
    r = plan(p);
    raw = measure_path(*p.model, r.path, p.goal_position_m);
    s = shorten_path(*p.model, r.path, raw, p.settings);
    final_metrics = measure_path(*p.model, s.path, p.goal_position_m);
    benchmark::DoNotOptimize(s.path.data());
  }
  state.counters["reached"] = r.success() ? 1 : 0;
  state.counters["raw_path_m"] = raw.path_length_m;
  state.counters["path_m"] = final_metrics.path_length_m;
  state.counters["target_error_m"] = final_metrics.target_error_m;
  state.counters["collision_free"] = final_metrics.collision_free ? 1 : 0;
}
BENCHMARK(BM_PlanAndShorten)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_PotentialGradient(benchmark::State& state) {
  const Problem& p = bench::paper_experiment2();
  const JointPotential u(*p.model, p.goal, p.goal_position_m, p.settings.field);
  const auto& qs = near_configurations();
  std::size_t i = 0;
  Joints g;
  for (auto _ : state) {
    benchmark::DoNotOptimize(u.value_and_gradient(qs[i++ % qs.size()], g));
    benchmark::DoNotOptimize(g.data());
  }
}
BENCHMARK(BM_PotentialGradient)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_ModifiedApfStep(benchmark::State& state) {
  const Problem& p = bench::paper_experiment2();
  const CollisionModel& model = *p.model;
  const JointPotential u(model, p.goal, p.goal_position_m, p.settings.field);
  const double step = deg_to_rad(p.settings.descent.step_deg);
  const auto& qs = near_configurations();
  std::size_t i = 0;
  Joints g;
  for (auto _ : state) {
    const Joints& q = qs[i++ % qs.size()];
    u.value_and_gradient(q, g);
    const Joints next = limited_step(model.robot(), q, -g, step);
    benchmark::DoNotOptimize(check_segment(model, q, next).collision_free);
  }
}
BENCHMARK(BM_ModifiedApfStep)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_ClassicalApfStep(benchmark::State& state) {
  const Problem& p = bench::paper_experiment2();
  const CollisionModel& model = *p.model;
  const CartesianPotential field(model.obstacles(), p.goal_position_m, p.settings.field);
  const double step = deg_to_rad(p.settings.descent.step_deg);
  const auto& qs = near_configurations();
  std::size_t i = 0;
  for (auto _ : state) {
    const Joints& q = qs[i++ % qs.size()];
    const Joints next = limited_step(model.robot(), q, classical_joint_force(model.kinematics(), field, q), step);
    benchmark::DoNotOptimize(check_segment(model, q, next).collision_free);
  }
}
BENCHMARK(BM_ClassicalApfStep)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_AStarExpansion(benchmark::State& state) {
  const Problem& p = bench::paper_experiment2();
  JointAStar astar(*p.model);
  AStarSettings s = astar_settings(p.settings);
  s.max_expansions = 1;
  s.connect = {0, 0.0};  // the expansion alone, without the straight-segment try
  const auto& qs = near_configurations();
  std::size_t i = 0;
  std::vector<Joints> path;
  for (auto _ : state) {
    path.clear();
    PlanBudget budget(1'000'000, std::numeric_limits<double>::infinity());
    benchmark::DoNotOptimize(astar.search(qs[i++ % qs.size()], p.goal, s, budget, path));
  }
}
BENCHMARK(BM_AStarExpansion)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
