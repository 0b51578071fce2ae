#include "apfstar/bench/bench_runner.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "apfstar/baselines/ompl_planner.hpp"
#include "apfstar/collision/motion_check.hpp"
#include "apfstar/core/error.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/planning/path_metrics.hpp"
#include "apfstar/planning/planner.hpp"
#include "apfstar/registry/planners.hpp"

namespace apfstar {
namespace {

constexpr const char* kReference = "rrt-connect";
constexpr const char* kOurs = "apf-astar";
constexpr double kSuccessTarget = 0.99;

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

/// Shortest text that reads back exactly (CSV).
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string percent(double fraction) { return fmt("%.1f%%", 100.0 * fraction); }

/// Why a kReached result is not a success here; fills `check` with the path check when it ran.
std::optional<std::string> certify(const Problem& p, const PlanResult& r, PathCheck& check) {
  const CollisionModel& model = *p.model;
  if (r.path.empty()) return "the path is empty";
  if ((r.path.front() - p.start).cwiseAbs().maxCoeff() > 1e-12) {
    return "the path does not begin at the start configuration";
  }
  for (std::size_t k = 0; k < r.path.size(); ++k) {
    const int j = model.robot().first_joint_outside_limits(r.path[k], 1e-9);
    if (j >= 0) return "waypoint " + std::to_string(k) + " has joint " + std::to_string(j + 1) + " outside its limits";
  }
  MotionCheckSettings s;
  s.margin_m = p.settings.clearance_margin_m;
  check = check_path(model, r.path, s);
  if (!check.collision_free) {
    const SegmentCheck& f = check.first_failure;
    return "segment " + std::to_string(check.first_colliding_segment) + " is not certified collision-free (" +
           (f.budget_exhausted ? std::string("the check's budget ran out") : model.describe(f.stop_pair)) +
           " at t = " + fmt("%.4g", f.stop_t) + ")";
  }
  const double error = (model.kinematics().flange_position(r.path.back()) - p.goal_position_m).norm();
  if (error > p.settings.goal_tolerance_m * (1.0 + 1e-9) + 1e-12) {
    return "the path ends " + fmt("%.3g", error) + " m from the goal position (tolerance " +
           fmt("%.3g", p.settings.goal_tolerance_m) + " m)";
  }
  return std::nullopt;
}

/// Per (scene, planner): solved (majority of repeats), median time and length of the successes.
struct SceneOutcome {
  int runs = 0;
  int successes = 0;
  std::vector<double> times, lengths;
  [[nodiscard]] bool solved() const { return 2 * successes > runs; }
};

std::optional<double> optional_median(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  return median_of(v);
}

BenchRow make_row(const std::string& kind, const std::string& planner, int scenes,
                  const std::vector<const BenchRun*>& runs) {
  BenchRow row;
  row.kind = kind;
  row.planner = planner;
  row.scenes = scenes;
  row.runs = static_cast<int>(runs.size());
  std::vector<double> times, errors, lengths, joint_lengths, clearances;
  for (const BenchRun* r : runs) {
    times.push_back(r->time_s);
    errors.push_back(r->target_error_m);
    if (r->certification_failure) ++row.certification_failures;
    if (!r->success) continue;
    ++row.successes;
    lengths.push_back(r->path_length_m);
    joint_lengths.push_back(r->joint_path_length_rad);
    clearances.push_back(r->min_clearance_m);
  }
  row.success_rate = row.runs > 0 ? static_cast<double>(row.successes) / row.runs : 0.0;
  row.median_time_s = median_of(times);
  row.p95_time_s = quantile_of(times, 0.95);
  row.median_target_error_m = median_of(errors);
  row.median_path_length_m = optional_median(lengths);
  row.median_joint_path_length_rad = optional_median(joint_lengths);
  row.median_min_clearance_m = optional_median(clearances);
  return row;
}

void add_ratios(std::vector<BenchRow>& rows) {
  for (BenchRow& row : rows) {
    for (const BenchRow& ref : rows) {
      if (ref.kind == row.kind && ref.planner == kReference && ref.median_time_s > 0) {
        row.time_ratio_to_rrt_connect = row.median_time_s / ref.median_time_s;
      }
    }
  }
}

void add_targets(BenchReport& report) {
  const auto has = [&](const char* p) {
    return std::find(report.planners.begin(), report.planners.end(), p) != report.planners.end();
  };
  if (!has(kOurs) || !has(kReference)) return;
  // outcome[planner][scene]
  std::map<std::string, std::vector<SceneOutcome>> outcome;
  for (const char* p : {kOurs, kReference}) outcome[p].resize(report.scene_names.size());
  for (const BenchRun& r : report.runs) {
    auto it = outcome.find(r.planner);
    if (it == outcome.end()) continue;
    SceneOutcome& o = it->second[static_cast<std::size_t>(r.scene)];
    ++o.runs;
    if (r.success) {
      ++o.successes;
      o.times.push_back(r.time_s);
      o.lengths.push_back(r.path_length_m);
    }
  }
  std::vector<std::string> groups = report.kinds;
  groups.push_back("all");
  for (const std::string& kind : groups) {
    int reference_solved = 0, both = 0, ours_only = 0;
    std::vector<double> our_times, ref_times, our_lengths, ref_lengths;
    for (std::size_t s = 0; s < report.scene_names.size(); ++s) {
      if (kind != "all" && report.scene_kinds[s] != kind) continue;
      const SceneOutcome& a = outcome[kOurs][s];
      const SceneOutcome& b = outcome[kReference][s];
      if (b.solved()) ++reference_solved;
      if (a.solved() && !b.solved()) ++ours_only;
      if (a.solved() && b.solved()) {
        ++both;
        our_times.push_back(median_of(a.times));
        ref_times.push_back(median_of(b.times));
        our_lengths.push_back(median_of(a.lengths));
        ref_lengths.push_back(median_of(b.lengths));
      }
    }
    BenchTarget success;
    success.kind = kind;
    success.target = "success";
    if (reference_solved == 0) {
      success.met = true;
      success.evaluated = false;
      success.detail = "rrt-connect solved no scene here; nothing to compare";
    } else {
      const double f = static_cast<double>(both) / reference_solved;
      success.met = f >= kSuccessTarget;
      success.detail = "apf-astar solved " + std::to_string(both) + " of the " + std::to_string(reference_solved) +
                       " scenes rrt-connect solved (" + percent(f) + ", target >= 99%)" +
                       (ours_only > 0 ? "; and " + std::to_string(ours_only) + " that rrt-connect did not" : "");
    }
    report.targets.push_back(success);

    BenchTarget time, length;
    time.kind = length.kind = kind;
    time.target = "time";
    length.target = "path_length";
    if (both == 0) {
      time.met = length.met = true;
      time.evaluated = length.evaluated = false;
      time.detail = length.detail = "no scene solved by both; nothing to compare";
    } else {
      const std::string on = "on the " + std::to_string(both) + " scenes both solved: ";
      const double ta = median_of(our_times), tb = median_of(ref_times);
      time.met = ta < tb;
      time.detail = on + "apf-astar median " + fmt("%.3g", ta) + " s, rrt-connect " + fmt("%.3g", tb) + " s" +
                    (tb > 0 ? " (ratio " + fmt("%.3g", ta / tb) + ")" : "");
      const double la = median_of(our_lengths), lb = median_of(ref_lengths);
      length.met = la <= lb;
      length.detail = on + "apf-astar median " + fmt("%.3f", la) + " m, rrt-connect " + fmt("%.3f", lb) + " m";
    }
    report.targets.push_back(time);
    report.targets.push_back(length);
  }
}

const char* target_title(const std::string& target) {
  if (target == "success") return "apf-astar solves >= 99% of the scenes rrt-connect solves";
  if (target == "time") return "apf-astar's median planning time < rrt-connect's";
  return "apf-astar's median end-effector path <= rrt-connect's (simplified)";
}

nlohmann::ordered_json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json row_json(const BenchRow& r) {
  nlohmann::ordered_json j;
  j["kind"] = r.kind;
  j["planner"] = r.planner;
  j["scenes"] = r.scenes;
  j["runs"] = r.runs;
  j["successes"] = r.successes;
  j["success_rate"] = r.success_rate;
  j["median_time_s"] = r.median_time_s;
  j["p95_time_s"] = r.p95_time_s;
  j["median_path_length_m"] = optional_json(r.median_path_length_m);
  j["median_joint_path_length_rad"] = optional_json(r.median_joint_path_length_rad);
  j["median_min_clearance_m"] = optional_json(r.median_min_clearance_m);
  j["median_target_error_m"] = r.median_target_error_m;
  j["time_ratio_to_rrt_connect"] = optional_json(r.time_ratio_to_rrt_connect);
  j["certification_failures"] = r.certification_failures;
  return j;
}

std::string cell(const std::optional<double>& v, const char* format) { return v ? fmt(format, *v) : "-"; }
std::string csv_cell(const std::optional<double>& v) { return v ? exact(*v) : ""; }

void table(std::string& md, const std::vector<BenchRow>& rows, bool with_kind) {
  md += with_kind ? "| kind | planner " : "| planner ";
  md += "| success | median time (s) | p95 time (s) | time / rrt-connect | median path (m) | "
        "median joint path (rad) | median min clearance (m) | median target error (m) |\n";
  md += with_kind ? "|---|---" : "|---";
  md += "|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const BenchRow& r : rows) {
    md += "| ";
    if (with_kind) md += r.kind + " | ";
    md += r.planner + " | " + percent(r.success_rate) + " (" + std::to_string(r.successes) + "/" +
          std::to_string(r.runs) + ") | " + fmt("%.3g", r.median_time_s) + " | " + fmt("%.3g", r.p95_time_s) + " | " +
          cell(r.time_ratio_to_rrt_connect, "%.3g") + " | " + cell(r.median_path_length_m, "%.3f") + " | " +
          cell(r.median_joint_path_length_rad, "%.3f") + " | " + cell(r.median_min_clearance_m, "%.4f") + " | " +
          fmt("%.2e", r.median_target_error_m) + " |\n";
  }
}

}  // namespace

