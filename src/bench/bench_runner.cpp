#include "apfstar/bench/bench_runner.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "apfstar/baselines/ompl_planner.hpp"
#include "apfstar/core/error.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/planning/path_verdict.hpp"
#include "apfstar/registry/planners.hpp"
#include "bench_text.hpp"

namespace apfstar {

using bench_text::fmt;

const std::vector<std::string>& default_bench_planners() {
  static const std::vector<std::string> names = {"apf", "apf-joint", "apf-astar", "astar", "rrt-connect"};
  return names;
}

std::vector<std::string> bench_planner_names() {
  std::vector<std::string> names = planner_names();
  for (const std::string& n : ompl_planner_names()) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  return names;
}

BenchRun bench_run(const Problem& p, const PipelineResult& r) {
  BenchRun run;
  run.planner = p.settings.name;
  run.status = r.planner.status;
  run.time_s = r.planner.planning_time_s;
  run.iterations = r.planner.iterations;
  run.waypoints = r.path.size();
  run.message = r.planner.message;
  if (!r.path.empty()) {
    run.target_error_m = (p.model->kinematics().flange_position(r.path.back()) - p.goal_position_m).norm();
  }
  if (r.planner.success()) {
    // The planner's claim, then what the pipeline made of it: both must hold.
    std::optional<std::string> why = certification_failure(p, r.planner.path);
    if (why) {
      why = "the planner's path: " + *why;
    } else if ((why = certification_failure(p, r.path))) {
      why = "the final path: " + *why;
    }
    if (why) {
      run.certification_failure = true;
      run.failure_reason = *why;
    } else {
      run.success = true;
      run.min_clearance_m = r.metrics.min_clearance_m;
      run.path_length_m = r.metrics.path_length_m;
      run.joint_path_length_rad = r.metrics.joint_path_length_rad;
      run.raw_path_length_m = r.raw.path_length_m;
      run.shortening_time_s = r.times.shortening_s;
      if (r.trajectory) run.trajectory_duration_s = r.trajectory->trajectory.duration_s();
    }
  }
  return run;
}

std::vector<std::string> bench_kinds(const std::vector<std::string>& scene_kinds) {
  // The generator's order first, then the others by name.
  std::vector<std::string> kinds;
  for (const SceneKind k : all_scene_kinds()) {
    if (std::find(scene_kinds.begin(), scene_kinds.end(), to_string(k)) != scene_kinds.end()) {
      kinds.push_back(to_string(k));
    }
  }
  std::vector<std::string> others;
  for (const std::string& k : scene_kinds) {
    if (std::find(kinds.begin(), kinds.end(), k) == kinds.end() &&
        std::find(others.begin(), others.end(), k) == others.end()) {
      others.push_back(k);
    }
  }
  std::sort(others.begin(), others.end());
  kinds.insert(kinds.end(), others.begin(), others.end());
  return kinds;
}

BenchReport run_bench(const std::vector<BenchScene>& scenes, const BenchOptions& options) {
  const std::vector<std::string> known = bench_planner_names();
  if (options.planners.empty()) throw InputError("--planners: give at least one planner");
  for (const std::string& p : options.planners) {
    if (std::find(known.begin(), known.end(), p) == known.end()) {
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      throw InputError("--planners: unknown planner '" + p + "' (known: " + list + ")");
    }
  }
  if (options.repeats < 1) throw InputError("--repeats: must be 1 or more, got " + std::to_string(options.repeats));
  if (options.time_limit_s && !(*options.time_limit_s > 0 && *options.time_limit_s <= 86400)) {
    throw InputError("--time-limit-s: must be in (0, 86400], got " + fmt("%g", *options.time_limit_s));
  }
  {
    PlannerSettings probe;
    for (const auto& [key, value] : options.settings) {
      if (key == "name") throw InputError("--set name=" + value + ": choose the planners with --planners");
      apply_planner_setting(probe, key, value, "--set " + key);
    }
  }

  BenchReport report;
  report.planners = options.planners;
  report.repeats = options.repeats;
  report.time_limit_s = options.time_limit_s;
  for (const BenchScene& s : scenes) {
    report.scene_names.push_back(s.name);
    report.scene_kinds.push_back(s.kind);
  }
  report.kinds = bench_kinds(report.scene_kinds);

  const auto t0 = std::chrono::steady_clock::now();
  const int total = static_cast<int>(scenes.size() * options.planners.size()) * options.repeats;
  int done = 0;
  for (std::size_t si = 0; si < scenes.size(); ++si) {
    const BenchScene& scene = scenes[si];
    for (const std::string& planner : options.planners) {
      Problem p = scene.problem;
      p.settings.name = planner;
      if (options.time_limit_s) p.settings.budget.time_limit_s = *options.time_limit_s;
      for (const auto& [key, value] : options.settings) apply_planner_setting(p.settings, key, value, "--set " + key);
      for (int rep = 0; rep < options.repeats; ++rep) {
        BenchRun run = bench_run(p, run_pipeline(p, options.pipeline));
        run.scene = static_cast<int>(si);
        run.repeat = rep;
        if (run.certification_failure) ++report.certification_failures;
        report.runs.push_back(std::move(run));
        ++done;
        if (options.progress) options.progress({done, total, &scene, &report.runs.back()});
      }
    }
  }
  report.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summarize_bench(report);
  return report;
}

std::string machine_description() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 1);
      model.erase(0, model.find_first_not_of(' '));
      break;
    }
  }
  const unsigned threads = std::thread::hardware_concurrency();
  return (model.empty() ? std::string("unknown CPU") : model) + ", " + std::to_string(threads) + " hardware threads";
}

}  // namespace apfstar
