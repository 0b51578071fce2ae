// One configuration's full collision check (FK + link capsules against n spheres + self pairs)
// beside FCL answering the same distance queries, for n = 2, 8, 32, 128; and one certified
// straight segment of 10 degrees in open space. Ratios are printed at the end.
#include <benchmark/benchmark.h>
#include <fcl/fcl.h>

#include <cstdio>
#include <map>
#include <random>
#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "cpu_time_reporter.hpp"
#include "fcl_clearance.hpp"
#include "fcl_shapes.hpp"

namespace {

using namespace apfstar;

struct Scene {
  std::vector<Sphere> spheres;
  std::vector<Joints> configs;
};

Scene make_scene(int n) {
  std::mt19937_64 rng(100 + n);
  std::uniform_real_distribution<double> u(-1, 1), r(0.02, 0.06);
  Scene s;
  const Robot robot = irb120();
  // Spheres in a shell around the robot (0.75-1.2 m), so that every check runs to the end.
  while (static_cast<int>(s.spheres.size()) < n) {
    const Vec3 p(u(rng), u(rng), u(rng));
    if (p.norm() > 1e-3) s.spheres.push_back({p.normalized() * (0.75 + 0.45 * std::fabs(u(rng))), r(rng)});
  }
  for (int k = 0; k < 256; ++k) {
    Joints q;
    for (int i = 0; i < kDof; ++i) {
      q[i] = robot.joints[i].min_rad + (robot.joints[i].max_rad - robot.joints[i].min_rad) * (u(rng) + 1) / 2;
    }
    s.configs.push_back(q);
  }
  return s;
}

void BM_OurFullCheck(benchmark::State& state) {
  const Scene s = make_scene(static_cast<int>(state.range(0)));
  const CollisionModel model(irb120(), s.spheres);
  // How often a self pair is the closest one: why the pair loop visits self pairs first.
  int self_closest = 0;
  for (const Joints& q : s.configs) self_closest += model.closest(q).kind == ClosestPair::Kind::kSelf;
  state.counters["self_closest"] = static_cast<double>(self_closest) / static_cast<double>(s.configs.size());
  std::size_t k = 0;
  LinkGeometry g;  // scratch, as on FCL's side below
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.clearance_m(s.configs[k++ & 255], g));
  }
}

/// The link-obstacle pass of the pair loop from kWideFrom spheres on, the two ways it can run:
/// vectorized (what PairLimit::kFixed gets) or pair by pair with the bounding-sphere test (what
/// PairLimit::kTightening gets), under a fixed 0.3 m limit like the repulsive field's
/// (range(2) = 0) and under the clearance's tightening one (range(2) = 1). Spheres crowd the
/// arm, 0.35-0.7 m from the base.
template <PairLimit kPath>
void BM_PairLoop(benchmark::State& state) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), r(0.01, 0.03);
  const Robot robot = irb120();
  std::vector<Sphere> spheres;
  while (static_cast<int>(spheres.size()) < state.range(0)) {
    const Vec3 p(u(rng), u(rng), u(rng));
    if (p.norm() < 1e-3) continue;
    const Vec3 c = p.normalized() * (0.35 + 0.35 * std::fabs(u(rng)));
    if (c.z() > 0.1) spheres.push_back({c, r(rng)});
  }
  const CollisionModel model(robot, spheres);
  std::vector<LinkGeometry> gs(256);
  for (LinkGeometry& g : gs) {
    Joints q;
    for (int i = 0; i < kDof; ++i) {
      q[i] = robot.joints[i].min_rad + (robot.joints[i].max_rad - robot.joints[i].min_rad) * (u(rng) + 1) / 2;
    }
    model.geometry(q, g);
  }
  const bool tightening = state.range(1) != 0;
  std::size_t k = 0;
  for (auto _ : state) {
    double best = tightening ? std::numeric_limits<double>::infinity() : 0.3, sum = 0.0;
    model.for_each_pair<kPath>(
        gs[k++ & 255], [&](const PairIndex&) { return best; },
        [&](const PairIndex&, double d) {
          if (tightening)
            best = std::min(best, d);
          else if (d < best)
            sum += d;
        });
    benchmark::DoNotOptimize(best + sum);
  }
}

/// What both sides share: FK and placing the capsules (the FCL side uses our placement).
void BM_FkAndPlacement(benchmark::State& state) {
  const Scene s = make_scene(2);
  const CollisionModel model(irb120(), s.spheres);
  std::size_t k = 0;
  LinkGeometry g;
  for (auto _ : state) {
    model.geometry(s.configs[k++ & 255], g);
    benchmark::DoNotOptimize(g.capsules[0].a_m.x());
  }
}

