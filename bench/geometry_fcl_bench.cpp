// Our capsule-sphere and capsule-capsule distances beside FCL 0.7's on the same seeded pairs.
//
// Each benchmark iteration runs all kPairs queries (precomputed, robot-scale, separated shapes);
// the per_query counter is CPU time / kPairs. FCL is measured two ways:
// - "FclDistance": fcl::distance(geometry, transform, ...), the public API (dispatch table,
//   a solver allocated per call, result bookkeeping);
// - "FclKernel": the closed-form fcl::detail functions that API ends in (the same math as ours,
//   without the overhead), for a like-for-like comparison.
// FCL's shapes and transforms are built once, outside the timing: in a planner the link poses
// change every query, so converting segments to FCL transforms would cost FCL extra there.
// A summary with the ratios is printed after the table.
#include <benchmark/benchmark.h>
#include <fcl/fcl.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "apfstar/geometry/distance.hpp"
#include "cpu_time_reporter.hpp"
#include "fcl_shapes.hpp"

namespace {

using apfstar::Capsule;
using apfstar::Sphere;
using apfstar::Vec3;
using apfstar::fcl_shapes::capsule_transform;
using apfstar::fcl_shapes::translation;

constexpr std::size_t kPairs = 1024;

struct Pairs {
  // Ours.
  std::vector<Capsule> links, others;
  std::vector<Sphere> spheres;
  // FCL's, for the same pairs.
  std::vector<std::unique_ptr<fcl::Capsuled>> f_links, f_others;
  std::vector<std::unique_ptr<fcl::Sphered>> f_spheres;
  std::vector<fcl::Transform3d> tf_links, tf_others, tf_spheres;
};

/// Robot-scale pairs: links 0.1 .. 1 m long with radii 3 .. 15 cm in a 2 m workspace, obstacle
/// spheres; radii shrunk where needed so every pair is separated (FCL's sphere-capsule returns
/// a sentinel on contact).
Pairs make_pairs() {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> pos(-1.0, 1.0);
  std::uniform_real_distribution<double> len(0.1, 1.0);
  std::uniform_real_distribution<double> rad(0.03, 0.15);
  std::normal_distribution<double> g(0.0, 1.0);
  auto point = [&] { return Vec3(pos(rng), pos(rng), pos(rng)); };
  auto unit = [&] { return Vec3(g(rng), g(rng), g(rng)).normalized(); };
  auto capsule = [&] {
    const Vec3 a = point();
    return Capsule{a, a + len(rng) * unit(), rad(rng)};
  };
  Pairs p;
  while (p.links.size() < kPairs) {
    Capsule link = capsule();
    Capsule other = capsule();
    Sphere sphere{point(), rad(rng)};
    const double axis_cc = apfstar::capsule_capsule_distance_m({link.a_m, link.b_m, 0.0}, {other.a_m, other.b_m, 0.0});
    const double axis_cs = apfstar::capsule_sphere_distance_m({link.a_m, link.b_m, 0.0}, Sphere{sphere.center_m, 0.0});
    if (axis_cc < 1e-3 || axis_cs < 1e-3) continue;
    const double limit = 0.9 * std::min(axis_cc, axis_cs);
    if (link.radius_m + other.radius_m > limit || link.radius_m + sphere.radius_m > limit) {
      const double k = limit / (link.radius_m + std::max(other.radius_m, sphere.radius_m));
      link.radius_m *= k;
      other.radius_m *= k;
      sphere.radius_m *= k;
    }
    p.links.push_back(link);
    p.others.push_back(other);
    p.spheres.push_back(sphere);
    p.f_links.push_back(std::make_unique<fcl::Capsuled>(link.radius_m, (link.b_m - link.a_m).norm()));
    p.f_others.push_back(std::make_unique<fcl::Capsuled>(other.radius_m, (other.b_m - other.a_m).norm()));
    p.f_spheres.push_back(std::make_unique<fcl::Sphered>(sphere.radius_m));
    p.tf_links.push_back(capsule_transform(link));
    p.tf_others.push_back(capsule_transform(other));
    p.tf_spheres.push_back(translation(sphere.center_m));
  }
  return p;
}

const Pairs& pairs() {
  static const Pairs p = make_pairs();
  return p;
}

void set_counters(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kPairs));
  // Seconds per query (shown with an SI prefix, e.g. "4.1ns").
  state.counters["per_query"] = benchmark::Counter(
      static_cast<double>(kPairs), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// --- capsule-sphere ---

void BM_CapsuleSphere_Ours(benchmark::State& state) {
  const Pairs& p = pairs();
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      benchmark::DoNotOptimize(apfstar::capsule_sphere_distance_m(p.links[i], p.spheres[i]));
    }
  }
  set_counters(state);
}