bool BenchReport::targets_met() const {
  return std::all_of(targets.begin(), targets.end(), [](const BenchTarget& t) { return t.met; });
}

double median_of(std::vector<double> values) { return quantile_of(std::move(values), 0.5); }

double quantile_of(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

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

std::vector<BenchScene> load_bench_scenes(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError("SCENARIO_DIR: '" + dir + "' is not a folder");
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".yaml" || ext == ".yml" || ext == ".json")) files.push_back(e.path());
  }
  if (ec) throw InputError("SCENARIO_DIR: cannot read '" + dir + "': " + ec.message());
  if (files.empty()) throw InputError("SCENARIO_DIR: '" + dir + "' holds no scenario file (*.yaml, *.yml, *.json)");
  std::sort(files.begin(), files.end());
  std::vector<BenchScene> scenes;
  for (const fs::path& f : files) {
    const Scenario s = load_scenario(f.string());
    scenes.push_back({f.filename().string(), s.kind.empty() ? "unlabelled" : s.kind, resolve_problem(s)});
  }
  return scenes;
}

std::vector<BenchScene> generated_bench_scenes(int count, std::uint64_t seed, const std::vector<SceneKind>& kinds) {
  std::vector<BenchScene> scenes;
  for (const GeneratedScene& g : generate_scenes(kinds, count, seed)) {
    const Scenario s = parse_scenario_text(scene_yaml(g), g.name + ".yaml");
    scenes.push_back({g.name, s.kind, resolve_problem(s)});
  }
  return scenes;
}

