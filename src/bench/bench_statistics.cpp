#include <algorithm>
#include <cmath>
#include <map>

#include "apfstar/bench/bench_report.hpp"
#include "bench_text.hpp"

namespace apfstar {
namespace {

using bench_text::fmt;
using bench_text::percent;

constexpr const char* kReference = "rrt-connect";
constexpr const char* kOurs = "apf-astar";
constexpr double kSuccessTarget = 0.99;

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

void summarize_bench(BenchReport& report) {
  report.rows.clear();
  report.overall.clear();
  report.targets.clear();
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
    report.overall.push_back(make_row("all", planner, static_cast<int>(report.scene_names.size()), runs));
  }
  add_ratios(report.rows);
  add_ratios(report.overall);
  add_targets(report);
}

}  // namespace apfstar
