// apfstar.bench_report: the statistics and files of `apfstar bench` (bench_report.hpp,
// bench_writers.hpp) from results planned anywhere (plan_many, a Dask cluster).
#include <pybind11/stl.h>

#include <algorithm>

#include "apfstar/bench/bench_runner.hpp"
#include "apfstar/bench/bench_writers.hpp"
#include "apfstar/core/error.hpp"
#include "apfstar/io/atomic_file.hpp"
#include "binding.hpp"

namespace apfstar::python {
namespace {

py::object optional_number(const std::optional<double>& v) { return v ? py::object(py::float_(*v)) : py::none(); }

py::dict row_dict(const BenchRow& r) {
  py::dict d;
  d["kind"] = r.kind;
  d["planner"] = r.planner;
  d["scenes"] = r.scenes;
  d["runs"] = r.runs;
  d["successes"] = r.successes;
  d["success_rate"] = r.success_rate;
  d["median_time_s"] = r.median_time_s;
  d["p95_time_s"] = r.p95_time_s;
  d["median_path_length_m"] = optional_number(r.median_path_length_m);
  d["median_joint_path_length_rad"] = optional_number(r.median_joint_path_length_rad);
  d["median_min_clearance_m"] = optional_number(r.median_min_clearance_m);
  d["median_target_error_m"] = r.median_target_error_m;
  d["time_ratio_to_rrt_connect"] = optional_number(r.time_ratio_to_rrt_connect);
  d["certification_failures"] = r.certification_failures;
  return d;
}

BenchReport make_report(const std::vector<ScenarioPtr>& scenarios, const py::list& results, const std::string& source,
                        const py::object& machine, double wall_time_s) {
  if (results.size() != scenarios.size()) {
    throw InputError("bench_report: " + std::to_string(results.size()) + " result lists for " +
                     std::to_string(scenarios.size()) + " scenarios (give one list of results per scenario)");
  }
  BenchReport report;
  report.source = source;
  report.machine = machine.is_none() ? machine_description() : machine.cast<std::string>();
  report.wall_time_s = wall_time_s;
  for (const ScenarioPtr& s : scenarios) {
    if (!s) throw py::type_error("bench_report: a scenario is None");
    report.scene_names.push_back(s->name);
    report.scene_kinds.push_back(s->scenario.kind.empty() ? "unlabelled" : s->scenario.kind);
  }
  report.kinds = bench_kinds(report.scene_kinds);
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    std::vector<ResultPtr> runs;
    if (py::isinstance<ResultHandle>(results[i])) {
      runs.push_back(results[i].cast<ResultPtr>());
    } else {
      runs = results[i].cast<std::vector<ResultPtr>>();
    }
    std::vector<std::pair<std::string, int>> repeats;
    for (const ResultPtr& r : runs) {
      if (!r) throw py::type_error("bench_report: results[" + std::to_string(i) + "] holds None");
      if (r->scenario->scenario.sources.front().text != scenarios[i]->scenario.sources.front().text) {
        throw InputError("bench_report: results[" + std::to_string(i) + "] were planned in " +
                         r->scenario->scenario.file + ", not in scenario " + std::to_string(i) + " (" +
                         scenarios[i]->scenario.file + ")");
      }
      BenchRun run = bench_run(r->problem, r->result);
      run.scene = static_cast<int>(i);
      auto it = std::find_if(repeats.begin(), repeats.end(), [&](const auto& p) { return p.first == run.planner; });
      if (it == repeats.end()) it = repeats.insert(repeats.end(), {run.planner, 0});
      run.repeat = it->second++;
      report.repeats = std::max(report.repeats, it->second);
      if (std::find(report.planners.begin(), report.planners.end(), run.planner) == report.planners.end()) {
        report.planners.push_back(run.planner);
      }
      if (run.certification_failure) ++report.certification_failures;
      report.runs.push_back(std::move(run));
    }
  }
  summarize_bench(report);
  return report;
}

}  // namespace