std::optional<std::string> certification_problem(const Problem& problem, const PlanResult& result) {
  PathCheck check;
  return certify(problem, result, check);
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
  // Kinds: the generator's order first, then the others by name.
  for (const SceneKind k : all_scene_kinds()) {
    if (std::find(report.scene_kinds.begin(), report.scene_kinds.end(), to_string(k)) != report.scene_kinds.end()) {
      report.kinds.push_back(to_string(k));
    }
  }
  std::vector<std::string> others;
  for (const std::string& k : report.scene_kinds) {
    if (std::find(report.kinds.begin(), report.kinds.end(), k) == report.kinds.end() &&
        std::find(others.begin(), others.end(), k) == others.end()) {
      others.push_back(k);
    }
  }
  std::sort(others.begin(), others.end());
  report.kinds.insert(report.kinds.end(), others.begin(), others.end());

  const auto t0 = std::chrono::steady_clock::now();
  const int total = static_cast<int>(scenes.size() * options.planners.size()) * options.repeats;
  int done = 0;
  for (std::size_t si = 0; si < scenes.size(); ++si) {
    const BenchScene& scene = scenes[si];
    for (const std::string& planner : options.planners) {
      Problem p = scene.problem;
      p.settings.name = planner;
      if (options.time_limit_s) p.settings.time_limit_s = *options.time_limit_s;
      for (const auto& [key, value] : options.settings) apply_planner_setting(p.settings, key, value, "--set " + key);
      for (int rep = 0; rep < options.repeats; ++rep) {
        const PlanResult r = options.plan ? options.plan(p) : plan(p);
        BenchRun run;
        run.scene = static_cast<int>(si);
        run.planner = planner;
        run.repeat = rep;
        run.status = r.status;
        run.time_s = r.planning_time_s;
        run.iterations = r.iterations;
        run.waypoints = r.path.size();
        run.message = r.message;
        if (!r.path.empty()) {
          run.target_error_m = (p.model->kinematics().flange_position(r.path.back()) - p.goal_position_m).norm();
        }
        if (r.success()) {
          PathCheck check;
          if (const auto why = certify(p, r, check)) {
            run.certification_failure = true;
            run.failure_reason = *why;
            ++report.certification_failures;
          } else {
            run.success = true;
            run.min_clearance_m = check.min_clearance_m;
            run.path_length_m = flange_path_length_m(p.model->kinematics(), r.path);
            for (std::size_t k = 0; k + 1 < r.path.size(); ++k) {
              run.joint_path_length_rad += (r.path[k + 1] - r.path[k]).norm();
            }
          }
        }
        report.runs.push_back(std::move(run));
        ++done;
        if (options.progress) options.progress({done, total, &scene, &report.runs.back()});
      }
    }
  }
  report.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  for (const std::string& kind : report.kinds) {
    const int n = static_cast<int>(std::count(report.scene_kinds.begin(), report.scene_kinds.end(), kind));
    for (const std::string& planner : report.planners) {
      std::vector<const BenchRun*> runs;
      for (const BenchRun& r : report.runs) {
        if (r.planner == planner && report.scene_kinds[static_cast<std::size_t>(r.scene)] == kind) runs.push_back(&r);
      }
      report.rows.push_back(make_row(kind, planner, n, runs));
    }
  }
  for (const std::string& planner : report.planners) {
    std::vector<const BenchRun*> runs;
    for (const BenchRun& r : report.runs) {
      if (r.planner == planner) runs.push_back(&r);
    }
    report.overall.push_back(make_row("all", planner, static_cast<int>(scenes.size()), runs));
  }
  add_ratios(report.rows);
  add_ratios(report.overall);
  add_targets(report);
  return report;
}

