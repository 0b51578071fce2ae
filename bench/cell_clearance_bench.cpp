// A typical robot cell (issue #16's: a floor, a table, two fences, four cuboids, a cylinder and a
// closed 5,000-triangle mesh part), the three figures a cell must meet:
//   BM_CellClearance_Ours / _Fcl    one configuration's full clearance (FK, every link-obstacle
//                                   pair, every self pair), ours beside FCL 0.7 answering the same
//                                   distance queries (FCL: its default GJK for the shapes, a
//                                   BVHModel<OBBRSS> for the mesh; the floor, whose distance FCL
//                                   does not compute, as a 10 m x 10 m x 1 m box under z = 0);
//   BM_CellSegment10Deg             one certified straight segment of 10 degrees in every joint
//                                   (random signs) from a configuration at least 2 cm clear;
//   BM_PlanExperiment2 / _Cell      the paper's Experiment II as printed in scenarios/ and the same
//                                   with a floor and a table added (apf-astar, the default
//                                   settings of that scenario).
// Configurations are seeded and uniform in the joint limits. A summary with the ratios follows.
#include <benchmark/benchmark.h>
#include <fcl/fcl.h>

#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/registry/planners.hpp"
#include "bench_support.hpp"
#include "cpu_time_reporter.hpp"
#include "fcl_clearance.hpp"
#include "fcl_shapes.hpp"
#include "mesh_shapes.hpp"

namespace {

using namespace apfstar;

template <class Shape>
Shape& add(std::vector<Obstacle>& cell, const char* name) {
  Obstacle& o = cell.emplace_back();
  o.name = name;
  return o.shape.emplace<Shape>();
}

Cuboid& add_box(std::vector<Obstacle>& cell, const char* name, const Vec3& centre_m, const Vec3& size_m) {
  Cuboid& b = add<Cuboid>(cell, name);
  b.center_m = centre_m;
  b.half_size_m = 0.5 * size_m;
  b.rotation = Mat3::Identity();
  return b;
}

/// The floor and the table of the "cell" Experiment II: under the paper's two spheres (z = 0.4 m).
void add_floor_and_table(std::vector<Obstacle>& cell) {
  HalfSpace& floor = add<HalfSpace>(cell, "floor");
  floor.point_m = Vec3::Zero();
  floor.normal = Vec3::UnitZ();
  add_box(cell, "table top", {0.45, 0.0, 0.14}, {0.30, 0.90, 0.02});
}

std::vector<Obstacle> typical_cell() {
  std::vector<Obstacle> cell;
  add_floor_and_table(cell);
  add_box(cell, "fence back", {-0.55, 0.0, 0.6}, {0.02, 1.6, 1.2});
  add_box(cell, "fence side", {0.0, -0.70, 0.6}, {1.6, 0.02, 1.2});
  add_box(cell, "fixture 1", {0.42, 0.25, 0.20}, {0.10, 0.08, 0.10});
  add_box(cell, "fixture 2", {0.42, -0.25, 0.20}, {0.10, 0.08, 0.10});
  add_box(cell, "feeder", {-0.20, 0.45, 0.25}, {0.20, 0.20, 0.50}).rotation =
      Eigen::AngleAxisd(0.4, Vec3::UnitZ()).toRotationMatrix();
  add_box(cell, "controller", {-0.35, -0.45, 0.35}, {0.25, 0.25, 0.70});
  Cylinder& pillar = add<Cylinder>(cell, "pillar");
  pillar = {{0.30, 0.55, 0.0}, {0.30, 0.55, 1.2}, 0.06};
  // A closed 5,000-triangle torus standing on the table beside the fixtures: a fixture-sized part.
  static const auto part = std::make_shared<const MeshObstacle>(test::torus_mesh(0.08, 0.03, 50, 50, {0.5, 0, 0.2}));
  add<MeshShape>(cell, "part") = MeshShape{part, "torus"};
  return cell;
}

std::vector<Joints> seeded_configurations(const Robot& robot, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Joints> qs(n);
  for (Joints& q : qs) {
    for (int i = 0; i < kDof; ++i) {
      q[i] = robot.joints[i].min_rad + (robot.joints[i].max_rad - robot.joints[i].min_rad) * u(rng);
    }
  }
  return qs;
}

const CollisionModel& cell_model();

/// range(0) = 0: every configuration; 1: only the collision-free ones (no pair can end the
/// search early by a negative distance, so every pair is bounded or measured).
std::vector<Joints> clearance_configurations(bool free_only) {
  const CollisionModel& model = cell_model();
  std::vector<Joints> out;
  for (const Joints& q : seeded_configurations(model.robot(), 8192, 11)) {
    if (!free_only || model.clearance_m(q) > 0.0) out.push_back(q);
    if (out.size() == 256) break;
  }
  return out;
}

const CollisionModel& cell_model() {
  static const CollisionModel model(irb120(), typical_cell());
  return model;
}

void BM_CellClearance_Ours(benchmark::State& state) {
  const CollisionModel& model = cell_model();
  const std::vector<Joints> qs = clearance_configurations(state.range(0) != 0);
  LinkGeometry g;
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model.clearance_m(qs[k++ & 255], g));
}

