// apfstar paper: the paper's experiments (Tables 4 and 5) and the constructed trap scene, in both
// variants (robust, paper), our numbers beside the paper's and whether each printed claim holds.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "apfstar/core/error.hpp"
#include "apfstar/io/atomic_file.hpp"
#include "apfstar/io/report_file.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/pipeline/pipeline.hpp"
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

/// One planner on one scenario in one variant: the first run's result (through the pipeline, for
/// the final path), and the median planning time of all.
struct Run {
  std::string scenario;
  std::string experiment;
  std::string variant;
  Scenario spec;
  Problem problem;
  PlanResult result;
  PathMetrics metrics;               ///< the planner's own path
  double final_path_length_m = 0.0;  ///< after the pipeline's shortening and smoothing
  double median_time_s = 0.0;
  /// The flange's smallest surface distance to any obstacle along the planner's path: beyond d_o
  /// (0.15 m) the classical field never felt an obstacle.
  double flange_clearance_m = std::numeric_limits<double>::infinity();
};

Run run_one(const std::string& scenario_file, const std::string& experiment, const std::string& planner,
            const std::string& variant, const Options& o, bool straight_line_finish = true) {
  Scenario s = load_scenario(scenario_file);
  apply_variant(s.planner, variant);
  if (!straight_line_finish) s.planner.descent.straight_line_finish = false;
  s.planner.name = planner;
  s.planner.budget.max_iterations = o.max_iterations;
  Run r;
  r.scenario = scenario_file;
  r.experiment = experiment;
  r.variant = variant;
  r.spec = s;
  r.problem = resolve_problem(s);
  PipelineOptions po;
  po.time = false;
  const PipelineResult first = run_pipeline(r.problem, po);
  r.result = first.planner;
  r.final_path_length_m = first.metrics.path_length_m;
  std::vector<double> times = {first.planner.planning_time_s};
  for (int k = 1; k < o.repeats; ++k) times.push_back(plan(r.problem).planning_time_s);
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  r.median_time_s = times[times.size() / 2];
  r.metrics = measure_path(*r.problem.model, r.result.path, r.problem.goal_position_m);
  for (const Joints& q : r.result.path) {
    const Vec3 x = r.problem.model->kinematics().flange_position(q);
    for (const Obstacle& ob : r.problem.model->obstacles()) {
      r.flange_clearance_m =
          std::min(r.flange_clearance_m, capsule_obstacle_distance(Capsule{x, x, 0.0}, ob.shape).distance_m);
    }
  }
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

/// Stopped away from the target: a classical APF that only oscillates around the target within a
/// few steps (its fixed step cannot settle) is not trapped.
constexpr double kTrappedBeyond_m = 0.05;
bool trapped(const Run& r) { return !r.result.success() && r.metrics.target_error_m > kTrappedBeyond_m; }
bool escaped(const Run& r) { return r.result.success() && r.result.local_minima >= 1 && r.result.astar_escapes >= 1; }

std::string outcome(const Run& r) {
  if (r.result.success()) {
    return r.result.local_minima > 0 ? "escaped " + std::to_string(r.result.local_minima) + " local minima"
                                     : "not trapped";
  }
  return (trapped(r) ? "trapped, stopped " : "not trapped, settles ") + cell("%.3g m", r.metrics.target_error_m) +
         " from the target";
}

/// The paper's printed claim for a row, and whether our run bears it out.
struct Claim {
  std::string text;
  bool holds = false;
  nlohmann::json printed;  ///< the paper's printed values (empty: none)
};

const double kPaperTable5[10] = {0.013, 0.012, 0.013, 0.011, 0.011, 0.012, 0.010, 0.012, 0.014, 0.013};

Claim claim(const Run& r, int table5_scene) {
  const bool hybrid = r.result.planner == "apf-astar";
  Claim c;
  if (r.experiment == "experiment-1") {
    c = {"not trapped (Fig. 7)",
         !trapped(r),
         {{"path_length_m", 1.363}, {"planning_time_s", 1.563}, {"iterations", 356}, {"trapped", false}}};
  } else if (r.experiment == "experiment-2" && !hybrid) {
    c = {"trapped in a local minimum (Fig. 8)",
         trapped(r) && r.result.status == PlanStatus::kLocalMinimum,
         {{"iterations", 500}, {"trapped", true}}};
  } else if (r.experiment == "experiment-2") {
    c = {"jumps out of the local minimum (Fig. 9)",
         escaped(r),
         {{"path_length_m", 1.346}, {"planning_time_s", 0.895}, {"iterations", 323}, {"trapped", false}}};
  } else if (r.experiment == "trap") {
    c = hybrid ? Claim{"Fig. 9's intent: a local minimum, an A* escape, the target (constructed scene)", escaped(r), {}}
               : Claim{"Fig. 8's intent: trapped in a local minimum (constructed scene)",
                       trapped(r) && r.result.status == PlanStatus::kLocalMinimum,
                       {}};
  } else if (hybrid) {
    const double printed = kPaperTable5[table5_scene - 1];
    c = {"reaches the target within the paper's largest error, 0.014 m",
         r.result.success() && r.metrics.target_error_m <= 0.014,
         {{"target_error_m", printed}}};
  } else {
    c = {"does not reach the target (mean error 0.0247 m; the row is garbled in print)",
         !r.result.success(),
         {{"mean_target_error_m", 0.0247}}};
  }
  return c;
}

nlohmann::json row_json(const Run& r, const Claim& c) {
  return {{"experiment", r.experiment},
          {"planner", r.result.planner},
          {"variant", r.variant},
          {"scenario", r.scenario},
          {"success", r.result.success()},
          {"status", to_string(r.result.status)},
          {"iterations", r.result.iterations},
          {"local_minima", r.result.local_minima},
          {"astar_escapes", r.result.astar_escapes},
          {"path_length_m", r.metrics.path_length_m},
          {"final_path_length_m", r.final_path_length_m},
          {"planning_time_s", r.median_time_s},
          {"target_error_m", r.metrics.target_error_m},
          {"trapped", trapped(r)},
          {"flange_clearance_m", r.flange_clearance_m},
          {"paper_claim", c.text},
          {"paper_claim_holds", c.holds}};
}

std::string table5_name(int k) {
  char name[64];
  std::snprintf(name, sizeof name, "paper-table5-%02d", k);
  return name;
}

std::string folder(const Run& r, const std::string& stem) {
  return stem + "-" + r.result.planner + (r.variant == kVariantRobust ? "" : "-" + r.variant);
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
  std::vector<std::string> stems = {"experiment-1", "experiment-2", "paper-trap"};
  for (int k = 1; k <= 10; ++k) stems.push_back(table5_name(k));
  std::vector<std::string> folders = {"figures"};
  for (const std::string& stem : stems) {
    for (const char* p : {"-apf", "-apf-astar", "-apf-paper", "-apf-astar-paper"}) folders.push_back(stem + p);
  }
  for (const std::string& f : folders) check_output_folder(o.out + "/" + f);
  for (const char* f : {"paper.md", "paper.json", "experiment-2-view.html"}) check_output_file(o.out + "/" + f);
  const std::string dir = data_path("scenarios") + "/";
  ensure_directory(o.out);
  auto progress = [&](const std::string& what) {
    if (!o.quiet) std::fprintf(stderr, "paper: %s\n", what.c_str());
  };

  // Every (experiment, planner, variant).
  std::vector<Run> runs;
  std::vector<int> scene_of;  // Table 5 scene number of each run (0: none)
  auto add = [&](const std::string& file, const std::string& experiment, const std::string& stem, int scene) {
    for (const char* variant : {kVariantRobust, kVariantPaper}) {
      for (const char* planner : {"apf", "apf-astar"}) {
        if (experiment == "experiment-1" && std::string(planner) == "apf-astar") continue;
        progress(experiment + ", " + planner + ", " + variant);
        runs.push_back(run_one(dir + file, experiment, planner, variant, o));
        scene_of.push_back(scene);
        write_run(runs.back(), o.out + "/" + folder(runs.back(), stem));
      }
    }
  };
  add("paper-experiment-1.yaml", "experiment-1", "experiment-1", 0);
  add("paper-experiment-2.yaml", "experiment-2", "experiment-2", 0);
  add("paper-trap.yaml", "trap", "paper-trap", 0);
  for (int k = 1; k <= 10; ++k) add(table5_name(k) + ".yaml", "table5-" + table5_name(k).substr(13), table5_name(k), k);
  auto find = [&](const std::string& experiment, const std::string& planner, const std::string& variant) -> const Run& {
    for (const Run& r : runs) {
      if (r.experiment == experiment && r.result.planner == planner && r.variant == variant) return r;
    }
    throw std::logic_error("paper: no run " + experiment + " " + planner + " " + variant);
  };
  const Run& e1 = find("experiment-1", "apf", kVariantRobust);
  const Run& e2a = find("experiment-2", "apf", kVariantRobust);
  const Run& e2h = find("experiment-2", "apf-astar", kVariantRobust);
  const std::vector<std::string> figures = write_figures(e1, e2a, e2h, o.out);
  // Table 5 with the straight-line finish off: does the field, not the finish, decide it?
  int solved_without_finish = 0;
  for (int k = 1; k <= 10; ++k) {
    progress(table5_name(k) + ", apf-astar, robust without the straight-line finish");
    solved_without_finish +=
        run_one(dir + table5_name(k) + ".yaml", "table5", "apf-astar", kVariantRobust, o, false).result.success();
  }

  std::ostringstream md;
  md << "# The paper's experiments, reproduced by `apfstar paper`\n\n"
     << "Each cell: paper | ours (variant robust). Budget " << o.max_iterations << " iterations (the paper's); run "
     << "time = median planning time of " << o.repeats << " runs (the paper: MATLAB on an i5-8250U). The trap "
     << "scene and the Table 5 scenes are constructed (the paper does not print them); \"All rows\" below gives "
     << "both variants and says for each row whether the paper's claim holds.\n\n"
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
  md << "| Paper's claim holds | " << (claim(e1, 0).holds ? "yes" : "no") << " | "
     << (claim(e2a, 0).holds ? "yes" : "no") << " | " << (claim(e2h, 0).holds ? "yes" : "no") << " |\n";

  // Table 5: an obstacle close to the target, ten constructed scenes.
  md << "\n## Table 5: target error with an obstacle close to the target (constructed scenes)\n\n"
     << "The paper prints no scenes for Table 5; ours are constructed (scenarios/paper-table5-*.yaml). Its "
     << "classical row is garbled in print (its mean is 0.0247 m per the text).\n\n"
     << "| scene | classical APF: paper \\| ours (m) | modified APF & A*: paper \\| ours (m) | ours reached |\n"
     << "| --- | --- | --- | --- |\n";
  double sum_apf = 0, sum_hybrid = 0;
  int solved_robust = 0, solved_paper = 0;
  nlohmann::json table5 = nlohmann::json::array();
  for (int k = 1; k <= 10; ++k) {
    const std::string experiment = "table5-" + table5_name(k).substr(13);
    const Run& a = find(experiment, "apf", kVariantRobust);
    const Run& h = find(experiment, "apf-astar", kVariantRobust);
    solved_robust += h.result.success();
    solved_paper += find(experiment, "apf-astar", kVariantPaper).result.success();
    sum_apf += a.metrics.target_error_m;
    sum_hybrid += h.metrics.target_error_m;
    md << "| " << k << " | ~0.02 \\| " << cell("%.4g", a.metrics.target_error_m) << " | "
       << cell("%.3f", kPaperTable5[k - 1]) << " \\| " << cell("%.3g", h.metrics.target_error_m) << " | "
       << (h.result.success() ? "yes" : "no") << " |\n";
    table5.push_back({{"scene", table5_name(k)},
                      {"apf_target_error_m", a.metrics.target_error_m},
                      {"apf_status", to_string(a.result.status)},
                      {"apf_astar_target_error_m", h.metrics.target_error_m},
                      {"apf_astar_success", h.result.success()},
                      {"paper_modified_m", kPaperTable5[k - 1]}});
  }
  md << "| mean (Eq. 25) | 0.0247 \\| " << cell("%.4g", sum_apf / 10) << " | 0.0121 \\| "
     << cell("%.3g", sum_hybrid / 10) << " | |\n\n"
     << "Modified APF & A* solves " << solved_robust << " of the 10 constructed scenes in variant robust, "
     << solved_without_finish << " with the straight-line finish off (`straight_line_finish=0`), and " << solved_paper
     << " in variant paper (which has no finish).\n";

  // All rows: both variants, each with the paper's claim and whether it holds.
  md << "\n## All rows\n\n"
     << "| experiment | planner | variant | status | iterations | local minima | A* escapes | path (m) | final "
        "path (m) | time (s) | target error (m) | flange clearance (m) | trapped | paper's claim | holds |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  nlohmann::json rows = nlohmann::json::array(), printed = nlohmann::json::array();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& r = runs[i];
    const Claim c = claim(r, scene_of[i]);
    rows.push_back(row_json(r, c));
    if (!c.printed.empty() && r.variant == kVariantRobust) {
      printed.push_back({{"experiment", r.experiment}, {"planner", r.result.planner}, {"values", c.printed}});
    }
    md << "| " << r.experiment << " | " << r.result.planner << " | " << r.variant << " | " << to_string(r.result.status)
       << " | " << r.result.iterations << " | " << r.result.local_minima << " | " << r.result.astar_escapes << " | "
       << cell("%.3f", r.metrics.path_length_m) << " | " << cell("%.3f", r.final_path_length_m) << " | "
       << cell("%.6f", r.median_time_s) << " | " << cell("%.3g", r.metrics.target_error_m) << " | "
       << cell("%.3f", r.flange_clearance_m) << " | " << (trapped(r) ? "yes" : "no") << " | " << c.text << " | "
       << (c.holds ? "yes" : "**no**") << " |\n";
  }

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
  j["table5_solved"] = {
      {"robust", solved_robust}, {"robust_without_finish", solved_without_finish}, {"paper", solved_paper}};
  j["repeats"] = o.repeats;
  j["max_iterations"] = o.max_iterations;
  j["rows"] = rows;
  j["paper"] = printed;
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