nlohmann::ordered_json bench_json(const BenchReport& report) {
  nlohmann::ordered_json j;
  j["source"] = report.source;
  j["machine"] = report.machine;
  j["scenes"] = report.scene_names.size();
  j["kinds"] = report.kinds;
  j["planners"] = report.planners;
  j["repeats"] = report.repeats;
  j["time_limit_s"] = optional_json(report.time_limit_s);
  j["wall_time_s"] = report.wall_time_s;
  j["rows"] = nlohmann::ordered_json::array();
  for (const BenchRow& r : report.rows) j["rows"].push_back(row_json(r));
  j["overall"] = nlohmann::ordered_json::array();
  for (const BenchRow& r : report.overall) j["overall"].push_back(row_json(r));
  j["targets"] = nlohmann::ordered_json::array();
  for (const BenchTarget& t : report.targets) {
    j["targets"].push_back({{"kind", t.kind}, {"target", t.target}, {"met", t.met}, {"evaluated", t.evaluated},
                            {"detail", t.detail}});
  }
  j["targets_met"] = report.targets_met();
  j["certification_failures"] = report.certification_failures;
  j["runs"] = nlohmann::ordered_json::array();
  for (const BenchRun& r : report.runs) {
    const auto s = static_cast<std::size_t>(r.scene);
    nlohmann::ordered_json o;
    o["scene"] = report.scene_names[s];
    o["kind"] = report.scene_kinds[s];
    o["planner"] = r.planner;
    o["repeat"] = r.repeat;
    o["status"] = to_string(r.status);
    o["success"] = r.success;
    o["certification_failure"] = r.certification_failure;
    if (r.certification_failure) o["failure_reason"] = r.failure_reason;
    o["time_s"] = r.time_s;
    o["iterations"] = r.iterations;
    o["waypoints"] = r.waypoints;
    o["path_length_m"] = r.success ? nlohmann::ordered_json(r.path_length_m) : nlohmann::ordered_json(nullptr);
    o["joint_path_length_rad"] = r.success ? nlohmann::ordered_json(r.joint_path_length_rad) : nlohmann::ordered_json(nullptr);
    o["min_clearance_m"] = r.success ? nlohmann::ordered_json(r.min_clearance_m) : nlohmann::ordered_json(nullptr);
    o["target_error_m"] = r.target_error_m;
    o["message"] = r.message;
    j["runs"].push_back(o);
  }
  return j;
}

