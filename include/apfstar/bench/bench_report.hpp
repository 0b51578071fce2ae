// What `apfstar bench` measured: the runs, the statistics per (kind, planner), the targets
// (definitions at the top of bench_runner.hpp and in docs/benchmarks.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "apfstar/planning/result.hpp"

namespace apfstar {

struct BenchRun {
  int scene = 0;  ///< index into the scenes
  std::string planner;
  int repeat = 0;
  PlanStatus status = PlanStatus::kNoPath;
  bool success = false;                ///< kReached and re-certified
  bool certification_failure = false;  ///< kReached but re-certification failed
  std::string failure_reason;          ///< why re-certification failed
  double time_s = 0.0;                 ///< the planner's planning_time_s
  double shortening_time_s = 0.0;      ///< the pipeline's shortening stage (successes)
  /// The final path's measurements (successes): what `apfstar plan` reports for this run.
  double path_length_m = 0.0;  ///< end effector, Cartesian
  double joint_path_length_rad = 0.0;
  double min_clearance_m = 0.0;        ///< certified path's smallest clearance
  double raw_path_length_m = 0.0;      ///< the planner's own path, before shortening
  double trajectory_duration_s = 0.0;  ///< of the timed final path (0 when not timed)
  double target_error_m = 0.0;         ///< |X(final) - X_t| (every run)
  std::int64_t iterations = 0;
  std::size_t waypoints = 0;
  std::string message;
};

struct BenchRow {
  std::string kind;
  std::string planner;
  int scenes = 0;
  int runs = 0;
  int successes = 0;
  double success_rate = 0.0;
  double median_time_s = 0.0;
  double p95_time_s = 0.0;
  std::optional<double> median_path_length_m;
  std::optional<double> median_joint_path_length_rad;
  std::optional<double> median_min_clearance_m;
  double median_target_error_m = 0.0;
  std::optional<double> time_ratio_to_rrt_connect;
  int certification_failures = 0;
};

struct BenchTarget {
  std::string kind;    ///< a scene kind, or "all"
  std::string target;  ///< "success", "time" or "path_length"
  bool met = false;
  bool evaluated = true;  ///< false when there was nothing to compare (met is then true)
  std::string detail;     ///< the numbers, in words
};

struct BenchReport {
  std::string source;   ///< where the scenes came from, in words
  std::string machine;  ///< the machine, in words (filled by the caller)
  std::vector<std::string> scene_names;
  std::vector<std::string> scene_kinds;
  std::vector<std::string> kinds;     ///< distinct kinds in display order
  std::vector<std::string> planners;  ///< in the order asked
  int repeats = 1;
  std::optional<double> time_limit_s;
  double wall_time_s = 0.0;
  std::vector<BenchRun> runs;
  std::vector<BenchRow> rows;     ///< one per (kind, planner)
  std::vector<BenchRow> overall;  ///< one per planner, kind "all"
  std::vector<BenchTarget> targets;
  int certification_failures = 0;

  [[nodiscard]] bool targets_met() const;
};

/// Fills report.rows, report.overall (with their time ratios) and report.targets from report.runs.
void summarize_bench(BenchReport& report);

/// The median and the p-quantile (linear interpolation between order statistics) of `values`;
/// 0 for an empty list.
[[nodiscard]] double median_of(std::vector<double> values);
[[nodiscard]] double quantile_of(std::vector<double> values, double p);

}  // namespace apfstar
