// capsule_mesh_distance (geometry/triangle_mesh.hpp) against a closed 5,000-triangle torus
// (R 0.3 m, tube 0.1 m: a fixture-sized part), beside FCL 0.7's distance between the same capsule
// and the same triangles (fcl::BVHModel<OBBRSS>), in the same process.
//
// Query sets (kQueries each, precomputed, robot-scale links: 0.1 .. 0.6 m long, radii 3 .. 10 cm,
// in the 2 m cube about the part):
// - "Mixed": links anywhere in that cube (most are beyond the limit: the common planner case);
// - "Near": links whose surface is within 0.3 m of the part's but apart (every query does work);
// - "Inside": links that meet the solid (inside tests and depths).
// Ours runs with the planner's influence limit 0.3 m ("Limit") and with none ("Exact"); FCL has no
// limit and answers the exact distance (its default request), only on pairs that are apart (it
// reports no depth). A summary with ns per query and the FCL / ours ratios follows the table.
#include <benchmark/benchmark.h>
#include <fcl/fcl.h>

#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "apfstar/geometry/triangle_mesh.hpp"
#include "cpu_time_reporter.hpp"
#include "fcl_shapes.hpp"
#include "mesh_shapes.hpp"

namespace {

using apfstar::Capsule;
using apfstar::CellDistance;
using apfstar::MeshObstacle;
using apfstar::Vec3;

constexpr std::size_t kQueries = 1024;
constexpr double kLimit_m = 0.3;

struct Queries {
  std::vector<Capsule> links;
  std::vector<std::shared_ptr<fcl::CollisionObjectd>> f_links;
};

struct Scene {
  MeshObstacle mesh{apfstar::test::torus_mesh(0.3, 0.1, 50, 50)};
  std::shared_ptr<fcl::CollisionObjectd> f_mesh;
  Queries mixed, near, inside;
};

std::shared_ptr<fcl::CollisionObjectd> fcl_mesh(const apfstar::TriangleMesh& m) {
  return std::make_shared<fcl::CollisionObjectd>(apfstar::fcl_shapes::fcl_mesh(m), fcl::Transform3d::Identity());
}

template <class Keep>
Queries make_queries(std::mt19937_64& rng, const MeshObstacle& mesh, const Keep& keep) {
  std::uniform_real_distribution<double> pos(-1.0, 1.0);
  std::uniform_real_distribution<double> len(0.1, 0.6);
  std::uniform_real_distribution<double> rad(0.03, 0.1);
  std::normal_distribution<double> g(0.0, 1.0);
  Queries q;
  while (q.links.size() < kQueries) {
    const Vec3 a(pos(rng), pos(rng), pos(rng));
    const Capsule link{a, a + len(rng) * Vec3(g(rng), g(rng), g(rng)).normalized(), rad(rng)};
    if (!keep(apfstar::capsule_mesh_distance(link, mesh).distance_m)) continue;
    q.links.push_back(link);
    q.f_links.push_back(std::make_shared<fcl::CollisionObjectd>(
        std::make_shared<fcl::Capsuled>(link.radius_m, (link.b_m - link.a_m).norm()),
        apfstar::fcl_shapes::capsule_transform(link)));
  }
  return q;
}

const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    out.f_mesh = fcl_mesh(out.mesh.mesh());
    std::mt19937_64 rng(20261221);
    out.mixed = make_queries(rng, out.mesh, [](double d) { return d > 1e-3; });
    out.near = make_queries(rng, out.mesh, [](double d) { return d > 1e-3 && d < kLimit_m; });
    out.inside = make_queries(rng, out.mesh, [](double d) { return d < 0.0; });
    return out;
  }();
  return s;
}

void set_counters(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kQueries));
}

void run_ours(benchmark::State& state, const Queries& q, double limit_m) {
  const MeshObstacle& mesh = scene().mesh;
  for (auto _ : state) {
    for (const Capsule& c : q.links) {
      CellDistance d = apfstar::capsule_mesh_distance(c, mesh, limit_m);
      benchmark::DoNotOptimize(d);
    }
  }
  set_counters(state);
}

void run_fcl(benchmark::State& state, const Queries& q) {
  const fcl::DistanceRequestd request;
  for (auto _ : state) {
    for (const auto& link : q.f_links) {
      fcl::DistanceResultd result;
      benchmark::DoNotOptimize(fcl::distance(link.get(), scene().f_mesh.get(), request, result));
    }
  }
  set_counters(state);
}

void BM_Mixed_OursLimit(benchmark::State& state) { run_ours(state, scene().mixed, kLimit_m); }
void BM_Mixed_OursExact(benchmark::State& state) {
  run_ours(state, scene().mixed, std::numeric_limits<double>::infinity());
}
void BM_Mixed_Fcl(benchmark::State& state) { run_fcl(state, scene().mixed); }
void BM_Near_OursLimit(benchmark::State& state) { run_ours(state, scene().near, kLimit_m); }
void BM_Near_OursExact(benchmark::State& state) {
  run_ours(state, scene().near, std::numeric_limits<double>::infinity());
}
void BM_Near_Fcl(benchmark::State& state) { run_fcl(state, scene().near); }
void BM_Inside_OursLimit(benchmark::State& state) { run_ours(state, scene().inside, kLimit_m); }

BENCHMARK(BM_Mixed_OursLimit)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Mixed_OursExact)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Mixed_Fcl)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Near_OursLimit)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Near_OursExact)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Near_Fcl)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Inside_OursLimit)->Unit(benchmark::kMicrosecond);

void print_summary(const apfstar::bench::CpuTimeReporter& reporter) {
  std::printf("\nns per link-mesh query (CPU time, %zu queries, %zu triangles, closed torus), ratio = FCL / ours:\n",
              kQueries, scene().mesh.triangle_count());
  for (const char* set : {"Mixed", "Near"}) {
    const std::string base = std::string("BM_") + set + "_";
    const double limit = reporter.ns_per_query(base + "OursLimit", kQueries);
    const double exact = reporter.ns_per_query(base + "OursExact", kQueries);
    const double fcl = reporter.ns_per_query(base + "Fcl", kQueries);
    if (!(limit > 0.0 && exact > 0.0 && fcl > 0.0)) continue;
    std::printf(
        "  %-6s ours (limit %.1f m) %8.1f ns | ours (exact) %8.1f ns | FCL %9.1f ns | ratio x%.1f (limit), "
        "x%.1f (exact)\n",
        set, kLimit_m, limit, exact, fcl, fcl / limit, fcl / exact);
  }
  const double inside = reporter.ns_per_query("BM_Inside_OursLimit", kQueries);
  if (inside > 0.0) std::printf("  Inside ours (limit %.1f m) %8.1f ns (FCL: no depth)\n", kLimit_m, inside);
}

}  // namespace

int main(int argc, char** argv) { return apfstar::bench::run_and_summarize(argc, argv, print_summary); }
