// How soon after its time budget each planner stops: the caged world with no way out of the
// planner harness (tests/planning/planning_fixtures.hpp, boxed_in), unlimited iterations and a
// 0.2 s budget, every planner that searches there (apf and apf-joint stop blocked at their
// first step, long before the budget).
//   BM_TimeBudget/<planner>   the wall time of one plan (the benchmark's time); counters:
//                             overrun_ms (wall time minus the budget), time_budget (1 when the
//                             plan stopped on its time budget)
// A measurement of the planners on this machine, under its load: the harness asserts only that
// the planners stop on their budget, and tests/planning/budget_test.cpp pins where PlanBudget
// trips on a fake clock. Run: build/<preset>/bench/time_budget_bench
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>

#include "apfstar/registry/planners.hpp"
#include "planning/planning_fixtures.hpp"

namespace {

using namespace apfstar;

constexpr double kBudgetS = 0.2;

/// The harness's caged arm with a goal far outside the cage, planned by `planner`.
Problem caged(const char* planner) {
  Joints q;
  q << 0.3, 0.2, -0.3, 0.5, 0.6, 0.0;
  PlannerSettings s;
  s.name = planner;
  s.clearance_margin_m = 0.0;  // the cage leaves 0.5 mm around the arm
  s.budget.max_iterations = 1'000'000'000;
  s.astar.max_expansions = 1'000'000'000;
  s.budget.time_limit_s = kBudgetS;
  Problem p = test::boxed_in(q, s);
  std::mt19937_64 rng(8);
  p.goal = test::goal_outside_cage(p, q, rng);
  p.goal_position_m = p.model->kinematics().flange_position(p.goal);
  return p;
}

void BM_TimeBudget(benchmark::State& state, const char* planner) {
  const Problem p = caged(planner);
  double overrun_s = 0;
  double on_budget = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = plan(p);
    overrun_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - kBudgetS;
    on_budget += r.status == PlanStatus::kTimeBudget ? 1 : 0;
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["overrun_ms"] = benchmark::Counter(1e3 * overrun_s, benchmark::Counter::kAvgIterations);
  state.counters["time_budget"] = benchmark::Counter(on_budget, benchmark::Counter::kAvgIterations);
}
#define APFSTAR_BUDGET_BENCH(name, planner) \
  BENCHMARK_CAPTURE(BM_TimeBudget, name, planner)->Unit(benchmark::kMillisecond)->Iterations(3)
APFSTAR_BUDGET_BENCH(astar, "astar");
APFSTAR_BUDGET_BENCH(apf_astar, "apf-astar");
APFSTAR_BUDGET_BENCH(rrt_connect, "rrt-connect");
APFSTAR_BUDGET_BENCH(prm, "prm");
APFSTAR_BUDGET_BENCH(rrt_star, "rrt-star");
APFSTAR_BUDGET_BENCH(bit_star, "bit-star");

}  // namespace

BENCHMARK_MAIN();
