// Our capsule-cuboid, capsule-cylinder and capsule-half-space distances (cell_distance.hpp)
// beside FCL 0.7's answers to the same queries, in the same process.
//
// Each iteration runs all kPairs queries (precomputed, robot-scale: links 0.1 .. 1 m long with
// radii 3 .. 15 cm in a 2 m workspace; boxes and cylinders 5 cm .. 0.5 m). "Ours" returns the
// distance with its witness points and normal; "OursIntersecting" the same kernel on pairs that
// overlap (the deepest-point branch). FCL: fcl::distance with its default solver (libccd's GJK,
// distance_tolerance 1e-6, the default) on the separated pairs; for the half-space, whose
// distance FCL does not compute (GJK on an unbounded shape), fcl::collide with contacts, which
// is closed form there. FCL's shapes and transforms are built once, outside the timing. A
// summary with the ratios is printed after the table.
#include <benchmark/benchmark.h>
#include <fcl/fcl.h>

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "apfstar/geometry/cell_distance.hpp"
#include "cpu_time_reporter.hpp"
#include "fcl_shapes.hpp"

namespace {

using apfstar::Capsule;
using apfstar::CellDistance;
using apfstar::Cuboid;
using apfstar::Cylinder;
using apfstar::HalfSpace;
using apfstar::Mat3;
using apfstar::Vec3;
using apfstar::fcl_shapes::capsule_transform;

constexpr std::size_t kPairs = 1024;

template <class Shape>
struct Pairs {
  std::vector<Capsule> links;
  std::vector<Shape> shapes;
  std::vector<std::shared_ptr<fcl::CollisionObjectd>> f_links, f_shapes;
};

struct Scene {
  Pairs<Cuboid> cuboids, cuboids_in;
  Pairs<Cylinder> cylinders, cylinders_in;
  Pairs<HalfSpace> half_spaces;
};

std::shared_ptr<fcl::CollisionObjectd> fcl_object(const Capsule& c) {
  return std::make_shared<fcl::CollisionObjectd>(std::make_shared<fcl::Capsuled>(c.radius_m, (c.b_m - c.a_m).norm()),
                                                 capsule_transform(c));
}
std::shared_ptr<fcl::CollisionObjectd> fcl_object(const Cuboid& b) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = b.rotation;
  tf.translation() = b.center_m;
  return std::make_shared<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(2.0 * b.half_size_m), tf);
}
std::shared_ptr<fcl::CollisionObjectd> fcl_object(const Cylinder& c) {
  return std::make_shared<fcl::CollisionObjectd>(
      std::make_shared<fcl::Cylinderd>(c.radius_m, (c.to_m - c.from_m).norm()),
      capsule_transform({c.from_m, c.to_m, 0.0}));
}
std::shared_ptr<fcl::CollisionObjectd> fcl_object(const HalfSpace& h) {
  return std::make_shared<fcl::CollisionObjectd>(std::make_shared<fcl::Halfspaced>(h.normal, h.normal.dot(h.point_m)),
                                                 fcl::Transform3d::Identity());
}

template <class Shape, class Make, class Kernel>
Pairs<Shape> make_pairs(std::mt19937_64& rng, const Make& make_shape, const Kernel& kernel, bool intersecting) {
  std::uniform_real_distribution<double> pos(-1.0, 1.0);
  std::uniform_real_distribution<double> len(0.1, 1.0);
  std::uniform_real_distribution<double> rad(0.03, 0.15);
  std::normal_distribution<double> g(0.0, 1.0);
  Pairs<Shape> p;
  while (p.links.size() < kPairs) {
    const Vec3 a(pos(rng), pos(rng), pos(rng));
    const Capsule link{a, a + len(rng) * Vec3(g(rng), g(rng), g(rng)).normalized(), rad(rng)};
    const Shape shape = make_shape();
    if ((kernel(link, shape).distance_m > 1e-3) == intersecting) continue;
    if (intersecting && kernel(link, shape).distance_m > 0.0) continue;
    p.links.push_back(link);
    p.shapes.push_back(shape);
    p.f_links.push_back(fcl_object(link));
    p.f_shapes.push_back(fcl_object(shape));
  }
  return p;
}

Scene make_scene() {
  std::mt19937_64 rng(20240703);
  std::uniform_real_distribution<double> pos(-1.0, 1.0);
  std::uniform_real_distribution<double> size(0.05, 0.5);
  std::normal_distribution<double> g(0.0, 1.0);
  const auto rotation = [&] {
    return Mat3(Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix());
  };
  const auto cuboid = [&] {
    return Cuboid{Vec3(pos(rng), pos(rng), pos(rng)), Vec3(size(rng), size(rng), size(rng)), rotation()};
  };
  const auto cylinder = [&] {
    const Vec3 c(pos(rng), pos(rng), pos(rng));
    const Vec3 half = size(rng) * Vec3(g(rng), g(rng), g(rng)).normalized();
    return Cylinder{c - half, c + half, 0.5 * size(rng)};
  };
  const auto half_space = [&] {
    return HalfSpace{Vec3(pos(rng), pos(rng), pos(rng)), Vec3(g(rng), g(rng), g(rng)).normalized()};
  };
  const auto box_kernel = [](const Capsule& c, const Cuboid& b) { return apfstar::capsule_cuboid_distance(c, b); };
  const auto cyl_kernel = [](const Capsule& c, const Cylinder& y) { return apfstar::capsule_cylinder_distance(c, y); };
  const auto hs_kernel = [](const Capsule& c, const HalfSpace& h) {
    return apfstar::capsule_half_space_distance(c, h);
  };
  Scene s;
  s.cuboids = make_pairs<Cuboid>(rng, cuboid, box_kernel, false);
  s.cuboids_in = make_pairs<Cuboid>(rng, cuboid, box_kernel, true);
  s.cylinders = make_pairs<Cylinder>(rng, cylinder, cyl_kernel, false);
  s.cylinders_in = make_pairs<Cylinder>(rng, cylinder, cyl_kernel, true);
  s.half_spaces = make_pairs<HalfSpace>(rng, half_space, hs_kernel, false);
  return s;
}

