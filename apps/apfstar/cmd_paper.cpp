// apfstar paper: the paper's experiments (Tables 4 and 5), our numbers beside the paper's.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apfstar/core/error.hpp"
#include "apfstar/io/atomic_file.hpp"
#include "apfstar/io/report_file.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/planning/planner.hpp"
#include "apfstar/registry/planners.hpp"
#include "apfstar/viewer/path_figure.hpp"
#include "apfstar/viewer/view_page.hpp"
#include "cli.hpp"

namespace apfstar::cli {
namespace {

struct Options {
  std::string out = "out/paper";
  int repeats = 21;
  std::int64_t max_iterations = 500;
  bool quiet = false;
};

/// One planner on one scenario: the first run's result, and the median planning time of all.
struct Run {
  std::string scenario;
  Scenario spec;
  Problem problem;
  PlanResult result;
  PathMetrics metrics;
  double median_time_s = 0.0;
};

Run run_one(const std::string& scenario_file, const std::string& planner, const Options& o) {
  Scenario s = load_scenario(scenario_file);
  s.planner.name = planner;
  s.planner.budget.max_iterations = o.max_iterations;
  Run r;
  r.scenario = scenario_file;
  r.spec = s;
  r.problem = resolve_problem(s);
  std::vector<double> times;
  for (int k = 0; k < o.repeats; ++k) {
    PlanResult res = plan(r.problem);
    times.push_back(res.planning_time_s);
    if (k == 0) r.result = std::move(res);
  }
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  r.median_time_s = times[times.size() / 2];
  r.metrics = measure_path(*r.problem.model, r.result.path, r.problem.goal_position_m);
  return r;
}

ViewPath view_path(const Run& r, const std::string& label) {
  ViewPath v = view_path_from_report(report_json(r.problem, r.result, r.metrics, r.scenario), r.scenario);
  v.label = label;
  return v;
}

void write_run(const Run& r, const std::string& dir) {
  ensure_directory(dir);
  const nlohmann::json report = report_json(r.problem, r.result, r.metrics, r.scenario);
  write_file_atomically(dir + "/report.json", report.dump(2) + "\n");
  write_file_atomically(dir + "/path.csv", path_csv(r.result.path));
  if (view_page_available()) {
    write_file_atomically(dir + "/view.html",
                          render_view_html(r.spec, {view_path_from_report(report, dir + "/report.json")}));
  }
}

/// The paper's Figs. 7-9 as static figures, and Experiment II's two runs overlaid in one page.
std::vector<std::string> write_figures(const Run& e1, const Run& e2a, const Run& e2h, const std::string& out) {
  const std::string dir = out + "/figures";
  std::vector<std::string> files;
  auto add = [&](const Run& r, const std::vector<ViewPath>& paths, const std::string& name, const std::string& title) {
    PathFigureOptions fo;
    fo.name = name;
    fo.title = title;
    for (const std::string& f : write_path_figures(dir, r.spec, paths, fo)) files.push_back(f);
  };
  add(e1, {view_path(e1, "classical APF")}, "fig7-experiment-1-apf", "Fig. 7: classical APF, Experiment I");
  add(e2a, {view_path(e2a, "classical APF")}, "fig8-experiment-2-apf", "Fig. 8: classical APF, Experiment II");
  add(e2h, {view_path(e2h, "modified APF + A*")}, "fig9-experiment-2-apf-astar",
      "Fig. 9: modified APF + A*, Experiment II");
  if (view_page_available()) {
    ViewOptions vo;
    vo.title = "Experiment II: classical APF beside modified APF + A* (Figs. 8 and 9)";
    write_file_atomically(
        out + "/experiment-2-view.html",
        render_view_html(e2h.spec, {view_path(e2a, "classical APF"), view_path(e2h, "modified APF + A*")}, vo));
    files.push_back(out + "/experiment-2-view.html");
  }
  return files;
}

std::string cell(const char* fmt, double v) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

/// Trapped = stopped away from the target; a classical APF that only oscillates around the target
/// within a few steps (its fixed step cannot settle) is not trapped.
std::string outcome(const Run& r) {
  constexpr double kTrappedBeyond_m = 0.05;
  if (r.result.success()) {
    return r.result.local_minima > 0 ? "escaped " + std::to_string(r.result.local_minima) + " local minima"
                                     : "not trapped";
  }
  return (r.metrics.target_error_m > kTrappedBeyond_m ? "trapped, stopped " : "not trapped, settles ") +
         cell("%.3g m", r.metrics.target_error_m) + " from the target";
}

int run(const Options& o) {
  if (o.repeats < 1 || o.repeats > 10000) {
    throw InputError("--repeats: must be between 1 and 10000, got " + std::to_string(o.repeats));
  }
  {  // the same range as plan's --max-iterations and the scenario's max_iterations (E-LIM-09)
    PlannerSettings probe;
    apply_planner_setting(probe, "max_iterations", std::to_string(o.max_iterations), "--max-iterations");
  }
  // Every output location is checked before the work (nothing written on bad input).
  check_output_folder(o.out);
  std::vector<std::string> folders = {"experiment-1-apf", "experiment-2-apf", "experiment-2-apf-astar", "figures"};
  for (int k = 1; k <= 10; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "paper-table5-%02d", k);
    folders.push_back(std::string(name) + "-apf");
    folders.push_back(std::string(name) + "-apf-astar");
  }
  for (const std::string& f : folders) check_output_folder(o.out + "/" + f);
  for (const char* f : {"paper.md", "paper.json", "experiment-2-view.html"}) check_output_file(o.out + "/" + f);
  const std::string dir = data_path("scenarios") + "/";
  ensure_directory(o.out);
  auto progress = [&](const std::string& what) {
    if (!o.quiet) std::fprintf(stderr, "paper: %s\n", what.c_str());
  };
  progress("Experiment I, classical APF");
  const Run e1 = run_one(dir + "paper-experiment-1.yaml", "apf", o);
  progress("Experiment II, classical APF");
  const Run e2a = run_one(dir + "paper-experiment-2.yaml", "apf", o);
  progress("Experiment II, modified APF + A*");
  const Run e2h = run_one(dir + "paper-experiment-2.yaml", "apf-astar", o);
  write_run(e1, o.out + "/experiment-1-apf");
  write_run(e2a, o.out + "/experiment-2-apf");
  write_run(e2h, o.out + "/experiment-2-apf-astar");
  const std::vector<std::string> figures = write_figures(e1, e2a, e2h, o.out);

