#include "apfstar/bench/bench_writers.hpp"

#include "bench_text.hpp"

namespace apfstar {
namespace {

using bench_text::exact;
using bench_text::fmt;
using bench_text::percent;

const char* target_title(const std::string& target) {
  if (target == "success") return "apf-astar solves >= 99% of the scenes rrt-connect solves";
  if (target == "time") return "apf-astar's median planning time < rrt-connect's";
  return "apf-astar's median end-effector path <= rrt-connect's (final paths)";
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
  md +=
      "| success | median time (s) | p95 time (s) | time / rrt-connect | median path (m) | "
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
    j["targets"].push_back(
        {{"kind", t.kind}, {"target", t.target}, {"met", t.met}, {"evaluated", t.evaluated}, {"detail", t.detail}});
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
    o["joint_path_length_rad"] =
        r.success ? nlohmann::ordered_json(r.joint_path_length_rad) : nlohmann::ordered_json(nullptr);
    o["min_clearance_m"] = r.success ? nlohmann::ordered_json(r.min_clearance_m) : nlohmann::ordered_json(nullptr);
    o["target_error_m"] = r.target_error_m;
    o["raw_path_length_m"] = r.success ? nlohmann::ordered_json(r.raw_path_length_m) : nlohmann::ordered_json(nullptr);
    o["shortening_time_s"] = r.shortening_time_s;
    o["trajectory_duration_s"] = r.success && r.trajectory_duration_s > 0
                                     ? nlohmann::ordered_json(r.trajectory_duration_s)
                                     : nlohmann::ordered_json(nullptr);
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
      "joint_path_length_rad,min_clearance_m,target_error_m,raw_path_length_m,shortening_time_s\n";
  for (const BenchRun& r : report.runs) {
    const auto s = static_cast<std::size_t>(r.scene);
    csv += report.scene_names[s] + "," + report.scene_kinds[s] + "," + r.planner + "," + std::to_string(r.repeat) +
           "," + to_string(r.status) + "," + (r.success ? "1" : "0") + "," + (r.certification_failure ? "1" : "0") +
           "," + exact(r.time_s) + "," + std::to_string(r.iterations) + "," + std::to_string(r.waypoints) + "," +
           (r.success ? exact(r.path_length_m) : "") + "," + (r.success ? exact(r.joint_path_length_rad) : "") + "," +
           (r.success ? exact(r.min_clearance_m) : "") + "," + exact(r.target_error_m) + "," +
           (r.success ? exact(r.raw_path_length_m) : "") + "," + exact(r.shortening_time_s) + "\n";
  }
  return csv;
}

std::string bench_markdown(const BenchReport& report) {
  std::string md = "# apfstar bench\n\n";
  md += "Scenes: " + report.source + " (" + std::to_string(report.scene_names.size()) +
        " scenes); repeats: " + std::to_string(report.repeats) + "; time limit: " +
        (report.time_limit_s ? fmt("%g", *report.time_limit_s) + " s" : std::string("each scene's (default 10 s)")) +
        "; wall time " + fmt("%.1f", report.wall_time_s) + " s.";
  if (!report.machine.empty()) md += " Machine: " + report.machine + ".";
  md +=
      "\n\nSuccess: the planner reached the goal AND its path was re-certified here (starts at the start, "
      "within the limits, every segment certified collision-free, ends at the goal), both the planner's path and the "
      "final path. "
      "Times (the planner's planning time) and target errors: every run; path lengths and clearances: the final "
      "path of successful runs, as `apfstar plan` reports it (shortened and smoothed unless --raw).\n\n";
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
            (!t.evaluated ? "n/a"
             : t.met      ? "met"
                          : "**NOT MET**") +
            " | " + t.detail + " |\n";
    }
    // Appended piece by piece: g++ 12 reports a false -Wrestrict for "\n" + (a ? b : c).
    md += '\n';
    if (missed == 0) {
      md += "All " + std::to_string(met) + " targets met.";
    } else {
      md += std::to_string(missed) + " of " + std::to_string(met + missed) + " targets NOT MET (see above).";
    }
    md += '\n';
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