std::string bench_csv(const BenchReport& report) {
  std::string csv =
      "kind,planner,scenes,runs,successes,success_rate,median_time_s,p95_time_s,median_path_length_m,"
      "median_joint_path_length_rad,median_min_clearance_m,median_target_error_m,time_ratio_to_rrt_connect,"
      "certification_failures\n";
  for (const BenchRow& r : report.rows) {
    csv += r.kind + "," + r.planner + "," + std::to_string(r.scenes) + "," + std::to_string(r.runs) + "," +
           std::to_string(r.successes) + "," + exact(r.success_rate) + "," + exact(r.median_time_s) + "," +
           exact(r.p95_time_s) + "," + csv_cell(r.median_path_length_m) + "," +
           csv_cell(r.median_joint_path_length_rad) + "," + csv_cell(r.median_min_clearance_m) + "," +
           exact(r.median_target_error_m) + "," + csv_cell(r.time_ratio_to_rrt_connect) + "," +
           std::to_string(r.certification_failures) + "\n";
  }
  return csv;
}

std::string bench_runs_csv(const BenchReport& report) {
  std::string csv =
      "scene,kind,planner,repeat,status,success,certification_failure,time_s,iterations,waypoints,path_length_m,"
      "joint_path_length_rad,min_clearance_m,target_error_m\n";
  for (const BenchRun& r : report.runs) {
    const auto s = static_cast<std::size_t>(r.scene);
    csv += report.scene_names[s] + "," + report.scene_kinds[s] + "," + r.planner + "," + std::to_string(r.repeat) +
           "," + to_string(r.status) + "," + (r.success ? "1" : "0") + "," + (r.certification_failure ? "1" : "0") +
           "," + exact(r.time_s) + "," + std::to_string(r.iterations) + "," + std::to_string(r.waypoints) + "," +
           (r.success ? exact(r.path_length_m) : "") + "," + (r.success ? exact(r.joint_path_length_rad) : "") + "," +
           (r.success ? exact(r.min_clearance_m) : "") + "," + exact(r.target_error_m) + "\n";
  }
  return csv;
}

std::string bench_markdown(const BenchReport& report) {
  std::string md = "# apfstar bench\n\n";
  md += "Scenes: " + report.source + " (" + std::to_string(report.scene_names.size()) + " scenes); repeats: " +
        std::to_string(report.repeats) + "; time limit: " +
        (report.time_limit_s ? fmt("%g", *report.time_limit_s) + " s" : std::string("each scene's (default 10 s)")) +
        "; wall time " + fmt("%.1f", report.wall_time_s) + " s.";
  if (!report.machine.empty()) md += " Machine: " + report.machine + ".";
  md += "\n\nSuccess: the planner reached the goal AND its path was re-certified here (starts at the start, "
        "within the limits, every segment certified collision-free, ends at the goal). Times and target errors: "
        "every run; path lengths and clearances: successful runs.\n\n";
  md += "## Per scene kind\n\n";
  table(md, report.rows, true);
  md += "\n## All scenes\n\n";
  table(md, report.overall, false);
  md += "\n## Targets\n\n";
  if (report.targets.empty()) {
    md += "Not evaluated: the targets compare apf-astar with rrt-connect; run both.\n";
  } else {
    int met = 0, missed = 0;
    md += "| kind | target | result | detail |\n|---|---|---|---|\n";
    for (const BenchTarget& t : report.targets) {
      (t.met ? met : missed) += 1;
      md += "| " + t.kind + " | " + target_title(t.target) + " | " +
            (!t.evaluated ? "n/a" : t.met ? "met" : "**NOT MET**") + " | " + t.detail + " |\n";
    }
    md += "\n" + (missed == 0 ? std::string("All ") + std::to_string(met) + " targets met."
                              : std::to_string(missed) + " of " + std::to_string(met + missed) +
                                    " targets NOT MET (see above).") +
          "\n";
  }
  md += "\n## Certification\n\n";
  if (report.certification_failures == 0) {
    md += "Every counted success passed re-certification.\n";
  } else {
    md += "**" + std::to_string(report.certification_failures) +
          " planner successes FAILED re-certification** (counted as failures):\n\n";
    for (const BenchRun& r : report.runs) {
      if (!r.certification_failure) continue;
      md += "- " + r.planner + " on " + report.scene_names[static_cast<std::size_t>(r.scene)] + " (repeat " +
            std::to_string(r.repeat) + "): " + r.failure_reason + "\n";
    }
  }
  return md;
}

}  // namespace apfstar