void register_bench(py::module_& m) {
  py::class_<BenchReport>(m, "BenchReport",
                          "The statistics of `apfstar bench` (docs/benchmarks.md): per (kind, planner) rows, the "
                          "overall rows and the targets, with the same writers.")
      .def_property_readonly(
          "rows",
          [](const BenchReport& r) {
            py::list out;
            for (const BenchRow& row : r.rows) out.append(row_dict(row));
            return out;
          },
          "One dict per (kind, planner): the fields of bench.json's rows (times in s, lengths in m and rad).")
      .def_property_readonly(
          "overall",
          [](const BenchReport& r) {
            py::list out;
            for (const BenchRow& row : r.overall) out.append(row_dict(row));
            return out;
          },
          "One dict per planner over every scene (kind 'all').")
      .def_property_readonly(
          "targets",
          [](const BenchReport& r) {
            py::list out;
            for (const BenchTarget& t : r.targets) {
              py::dict d;
              d["kind"] = t.kind;
              d["target"] = t.target;
              d["met"] = t.met;
              d["evaluated"] = t.evaluated;
              d["detail"] = t.detail;
              out.append(d);
            }
            return out;
          },
          "The issue's targets (apf-astar against rrt-connect, when both ran).")
      .def_property_readonly("targets_met", &BenchReport::targets_met, "Every evaluated target met.")
      .def_readonly("certification_failures", &BenchReport::certification_failures,
                    "Planner successes that failed re-certification (counted as failures).")
      .def_readonly("planners", &BenchReport::planners, "The planners, in the order of the results.")
      .def_readonly("kinds", &BenchReport::kinds, "The scene kinds, in display order.")
      .def_readonly("source", &BenchReport::source, "Where the scenes came from, in words.")
      .def_readonly("machine", &BenchReport::machine, "The machine, in words.")
      .def(
          "json", [](const BenchReport& r) { return bench_json(r).dump(2) + "\n"; }, "bench.json's text.")
      .def(
          "csv", [](const BenchReport& r) { return bench_csv(r); }, "bench.csv's text (one line per row).")
      .def(
          "runs_csv", [](const BenchReport& r) { return bench_runs_csv(r); },
          "bench-runs.csv's text (one line per run).")
      .def(
          "markdown", [](const BenchReport& r) { return bench_markdown(r); },
          "bench.md's text (the tables and targets).")
      .def(
          "write",
          [](const BenchReport& r, const std::string& dir) {
            if (dir.empty()) throw InputError("--out: the path is empty");
            ensure_directory(dir);
            write_file_atomically(dir + "/bench.md", bench_markdown(r));
            write_file_atomically(dir + "/bench.csv", bench_csv(r));
            write_file_atomically(dir + "/bench-runs.csv", bench_runs_csv(r));
            write_file_atomically(dir + "/bench.json", bench_json(r).dump(2) + "\n");
            return std::vector<std::string>{dir + "/bench.md", dir + "/bench.csv", dir + "/bench-runs.csv",
                                            dir + "/bench.json"};
          },
          py::arg("dir"),
          "Writes bench.md, bench.csv, bench-runs.csv and bench.json into `dir` (created if missing), as "
          "`apfstar bench --out DIR` does; returns their paths.");

  m.def("bench_report", &make_report, py::arg("scenarios"), py::arg("results"), py::arg("source") = "",
        py::arg("machine") = py::none(), py::arg("wall_time_s") = 0.0,
        "The statistics `apfstar bench` computes, from results planned anywhere: results[i] is the Result (or "
        "list of Results: planners and repeats) of scenarios[i], each planned as plan() plans (the bench's runs "
        "are plan()'s). Every success is re-certified as the bench does. `source` and `machine` (default: this "
        "machine) are the report's words; `wall_time_s` its wall time (s).");
}

}  // namespace apfstar::python