  std::ostringstream md;
  md << "# The paper's experiments, reproduced by `apfstar paper`\n\n"
     << "Each cell: paper | ours. Budget " << o.max_iterations << " iterations (the paper's); run "
     << "time = median planning time of " << o.repeats << " runs (the paper: MATLAB on an i5-8250U).\n\n"
     << "## Table 4\n\n"
     << "| | Classical APF, Exp. I | Classical APF, Exp. II | Modified APF & A*, Exp. II |\n"
     << "| --- | --- | --- | --- |\n";
  auto length = [](const Run& r) { return cell("%.3f m", r.metrics.path_length_m); };
  md << "| Path length | 1.363 m \\| " << length(e1) << " | - \\| " << length(e2a) << " | 1.346 m \\| " << length(e2h)
     << " |\n";
  md << "| Run time | 1.563 s \\| " << cell("%.6f s", e1.median_time_s) << " | - \\| "
     << cell("%.6f s", e2a.median_time_s) << " | 0.895 s \\| " << cell("%.6f s", e2h.median_time_s) << " |\n";
  md << "| Iterations | 356 \\| " << e1.result.iterations << " | 500 (max) \\| " << e2a.result.iterations
     << " | 323 \\| " << e2h.result.iterations << " |\n";
  md << "| Result | not trapped \\| " << outcome(e1) << " | trapped \\| " << outcome(e2a)
     << " | jumps out of the local minimum \\| " << outcome(e2h) << " |\n";
  md << "| Target error | - \\| " << cell("%.3g m", e1.metrics.target_error_m) << " | - \\| "
     << cell("%.3g m", e2a.metrics.target_error_m) << " | - \\| " << cell("%.3g m", e2h.metrics.target_error_m)
     << " |\n";

