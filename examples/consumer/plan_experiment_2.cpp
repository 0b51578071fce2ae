// Plans a scenario file (the paper's Experiment II by default) with the hybrid planner through the
// pipeline `apfstar plan` runs (plan, certify, shorten, time) and prints the certified path: the
// library's public API, as a program of its own would use it.
#include <cstdio>
#include <exception>

#include "apfstar/apfstar.hpp"  // the umbrella: everything a planning program needs

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml\n", argv[0]);
    return 2;
  }
  try {
    const apfstar::Problem problem = apfstar::resolve_problem(apfstar::load_scenario(argv[1]));
    const apfstar::PipelineResult result = apfstar::run_pipeline(problem);
    const apfstar::PathMetrics& m = result.metrics;
    std::printf("planner %s: %s\n", result.planner.planner.c_str(), result.planner.message.c_str());
    std::printf("path length %.4f m (planner's %.4f m), %d waypoints, target error %.3g m\n", m.path_length_m,
                result.raw.path_length_m, m.waypoints, m.target_error_m);
    std::printf("certified collision-free: %s (min clearance %.4f m)\n", m.collision_free ? "yes" : "no",
                m.min_clearance_m);
    if (result.trajectory) std::printf("trajectory %.3f s\n", result.trajectory->trajectory.duration_s());
    return result.success() ? 0 : 1;
  } catch (const apfstar::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 3;
  }
}