const Scene& scene() {
  static const Scene s = make_scene();
  return s;
}

void set_counters(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kPairs));
  state.counters["per_query"] = benchmark::Counter(
      static_cast<double>(kPairs), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class Shape, class Kernel>
void run_ours(benchmark::State& state, const Pairs<Shape>& p, const Kernel& kernel) {
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      CellDistance d = kernel(p.links[i], p.shapes[i]);
      benchmark::DoNotOptimize(d);
    }
  }
  set_counters(state);
}

template <class Shape>
void run_fcl_distance(benchmark::State& state, const Pairs<Shape>& p) {
  const fcl::DistanceRequestd request;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      fcl::DistanceResultd result;
      benchmark::DoNotOptimize(fcl::distance(p.f_links[i].get(), p.f_shapes[i].get(), request, result));
    }
  }
  set_counters(state);
}

template <class Shape>
void run_fcl_collide(benchmark::State& state, const Pairs<Shape>& p) {
  fcl::CollisionRequestd request;
  request.enable_contact = true;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      fcl::CollisionResultd result;
      benchmark::DoNotOptimize(fcl::collide(p.f_links[i].get(), p.f_shapes[i].get(), request, result));
    }
  }
  set_counters(state);
}

void BM_CapsuleCuboid_Ours(benchmark::State& state) {
  run_ours(state, scene().cuboids,
           [](const Capsule& c, const Cuboid& b) { return apfstar::capsule_cuboid_distance(c, b); });
}
void BM_CapsuleCuboid_OursIntersecting(benchmark::State& state) {
  run_ours(state, scene().cuboids_in,
           [](const Capsule& c, const Cuboid& b) { return apfstar::capsule_cuboid_distance(c, b); });
}
void BM_CapsuleCuboid_Fcl(benchmark::State& state) { run_fcl_distance(state, scene().cuboids); }
void BM_CapsuleCylinder_Ours(benchmark::State& state) {
  run_ours(state, scene().cylinders,
           [](const Capsule& c, const Cylinder& y) { return apfstar::capsule_cylinder_distance(c, y); });
}
void BM_CapsuleCylinder_OursIntersecting(benchmark::State& state) {
  run_ours(state, scene().cylinders_in,
           [](const Capsule& c, const Cylinder& y) { return apfstar::capsule_cylinder_distance(c, y); });
}
void BM_CapsuleCylinder_Fcl(benchmark::State& state) { run_fcl_distance(state, scene().cylinders); }
void BM_CapsuleHalfSpace_Ours(benchmark::State& state) {
  run_ours(state, scene().half_spaces,
           [](const Capsule& c, const HalfSpace& h) { return apfstar::capsule_half_space_distance(c, h); });
}
void BM_CapsuleHalfSpace_Fcl(benchmark::State& state) { run_fcl_collide(state, scene().half_spaces); }

BENCHMARK(BM_CapsuleCuboid_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleCuboid_OursIntersecting)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleCuboid_Fcl)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleCylinder_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleCylinder_OursIntersecting)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleCylinder_Fcl)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleHalfSpace_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CapsuleHalfSpace_Fcl)->Unit(benchmark::kMicrosecond);

/// ns per query and FCL / ours ratios, after the console table.
void print_summary(const apfstar::bench::CpuTimeReporter& reporter) {
  std::printf("\nns per query (CPU time, %zu pairs), ratio = FCL / ours (separated pairs):\n", kPairs);
  for (const char* pair : {"CapsuleCuboid", "CapsuleCylinder", "CapsuleHalfSpace"}) {
    const std::string base = std::string("BM_") + pair + "_";
    const double ours = reporter.ns_per_query(base + "Ours", kPairs);
    if (!(ours > 0.0)) continue;
    const double inter = reporter.ns_per_query(base + "OursIntersecting", kPairs);
    char inter_text[32] = "     -";  // (no intersecting set for the half-space)
    if (inter > 0.0) std::snprintf(inter_text, sizeof inter_text, "%6.2f", inter);
    std::printf("  %-17s ours %6.2f ns | intersecting %s ns | FCL %8.2f ns (%s) | ratio x%.1f\n", pair, ours,
                inter_text, reporter.ns_per_query(base + "Fcl", kPairs),
                std::string(pair) == "CapsuleHalfSpace" ? "collide" : "distance",
                reporter.ns_per_query(base + "Fcl", kPairs) / ours);
  }
}

}  // namespace

int main(int argc, char** argv) { return apfstar::bench::run_and_summarize(argc, argv, print_summary); }
