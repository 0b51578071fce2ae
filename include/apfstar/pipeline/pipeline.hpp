// The pipeline a user gets from `apfstar plan`: plan, certify, shorten and smooth, time. One
// function and one result, read by the CLI, `apfstar bench`, the viewer page and the exports,
// so that each of them sees the same path.
//
//   run_pipeline(problem)
//     1. plan:    the planner problem.settings.name names (registry/planners.hpp)
//     2. measure: the planner's path, certified segment by segment (measure_path)
//     3. shorten: shortcuts and smoothing (trajectory/shortening.hpp) when the goal was reached
//                 and PipelineOptions::shorten; the result is measured and certified again
//     4. time:    the trajectory along the final path (trajectory/time_parameterization.hpp)
//                 when the goal was reached and PipelineOptions::time
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "apfstar/planning/path_metrics.hpp"
#include "apfstar/planning/problem.hpp"
#include "apfstar/planning/result.hpp"
#include "apfstar/trajectory/time_parameterization.hpp"

namespace apfstar {

struct PipelineOptions {
  bool shorten = true;  ///< false: the planner's path as found (`plan --raw`)
  bool time = true;     ///< false: no trajectory (a bench run that only compares paths)
  /// The planner call; empty: plan() by name (registry/planners.hpp). Tests replace it.
  std::function<PlanResult(const Problem&)> planner;
};

/// What the shortening stage did (the report's `shortening` object).
struct ShorteningOutcome {
  bool applied = false;
  std::string reason;  ///< why not, when not applied
  std::int64_t shortcut_attempts = 0;
  std::uint64_t seed = 0;
  double smoothing_deviation_deg = 0.0;
  int random_shortcuts = 0;
  int greedy_shortcuts = 0;
  int smoothed_corners = 0;
  int kept_corners = 0;
  double clearance_kept_m = 0.0;
};

/// Each stage's wall time (s); 0 for a stage that did not run.
struct StageTimes {
  double planning_s = 0.0;    ///< the planner's own planning_time_s
  double measuring_s = 0.0;   ///< certifying and measuring the planner's path
  double shortening_s = 0.0;  ///< shortcuts, smoothing and the final path's re-certification
  double trajectory_s = 0.0;  ///< time parameterization
};

struct PipelineResult {
  PlanResult planner;        ///< status, message, iterations, local minima and the raw path
  PathMetrics raw;           ///< measure_path of planner.path
  std::vector<Joints> path;  ///< the final path: shortened and smoothed, else the planner's
  PathMetrics metrics;       ///< measure_path of `path`
  ShorteningOutcome shortening;
  /// The trajectory along `path` with the settings that made it and the limits it keeps; only
  /// for a successful plan with PipelineOptions::time.
  std::optional<TimedPath> trajectory;
  TimingSettings timing;
  JointLimits limits;
  StageTimes times;

  /// The planner reached the goal and both its path and the final path are certified.
  [[nodiscard]] bool success() const { return planner.success() && raw.collision_free && metrics.collision_free; }
};

/// The timing settings of problem.settings.trajectory, blends keeping `clearance_m`.
[[nodiscard]] TimingSettings timing_settings(const PlannerSettings& settings, double clearance_m);

/// Raises InputError (E-LIM-13) when the trajectory from start to goal would need more samples
/// than the cap even at its shortest, before any planning is done.
void check_trajectory_size(const Problem& problem);

/// Plans, measures, shortens and times (see the top of this file). Deterministic for a seed
/// (a time budget aside). The final path is never one that failed certification: when the
/// shortened path would fail its re-check, the planner's path is kept and the reason given.
[[nodiscard]] PipelineResult run_pipeline(const Problem& problem, const PipelineOptions& options = {});

}  // namespace apfstar