/// FCL's objects for the cell; the floor as a thick box (FCL computes no half-space distance).
std::vector<fcl_shapes::FclObject> fcl_cell(const CollisionModel& model) {
  std::vector<fcl_shapes::FclObject> out;
  for (const Obstacle& o : model.obstacles()) {
    if (std::holds_alternative<HalfSpace>(o.shape)) {
      out.push_back({std::make_shared<fcl::Boxd>(10.0, 10.0, 1.0), fcl_shapes::translation({0, 0, -0.5})});
    } else {
      out.push_back(fcl_shapes::fcl_object(o.shape));
    }
  }
  return out;
}

void BM_CellClearance_Fcl(benchmark::State& state) {
  const CollisionModel& model = cell_model();
  const std::vector<Joints> qs = clearance_configurations(state.range(0) != 0);
  const bench::FclClearance fcl(model, fcl_cell(model));
  LinkGeometry g;
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(fcl.clearance_m(qs[k++ & 255], g));
}

void BM_CellSegment10Deg(benchmark::State& state) {
  const CollisionModel& model = cell_model();
  std::vector<std::pair<Joints, Joints>> segments;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> sign(0, 1);
  for (const Joints& q : seeded_configurations(model.robot(), 4096, 12)) {
    if (model.clearance_m(q) < 0.02) continue;
    Joints b = q;
    for (int i = 0; i < kDof; ++i) b[i] += (sign(rng) ? 1 : -1) * deg_to_rad(10);
    segments.push_back({q, b});
    if (segments.size() == 256) break;
  }
  std::size_t k = 0;
  int evaluations = 0, free = 0;
  for (auto _ : state) {
    const auto& [a, b] = segments[k++ % segments.size()];
    const SegmentCheck c = check_segment(model, a, b);
    evaluations += c.evaluations;
    free += c.collision_free ? 1 : 0;
    benchmark::DoNotOptimize(c.collision_free);
  }
  state.counters["evaluations"] = static_cast<double>(evaluations) / static_cast<double>(state.iterations());
  state.counters["free"] = static_cast<double>(free) / static_cast<double>(state.iterations());
}

void BM_PlanExperiment2(benchmark::State& state, bool with_cell) {
  Problem p = bench::paper_experiment2();
  if (with_cell) {
    std::vector<Obstacle> obstacles = p.model->obstacles();
    add_floor_and_table(obstacles);
    p.model = std::make_shared<const CollisionModel>(p.model->robot(), std::move(obstacles));
  }
  PlanResult r;
  for (auto _ : state) {
    r = plan(p);
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["reached"] = r.success() ? 1 : 0;
  state.counters["iterations"] = static_cast<double>(r.iterations);
}

BENCHMARK(BM_CellClearance_Ours)->Arg(0)->Arg(1);
BENCHMARK(BM_CellClearance_Fcl)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CellSegment10Deg);
BENCHMARK_CAPTURE(BM_PlanExperiment2, spheres, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PlanExperiment2, cell, true)->Unit(benchmark::kMicrosecond);

void print_summary(const bench::CpuTimeReporter& reporter) {
  const double segment = 1e6 * reporter.cpu_s("BM_CellSegment10Deg");
  const double e2 = 1e6 * reporter.cpu_s("BM_PlanExperiment2/spheres");
  const double e2_cell = 1e6 * reporter.cpu_s("BM_PlanExperiment2/cell");
  std::printf("\ntypical cell (%zu obstacles, a %zu-triangle mesh), CPU time:\n", cell_model().obstacles().size(),
              std::get<MeshShape>(cell_model().obstacles().back().shape).mesh->triangle_count());
  for (const char* set : {"0", "1"}) {
    const double ours = 1e6 * reporter.cpu_s(std::string("BM_CellClearance_Ours/") + set);
    const double fcl = 1e6 * reporter.cpu_s(std::string("BM_CellClearance_Fcl/") + set);
    if (!(ours > 0)) continue;
    std::printf("  full clearance, %-22s ours %6.2f us", *set == '0' ? "any configuration" : "collision-free ones",
                ours);
    if (fcl > 0) std::printf(" | FCL %8.1f us | FCL / ours x%.0f", fcl, fcl / ours);
    std::printf("\n");
  }
  if (segment > 0) std::printf("  certified 10-degree segment          %7.2f us\n", segment);
  if (e2 > 0 && e2_cell > 0) {
    std::printf("  plan Experiment II %8.1f us | with a floor and a table %8.1f us | ratio x%.2f\n", e2, e2_cell,
                e2_cell / e2);
  }
}

}  // namespace

int main(int argc, char** argv) { return bench::run_and_summarize(argc, argv, print_summary); }
