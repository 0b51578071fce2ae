// Plans a scenario file (the paper's Experiment II by default) with the hybrid planner and
// certifies the path: the library's public API, as a program of its own would use it.
#include <cstdio>
#include <exception>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/core/error.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/planning/path_metrics.hpp"
#include "apfstar/registry/planners.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml\n", argv[0]);
    return 2;
  }
  try {
    const apfstar::Problem problem = apfstar::resolve_problem(apfstar::load_scenario(argv[1]));
    const apfstar::PlanResult result = apfstar::plan(problem);
    const apfstar::PathMetrics m = apfstar::measure_path(*problem.model, result.path, problem.goal_position_m);
    std::printf("planner %s: %s\n", result.planner.c_str(), result.message.c_str());
    std::printf("path length %.4f m, %d waypoints, target error %.3g m\n", m.path_length_m, m.waypoints,
                m.target_error_m);
    std::printf("certified collision-free: %s (min clearance %.4f m)\n", m.collision_free ? "yes" : "no",
                m.min_clearance_m);
    return result.success() && m.collision_free ? 0 : 1;
  } catch (const apfstar::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 3;
  }
}