  // Table 5: an obstacle close to the target, ten scenes.
  const double paper_modified[10] = {0.013, 0.012, 0.013, 0.011, 0.011, 0.012, 0.010, 0.012, 0.014, 0.013};
  md << "\n## Table 5: target error with an obstacle close to the target\n\n"
     << "The paper's classical row is garbled in print (its mean is 0.0247 m per the text).\n\n"
     << "| scene | classical APF: paper \\| ours (m) | modified APF & A*: paper \\| ours (m) | ours reached |\n"
     << "| --- | --- | --- | --- |\n";
  double sum_apf = 0, sum_hybrid = 0;
  nlohmann::json table5 = nlohmann::json::array();
  for (int k = 1; k <= 10; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "paper-table5-%02d", k);
    progress(std::string("Table 5, ") + name);
    const Run a = run_one(dir + name + ".yaml", "apf", o);
    const Run h = run_one(dir + name + ".yaml", "apf-astar", o);
    write_run(a, o.out + "/" + name + "-apf");
    write_run(h, o.out + "/" + name + "-apf-astar");
    sum_apf += a.metrics.target_error_m;
    sum_hybrid += h.metrics.target_error_m;
    md << "| " << k << " | ~0.02 \\| " << cell("%.4g", a.metrics.target_error_m) << " | "
       << cell("%.3f", paper_modified[k - 1]) << " \\| " << cell("%.3g", h.metrics.target_error_m) << " | "
       << (h.result.success() ? "yes" : "no") << " |\n";
    table5.push_back({{"scene", name},
                      {"apf_target_error_m", a.metrics.target_error_m},
                      {"apf_status", to_string(a.result.status)},
                      {"apf_astar_target_error_m", h.metrics.target_error_m},
                      {"apf_astar_success", h.result.success()},
                      {"paper_modified_m", paper_modified[k - 1]}});
  }
  md << "| mean (Eq. 25) | 0.0247 \\| " << cell("%.4g", sum_apf / 10) << " | 0.0121 \\| "
     << cell("%.3g", sum_hybrid / 10) << " | |\n";

  nlohmann::json j;
  auto run_json = [](const Run& r, double paper_length, double paper_time, int paper_iterations) {
    return nlohmann::json{{"scenario", r.scenario},
                          {"planner", r.result.planner},
                          {"success", r.result.success()},
                          {"status", to_string(r.result.status)},
                          {"path_length_m", r.metrics.path_length_m},
                          {"median_time_s", r.median_time_s},
                          {"iterations", r.result.iterations},
                          {"local_minima", r.result.local_minima},
                          {"target_error_m", r.metrics.target_error_m},
                          {"paper_path_length_m", paper_length},
                          {"paper_time_s", paper_time},
                          {"paper_iterations", paper_iterations}};
  };
  j["table4"] = {run_json(e1, 1.363, 1.563, 356), run_json(e2a, 0, 0, 500), run_json(e2h, 1.346, 0.895, 323)};
  j["table5"] = table5;
  j["table5_mean_apf_m"] = sum_apf / 10;
  j["table5_mean_apf_astar_m"] = sum_hybrid / 10;
  j["repeats"] = o.repeats;
  j["max_iterations"] = o.max_iterations;
  write_file_atomically(o.out + "/paper.md", md.str());
  write_file_atomically(o.out + "/paper.json", j.dump(2) + "\n");
  std::cout << md.str() << "\nwrote " << o.out << "/paper.md, paper.json, one folder per run and " << figures.size()
            << " figures (" << o.out << "/figures, " << o.out << "/experiment-2-view.html)\n";
  return kExitDone;
}

}  // namespace

void add_paper(CLI::App& app, Action& action) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("paper",
                                     "Reproduce the paper's Tables 4 and 5 beside its numbers; writes DIR/paper.md, "
                                     "DIR/paper.json and each run's report");
  sub->add_option("--out", o->out, "Output folder")->capture_default_str()->check(path_given());
  sub->add_option("--repeats", o->repeats, "Runs per experiment; the median time is reported")->capture_default_str();
  sub->add_option("--max-iterations", o->max_iterations, "Iteration budget (the paper's 500)")->capture_default_str();
  sub->add_flag("--quiet", o->quiet, "No progress on stderr");
  sub->callback([o, &action] { action = [o] { return run(*o); }; });
}

}  // namespace apfstar::cli
