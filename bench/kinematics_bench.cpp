// Kinematics timings: forward kinematics against a naive Eigen 4x4 chain (with the ratio), the
// batch flange positions (with the ratio to one by one), the Monte Carlo workspace, the
// closed-form IK of one pose, and the position-only rule.
// Inputs are precomputed from a seeded generator; results go through benchmark::DoNotOptimize.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "apfstar/kinematics/forward.hpp"
#include "apfstar/kinematics/inverse.hpp"
#include "apfstar/kinematics/inverse_numeric.hpp"
#include "apfstar/kinematics/workspace.hpp"

namespace {

using namespace apfstar;

constexpr std::size_t kInputs = 1024;

const Robot& robot() {
  static const Robot r = irb120();
  return r;
}

const std::vector<Joints>& configurations() {
  static const std::vector<Joints> qs = [] {
    std::mt19937_64 rng(20240601);
    std::vector<Joints> out(kInputs);
    for (Joints& q : out) {
      for (int i = 0; i < kDof; ++i) {
        std::uniform_real_distribution<double> u(robot().joints[i].min_rad, robot().joints[i].max_rad);
        q[i] = u(rng);
      }
    }
    return out;
  }();
  return qs;
}

/// The naive method: Eq. (1) as six general 4x4 products, std::sin/std::cos every time.
void naive_frames(const Robot& r, const Joints& q, std::array<Eigen::Matrix4d, kDof + 1>& out) {
  out[0].setIdentity();
  for (int i = 0; i < kDof; ++i) {
    const DhJoint& j = r.joints[i];
    const double th = q[i] + j.offset_rad;
    const double ct = std::cos(th), st = std::sin(th);
    const double ca = std::cos(j.alpha_rad), sa = std::sin(j.alpha_rad);
    Eigen::Matrix4d a;
    a << ct, -st * ca, st * sa, j.a_m * ct,  //
        st, ct * ca, -ct * sa, j.a_m * st,   //
        0, sa, ca, j.d_m,                    //
        0, 0, 0, 1;
    out[i + 1] = out[i] * a;
  }
}

void BM_FkFrames(benchmark::State& state) {
  const ForwardKinematics fk(robot());
  const auto& qs = configurations();
  FrameSet f;
  std::size_t k = 0;
  for (auto _ : state) {
    fk.frames(qs[k], f);
    benchmark::DoNotOptimize(f);
    k = (k + 1) % kInputs;
  }
}
BENCHMARK(BM_FkFrames);

void BM_FkNaiveEigen4x4(benchmark::State& state) {
  const auto& qs = configurations();
  std::array<Eigen::Matrix4d, kDof + 1> f;
  std::size_t k = 0;
  for (auto _ : state) {
    naive_frames(robot(), qs[k], f);
    benchmark::DoNotOptimize(f);
    k = (k + 1) % kInputs;
  }
}
BENCHMARK(BM_FkNaiveEigen4x4);

void BM_FlangePositionsBatch(benchmark::State& state) {
  const ForwardKinematics fk(robot());
  const auto& qs = configurations();
  std::vector<Vec3> out(qs.size());
  for (auto _ : state) {
    fk.flange_positions(qs, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  // Per configuration: seconds per item.
  state.counters["per_config"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(qs.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FlangePositionsBatch);

/// The paper's Table 2 run: 20,000 seeded Monte Carlo samples (target: at most 5 ms).
void BM_Workspace20000(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(sample_workspace(robot(), 20000, 1));
}
BENCHMARK(BM_Workspace20000)->Unit(benchmark::kMillisecond);

const std::vector<Frame>& poses() {
  static const std::vector<Frame> ps = [] {
    const ForwardKinematics fk(robot());
    std::vector<Frame> out;
    for (const Joints& q : configurations()) out.push_back(fk.flange(q));
    return out;
  }();
  return ps;
}

void BM_ClosedFormIkSolve(benchmark::State& state) {
  const auto ik = ClosedFormIk::create(robot());
  const auto& ps = poses();
  IkSolutionSet set;
  std::size_t k = 0;
  long solutions = 0;
  for (auto _ : state) {
    ik->solve(ps[k], set);
    benchmark::DoNotOptimize(set);
    solutions += set.count;
    k = (k + 1) % kInputs;
  }
  state.counters["solutions_per_pose"] = static_cast<double>(solutions) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ClosedFormIkSolve);

void BM_SolvePose(benchmark::State& state) {
  const auto& ps = poses();
  const auto& qs = configurations();
  std::size_t k = 0;
  for (auto _ : state) {
    auto s = solve_pose(robot(), ps[k], qs[(k + 1) % kInputs]);
    benchmark::DoNotOptimize(s.data());
    k = (k + 1) % kInputs;
  }
}
BENCHMARK(BM_SolvePose);

/// Position-only goals: reachable positions (flange positions of random configurations), and
/// references: home (arg 0) or another random configuration (arg 1, so the fallbacks run).
void BM_SolvePosition(benchmark::State& state) {
  const ForwardKinematics fk(robot());
  const auto& qs = configurations();
  std::vector<Vec3> targets;
  for (const Joints& q : qs) targets.push_back(fk.flange_position(q));
  const bool random_reference = state.range(0) != 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const Joints ref = random_reference ? qs[(k + 7) % kInputs] : Joints::Zero();
    auto s = solve_position(robot(), targets[k], ref);
    benchmark::DoNotOptimize(s.data());
    k = (k + 1) % kInputs;
  }
}
BENCHMARK(BM_SolvePosition)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// The paper's Table 3 goals from home: the case the planner hits.
void BM_SolvePositionTable3(benchmark::State& state) {
  const Vec3 goals[] = {Vec3(0, 0.346, 0.46), Vec3(0.09, -0.335, 0.297), Vec3(0.09, 0.335, 0.297)};
  std::size_t k = 0;
  for (auto _ : state) {
    auto s = solve_position(robot(), goals[k], Joints::Zero());
    benchmark::DoNotOptimize(s.data());
    k = (k + 1) % 3;
  }
}
BENCHMARK(BM_SolvePositionTable3);

void BM_SolveNumericFromNearby(benchmark::State& state) {
  const auto& qs = configurations();
  const auto& ps = poses();
  std::vector<Joints> seeds;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (const Joints& q : qs) {
    Joints s = q;
    for (int i = 0; i < kDof; ++i) s[i] += u(rng);
    seeds.push_back(s.cwiseMax(robot().lower_limits()).cwiseMin(robot().upper_limits()));
  }
  std::size_t k = 0;
  for (auto _ : state) {
    auto s = solve_numeric(robot(), ps[k], seeds[k]);
    benchmark::DoNotOptimize(s);
    k = (k + 1) % kInputs;
  }
}
BENCHMARK(BM_SolveNumericFromNearby)->Unit(benchmark::kMicrosecond);

/// The console output, plus the per-iteration real time of every run for the ratio.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration && r.iterations > 0) {
        const auto n = static_cast<double>(r.iterations);
        seconds[r.benchmark_name()] = {r.real_accumulated_time / n, r.cpu_accumulated_time / n};
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, std::pair<double, double>> seconds;  // real, CPU per iteration
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto ours = reporter.seconds.find("BM_FkFrames");
  const auto naive = reporter.seconds.find("BM_FkNaiveEigen4x4");
  if (ours != reporter.seconds.end() && naive != reporter.seconds.end() && ours->second.second > 0 &&
      ours->second.first > 0) {
    const auto [ours_real, ours_cpu] = ours->second;
    const auto [naive_real, naive_cpu] = naive->second;
    std::printf(
        "forward kinematics, all 7 frames: ours %.1f ns CPU (%.1f real), naive Eigen 4x4 "
        "+ std::sin/cos %.1f ns CPU (%.1f real); ratio naive/ours = %.2f CPU, %.2f real\n",
        ours_cpu * 1e9, ours_real * 1e9, naive_cpu * 1e9, naive_real * 1e9, naive_cpu / ours_cpu,
        naive_real / ours_real);
    const auto batch = reporter.seconds.find("BM_FlangePositionsBatch");
    if (batch != reporter.seconds.end() && batch->second.second > 0) {
      const double per_config_cpu = batch->second.second / static_cast<double>(kInputs);
      std::printf(
          "batch flange positions: %.1f ns CPU per configuration; ratio one-by-one/batch = "
          "%.2f CPU\n",
          per_config_cpu * 1e9, ours_cpu / per_config_cpu);
    }
  }
  benchmark::Shutdown();
  return 0;
}