void BM_CapsuleSphere_OursWithPoints(benchmark::State& state) {
  const Pairs& p = pairs();
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      apfstar::SurfaceDistance d = apfstar::capsule_sphere_distance(p.links[i], p.spheres[i]);
      benchmark::DoNotOptimize(d);
    }
  }
  set_counters(state);
}

void BM_CapsuleSphere_FclDistance(benchmark::State& state) {
  const Pairs& p = pairs();
  const fcl::DistanceRequestd request;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      fcl::DistanceResultd result;
      benchmark::DoNotOptimize(
          fcl::distance(p.f_links[i].get(), p.tf_links[i], p.f_spheres[i].get(), p.tf_spheres[i], request, result));
    }
  }
  set_counters(state);
}

void BM_CapsuleSphere_FclKernel(benchmark::State& state) {
  const Pairs& p = pairs();
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      double d = 0.0;
      fcl::detail::sphereCapsuleDistance<double>(*p.f_spheres[i], p.tf_spheres[i], *p.f_links[i], p.tf_links[i], &d,
                                                 nullptr, nullptr);
      benchmark::DoNotOptimize(d);
    }
  }
  set_counters(state);
}

// --- capsule-capsule ---

void BM_CapsuleCapsule_Ours(benchmark::State& state) {
  const Pairs& p = pairs();
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      benchmark::DoNotOptimize(apfstar::capsule_capsule_distance_m(p.links[i], p.others[i]));
    }
  }
  set_counters(state);
}

void BM_CapsuleCapsule_OursWithPoints(benchmark::State& state) {
  const Pairs& p = pairs();
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      apfstar::SurfaceDistance d = apfstar::capsule_capsule_distance(p.links[i], p.others[i]);
      benchmark::DoNotOptimize(d);
    }
  }
  set_counters(state);
}

void BM_CapsuleCapsule_FclDistance(benchmark::State& state) {
  const Pairs& p = pairs();
  const fcl::DistanceRequestd request;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      fcl::DistanceResultd result;
      benchmark::DoNotOptimize(
          fcl::distance(p.f_links[i].get(), p.tf_links[i], p.f_others[i].get(), p.tf_others[i], request, result));
    }
  }
  set_counters(state);
}

void BM_CapsuleCapsule_FclKernel(benchmark::State& state) {
  const Pairs& p = pairs();
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      double d = 0.0;
      Vec3 w1;
      Vec3 w2;
      fcl::detail::capsuleCapsuleDistance<double>(*p.f_links[i], p.tf_links[i], *p.f_others[i], p.tf_others[i], &d, &w1,
                                                  &w2);
      benchmark::DoNotOptimize(d);
    }
  }
  set_counters(state);
}

BENCHMARK(BM_CapsuleSphere_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleSphere_OursWithPoints)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleSphere_FclKernel)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleSphere_FclDistance)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleCapsule_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleCapsule_OursWithPoints)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleCapsule_FclKernel)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleCapsule_FclDistance)->Unit(benchmark::kMicrosecond);

/// ns per query and FCL / ours ratios, after the console table.
void print_summary(const apfstar::bench::CpuTimeReporter& reporter) {
  std::printf("\nns per query (CPU time, %zu pairs), ratio = FCL / ours:\n", kPairs);
  for (const char* pair : {"CapsuleSphere", "CapsuleCapsule"}) {
    const std::string base = std::string("BM_") + pair + "_";
    const double ours = reporter.ns_per_query(base + "Ours", kPairs);
    if (!(ours > 0.0)) continue;
    std::printf(
        "  %-15s ours %6.2f ns | ours+points %6.2f ns | FCL kernel %6.2f ns (x%.1f) | "
        "fcl::distance %7.2f ns (x%.1f)\n",
        pair, ours, reporter.ns_per_query(base + "OursWithPoints", kPairs),
        reporter.ns_per_query(base + "FclKernel", kPairs), reporter.ns_per_query(base + "FclKernel", kPairs) / ours,
        reporter.ns_per_query(base + "FclDistance", kPairs),
        reporter.ns_per_query(base + "FclDistance", kPairs) / ours);
  }
}

}  // namespace

int main(int argc, char** argv) { return apfstar::bench::run_and_summarize(argc, argv, print_summary); }