void BM_FclFullCheck(benchmark::State& state) {
  const Scene s = make_scene(static_cast<int>(state.range(0)));
  const CollisionModel model(irb120(), s.spheres);
  std::vector<fcl_shapes::FclObject> spheres;
  for (const Sphere& sp : s.spheres) spheres.push_back(fcl_shapes::fcl_object(ObstacleShape(sp)));
  const bench::FclClearance fcl(model, std::move(spheres));
  LinkGeometry g;
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(fcl.clearance_m(s.configs[k++ & 255], g));
}

void BM_CertifiedSegment10DegOpenSpace(benchmark::State& state) {
  const Scene s = make_scene(8);
  const CollisionModel model(irb120(), s.spheres);
  std::vector<std::pair<Joints, Joints>> segments;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> sign(0, 1);
  for (const Joints& q : s.configs) {
    if (model.clearance_m(q) < 0.15) continue;
    Joints b = q;
    for (int i = 0; i < kDof; ++i) b[i] += (sign(rng) ? 1 : -1) * deg_to_rad(10);
    segments.push_back({q, b});
  }
  std::size_t k = 0;
  int evaluations = 0;
  for (auto _ : state) {
    const auto& [a, b] = segments[k++ % segments.size()];
    const SegmentCheck c = check_segment(model, a, b);
    evaluations += c.evaluations;
    benchmark::DoNotOptimize(c.collision_free);
  }
  state.counters["evaluations"] = static_cast<double>(evaluations) / static_cast<double>(state.iterations());
}

BENCHMARK(BM_OurFullCheck)->Arg(2)->Arg(8)->Arg(32)->Arg(128);
BENCHMARK(BM_FclFullCheck)->Arg(2)->Arg(8)->Arg(32)->Arg(128);
BENCHMARK(BM_PairLoop<PairLimit::kFixed>)->Args({32, 0})->Args({128, 0})->Args({32, 1})->Args({128, 1});
BENCHMARK(BM_PairLoop<PairLimit::kTightening>)->Args({32, 0})->Args({128, 0})->Args({32, 1})->Args({128, 1});
BENCHMARK(BM_FkAndPlacement);
BENCHMARK(BM_CertifiedSegment10DegOpenSpace);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  apfstar::bench::CpuTimeReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double shared = 1e9 * reporter.cpu_s("BM_FkAndPlacement");
  std::printf(
      "\nfull check of one configuration (CPU ns): n, ours, FCL, FCL/ours, and the same ratio\n"
      "without the FK and placement both sides share (%.1f ns)\n",
      shared);
  for (int n : {2, 8, 32, 128}) {
    const double ours = 1e9 * reporter.cpu_s("BM_OurFullCheck/" + std::to_string(n));
    const double fcl = 1e9 * reporter.cpu_s("BM_FclFullCheck/" + std::to_string(n));
    if (ours > 0) {
      std::printf("  %4d  %8.1f  %9.1f  %6.1fx", n, ours, fcl, fcl / ours);
      if (shared > 0 && ours > shared) std::printf("  %6.1fx", (fcl - shared) / (ours - shared));
      std::printf("\n");
    }
  }
  std::printf(
      "\nlink-obstacle pass among spheres crowding the arm (CPU ns): n, limit, vectorized,\n"
      "pair by pair with the bounding-sphere test, and pair by pair / vectorized\n");
  for (int limit = 0; limit < 2; ++limit) {
    for (int n : {32, 128}) {
      char wide_name[64], pairwise_name[64];
      std::snprintf(wide_name, sizeof wide_name, "BM_PairLoop<PairLimit::kFixed>/%d/%d", n, limit);
      std::snprintf(pairwise_name, sizeof pairwise_name, "BM_PairLoop<PairLimit::kTightening>/%d/%d", n, limit);
      const double wide = 1e9 * reporter.cpu_s(wide_name);
      const double pairwise = 1e9 * reporter.cpu_s(pairwise_name);
      if (wide > 0 && pairwise > 0) {
        std::printf("  %4d  %-16s  %8.1f  %8.1f  %5.2fx\n", n, limit ? "tightening" : "fixed 0.3 m", wide, pairwise,
                    pairwise / wide);
      }
    }
  }
  benchmark::Shutdown();
  return 0;
}
