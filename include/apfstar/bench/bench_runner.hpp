// The benchmark suite behind `apfstar bench`: planners side by side on the same scenes in one
// process, every counted success re-certified, per-kind statistics, the targets, and the
// bench.json / bench.csv / bench.md outputs (INTERFACE.md's bench.json shape, extended).
//
// Definitions (docs/benchmarks.md):
//   - A run is one plan of one scene by one planner through the pipeline (pipeline/pipeline.hpp),
//     exactly as `apfstar plan` runs it: the lengths and clearance are those of the final path.
//     It counts as a success only when the planner says kReached AND both the planner's path and
//     the final path pass re-certification (certification_failure, planning/path_verdict.hpp):
//     from the start, within the joint limits, every segment certified with the scene's
//     clearance_margin_m, ending within goal_tolerance_m of the goal position. A kReached that
//     fails is a failure, counted in certification_failures and reported loudly
//     (BenchRun::certification_failure, the CLI prints it on stderr).
//   - Per (kind, planner) row, over all runs (scenes x repeats): success_rate; median and 95th
//     percentile (linear interpolation) of planning_time_s; median target error (failures too:
//     where the planner stopped). Over successful runs only: median end-effector path length,
//     joint path length and minimum clearance (null when no run succeeded).
//   - time_ratio_to_rrt_connect: the row's median time over rrt-connect's in the same kind (null
//     when rrt-connect did not run or its median is 0).
//   - A scene is solved by a planner when more than half of its repeats succeeded; its time and
//     path length are the median over the successful repeats.
//   - Targets (when apf-astar and rrt-connect both ran), per kind and over all scenes:
//     (1) apf-astar solves >= 99% of the scenes rrt-connect solves; on the scenes both solve,
//     (2) apf-astar's median planning time is below rrt-connect's, and (3) its median
//     end-effector path length is at most rrt-connect's.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "apfstar/bench/bench_report.hpp"
#include "apfstar/bench/bench_scenes.hpp"
#include "apfstar/pipeline/pipeline.hpp"

namespace apfstar {

/// apf, apf-joint, apf-astar, astar, rrt-connect.
[[nodiscard]] const std::vector<std::string>& default_bench_planners();

/// Every name the bench accepts: planner_names() and the OMPL baselines.
[[nodiscard]] std::vector<std::string> bench_planner_names();

struct BenchProgress {
  int done = 0;
  int total = 0;
  const BenchScene* scene = nullptr;
  const BenchRun* run = nullptr;  ///< the run just finished
};

struct BenchOptions {
  std::vector<std::string> planners = default_bench_planners();
  int repeats = 1;
  std::optional<double> time_limit_s;  ///< overrides every scene's time_limit_s
  /// KEY=VALUE planner settings applied to every run after the scene's own (not `name`).
  std::vector<std::pair<std::string, std::string>> settings;
  std::function<void(const BenchProgress&)> progress;
  /// The pipeline each run goes through, as `apfstar plan` does (shortened, smoothed and timed);
  /// its `planner`, when set, replaces plan() by name (tests).
  PipelineOptions pipeline;
};

/// The record of one run: `result` is run_pipeline(problem) (scene and repeat are left to the
/// caller, the planner is problem.settings.name). A kReached is re-certified (both the planner's
/// path and the final path, certification_failure); a failed re-certification is a failure with
/// its reason. The one definition of a run, for run_bench and the Python module's bench_report.
[[nodiscard]] BenchRun bench_run(const Problem& problem, const PipelineResult& result);

/// The distinct kinds of `scene_kinds` in display order: the generator's kinds first (in
/// all_scene_kinds() order), then the others by name.
[[nodiscard]] std::vector<std::string> bench_kinds(const std::vector<std::string>& scene_kinds);

/// Runs every planner on every scene `repeats` times (scene by scene, the planners in turn, so
/// machine load affects them alike) and computes the rows and targets. Raises InputError for an
/// unknown planner or setting, repeats < 1 or a bad time limit.
[[nodiscard]] BenchReport run_bench(const std::vector<BenchScene>& scenes, const BenchOptions& options);

/// "AMD EPYC 7B13, 2 hardware threads" from /proc/cpuinfo (Linux), else the thread count alone:
/// the machine a bench report was measured on.
[[nodiscard]] std::string machine_description();

}  // namespace apfstar
