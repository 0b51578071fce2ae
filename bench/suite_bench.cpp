// The suite's micro-benchmarks, on the paper's Experiment II scene
// (scenarios/paper-experiment-2.yaml): forward kinematics, inverse kinematics, one
// configuration's clearance, one certified segment (an APF step long, and a long one), one
// modified-APF step, one A* expansion, and whole plans of Experiment II by apf-astar and by
// OMPL's rrt-connect (the baseline, in the same process). Inputs come from a seeded generator;
// results go through benchmark::DoNotOptimize. Run: build/<preset>/bench/suite_bench.
//
// The APF step is ModifiedApf::descend with a budget of one iteration (the gradient of Eqs.
// 18-21, the limited step and its certified segment, the local-minimum rule); the A* expansion is
// JointAStar::search from a free configuration with max_expansions = 1 (popping the start and
// certifying its 12 lattice neighbours), so both include their call's small setup.
#include <benchmark/benchmark.h>

#include <limits>
#include <random>
#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/kinematics/inverse.hpp"
#include "apfstar/planning/apf.hpp"
#include "apfstar/planning/astar.hpp"
#include "apfstar/planning/planner.hpp"
#include "apfstar/registry/planners.hpp"
#include "bench_support.hpp"

namespace {

using namespace apfstar;

constexpr std::size_t kInputs = 1024;

/// Seeded collision-free configurations of Experiment II within the limits.
const std::vector<Joints>& free_configurations() {
  static const std::vector<Joints> qs = [] {
    const CollisionModel& model = *bench::paper_experiment2().model;
    const Robot& robot = model.robot();
    std::mt19937_64 rng(20240612);
    std::vector<Joints> out;
    while (out.size() < kInputs) {
      Joints q;
      for (int i = 0; i < kDof; ++i) {
        q[i] = std::uniform_real_distribution<double>(robot.joints[i].min_rad, robot.joints[i].max_rad)(rng);
      }
      if (model.clearance_m(q) > 0.01) out.push_back(q);
    }
    return out;
  }();
  return qs;
}

/// Pairs (a, b) of free configurations with b a step of `step_rad` from a in a random direction,
/// the segment itself certified free.
std::vector<std::pair<Joints, Joints>> free_segments(double step_rad) {
  const CollisionModel& model = *bench::paper_experiment2().model;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<std::pair<Joints, Joints>> out;
  for (const Joints& a : free_configurations()) {
    Joints d;
    for (int i = 0; i < kDof; ++i) d[i] = n(rng);
    const Joints b = a + step_rad * d.normalized();
    if (model.robot().within_limits(b) && check_segment(model, a, b).collision_free) out.emplace_back(a, b);
  }
  return out;
}

void BM_ForwardKinematicsFlange(benchmark::State& state) {
  const ForwardKinematics& fk = bench::paper_experiment2().model->kinematics();
  const auto& qs = free_configurations();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fk.flange_position(qs[i++ % kInputs]));
  }
}
BENCHMARK(BM_ForwardKinematicsFlange);

void BM_ForwardKinematicsAllFrames(benchmark::State& state) {
  const ForwardKinematics& fk = bench::paper_experiment2().model->kinematics();
  const auto& qs = free_configurations();
  FrameSet frames;
  std::size_t i = 0;
  for (auto _ : state) {
    fk.frames(qs[i++ % kInputs], frames);
    benchmark::DoNotOptimize(frames);
  }
}
BENCHMARK(BM_ForwardKinematicsAllFrames);

void BM_InverseKinematicsClosedFormPose(benchmark::State& state) {
  const Robot& robot = bench::paper_experiment2().model->robot();
  const std::optional<ClosedFormIk> ik = ClosedFormIk::create(robot);
  const ForwardKinematics& fk = bench::paper_experiment2().model->kinematics();
  std::vector<Frame> poses;
  for (const Joints& q : free_configurations()) poses.push_back(fk.frames(q)[kDof]);
  IkSolutionSet out;
  std::size_t i = 0;
  for (auto _ : state) {
    ik->solve(poses[i++ % kInputs], out);
    benchmark::DoNotOptimize(out.count);
  }
}
BENCHMARK(BM_InverseKinematicsClosedFormPose);

void BM_InverseKinematicsPositionRule(benchmark::State& state) {
  const Robot& robot = bench::paper_experiment2().model->robot();
  const ForwardKinematics& fk = bench::paper_experiment2().model->kinematics();
  std::vector<Vec3> targets;
  for (const Joints& q : free_configurations()) targets.push_back(fk.flange_position(q));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_position(robot, targets[i++ % kInputs], Joints::Zero()));
  }
}
BENCHMARK(BM_InverseKinematicsPositionRule);

void BM_ClearanceOneConfiguration(benchmark::State& state) {
  const CollisionModel& model = *bench::paper_experiment2().model;
  const auto& qs = free_configurations();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.clearance_m(qs[i++ % kInputs]));
  }
}
BENCHMARK(BM_ClearanceOneConfiguration);

/// Arg: the segment's joint-space length in degrees (2 = one APF step of the paper).
void BM_CertifiedSegment(benchmark::State& state) {
  const CollisionModel& model = *bench::paper_experiment2().model;
  const auto segments = free_segments(deg_to_rad(static_cast<double>(state.range(0))));
  std::size_t i = 0;
  std::int64_t evaluations = 0;
  for (auto _ : state) {
    const auto& [a, b] = segments[i++ % segments.size()];
    const SegmentCheck c = check_segment(model, a, b);
    evaluations += c.evaluations;
    benchmark::DoNotOptimize(c.collision_free);
  }
  state.counters["evaluations"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_CertifiedSegment)->Arg(2)->Arg(30);

void BM_ModifiedApfOneStep(benchmark::State& state) {
  const Problem& p = bench::paper_experiment2();
  const ModifiedApf apf(p);
  std::vector<Joints> path;
  path.reserve(4);
  for (auto _ : state) {
    path.assign(1, p.start);
    PlanBudget budget(1, std::numeric_limits<double>::infinity());
    benchmark::DoNotOptimize(apf.descend(path, budget));
    benchmark::DoNotOptimize(path.back());
  }
}
BENCHMARK(BM_ModifiedApfOneStep);

void BM_AStarOneExpansion(benchmark::State& state) {
  const Problem& p = bench::paper_experiment2();
  JointAStar astar(*p.model);
  AStarSettings s = astar_settings(p.settings);
  s.max_expansions = 1;
  std::vector<Joints> path;
  for (auto _ : state) {
    path.clear();
    PlanBudget budget(1'000'000, std::numeric_limits<double>::infinity());
    benchmark::DoNotOptimize(astar.search(p.start, p.goal, s, budget, path));
  }
}
BENCHMARK(BM_AStarOneExpansion);

void BM_PlanExperiment2(benchmark::State& state, const char* planner) {
  Problem p = bench::paper_experiment2();
  p.settings.name = planner;
  bool reached = true;
  for (auto _ : state) {
    const PlanResult r = plan(p);
    reached = reached && r.success();
    benchmark::DoNotOptimize(r.path.data());
  }
  if (!reached) state.SkipWithError("a plan did not reach the goal");
}
BENCHMARK_CAPTURE(BM_PlanExperiment2, apf_astar, "apf-astar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanExperiment2, rrt_connect, "rrt-connect")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
