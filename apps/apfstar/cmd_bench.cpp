// apfstar bench: planners side by side on a folder of scenarios or a generated set
// (bench_runner.hpp); prints the tables and targets, writes DIR/bench.{md,csv,json} and
// DIR/bench-runs.csv.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "apfstar/bench/bench_runner.hpp"
#include "apfstar/bench/bench_writers.hpp"
#include "apfstar/core/error.hpp"
#include "apfstar/io/atomic_file.hpp"
#include "cli.hpp"

namespace apfstar::cli {
namespace {

struct Options {
  std::string scenario_dir;
  int count = 10;
  std::uint64_t seed = 1;
  std::string kind = "all";
  std::optional<std::string> planners;
  std::string out = ".";
  int repeats = 1;
  double time_limit_s = 0.0;
  std::vector<std::string> settings;
  bool quiet = false;
  bool raw = false;
  const CLI::Option* count_option = nullptr;
  const CLI::Option* seed_option = nullptr;
  const CLI::Option* kind_option = nullptr;
  const CLI::Option* time_option = nullptr;
};

std::string planner_list() {
  std::string list;
  for (const std::string& n : bench_planner_names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

/// --planners A,B,...: each name once; an empty list or name is refused (E-CLI-19, E-CLI-23).
std::vector<std::string> parse_planner_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text + ",");
  std::string item;
  while (std::getline(s, item, ',')) {
    if (item.empty()) {
      throw InputError("--planners: an empty planner name in '" + text + "' (known: " + planner_list() + ")");
    }
    if (std::find(out.begin(), out.end(), item) != out.end()) {
      throw InputError("--planners: '" + item + "' is given twice in '" + text + "'; name each planner once");
    }
    out.push_back(item);
  }
  return out;
}

/// A bar redrawn in place on a terminal; on a pipe or file, one line per 10%.
void print_progress(const BenchProgress& p) {
  static const bool tty = isatty(STDERR_FILENO) != 0;
  constexpr int kWidth = 30;
  const int filled = p.total > 0 ? kWidth * p.done / p.total : kWidth;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  if (p.run && p.run->certification_failure) {
    std::fprintf(
        stderr, "\nbench: CERTIFICATION FAILURE: %s on %s (repeat %d) reported success, but %s; counted as a failure\n",
        p.run->planner.c_str(), p.scene->name.c_str(), p.run->repeat, p.run->failure_reason.c_str());
  }
  const int percent = p.total ? 100 * p.done / p.total : 100;
  if (!tty) {
    const int before = p.total ? 100 * (p.done - 1) / p.total : 0;
    if (p.done == 1 || p.done == p.total || percent / 10 != before / 10) {
      std::fprintf(stderr, "bench [%s] %3d%% %d/%d\n", bar.c_str(), percent, p.done, p.total);
    }
    return;
  }
  std::fprintf(stderr, "\rbench [%s] %3d%% %d/%d  %-12s %-20s", bar.c_str(), percent, p.done, p.total,
               p.run ? p.run->planner.c_str() : "", p.scene ? p.scene->name.c_str() : "");
  if (p.done == p.total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

int run(const Options& o) {
  BenchOptions bench;
  bench.pipeline.shorten = !o.raw;
  // Every output location is checked before the work (nothing written on bad input).
  check_output_folder(o.out);
  for (const char* f : {"bench.md", "bench.csv", "bench-runs.csv", "bench.json"}) check_output_file(o.out + "/" + f);
  if (o.planners) bench.planners = parse_planner_list(*o.planners);
  if (o.repeats < 1 || o.repeats > 10000) {
    throw InputError("--repeats: must be between 1 and 10000, got " + std::to_string(o.repeats));
  }
  bench.repeats = o.repeats;
  if (o.time_option->count() > 0) bench.time_limit_s = o.time_limit_s;
  for (const std::string& kv : o.settings) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set: expected KEY=VALUE, got '" + kv + "'");
    bench.settings.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  // Check every option before the (long) scene loading and runs.
  {
    BenchOptions probe = bench;
    (void)run_bench({}, probe);
  }
  std::vector<BenchScene> scenes;
  std::string source;
  if (!o.scenario_dir.empty()) {
    if (o.count_option->count() > 0 || o.seed_option->count() > 0 || o.kind_option->count() > 0) {
      throw InputError("--count, --seed and --kind choose generated scenes; they do not go with SCENARIO_DIR '" +
                       o.scenario_dir + "'");
    }
    scenes = load_bench_scenes(o.scenario_dir);
    source = "folder " + o.scenario_dir;
  } else {
    if (o.count < 1 || o.count > 100000) {
      throw InputError("--count: must be between 1 and 100000, got " + std::to_string(o.count));
    }
    std::vector<SceneKind> kinds;
    if (o.kind == "all") {
      kinds = all_scene_kinds();
    } else if (const auto k = parse_scene_kind(o.kind)) {
      kinds = {*k};
    } else {
      throw InputError("--kind: unknown kind '" + o.kind + "'");
    }
    scenes = generated_bench_scenes(o.count, o.seed, kinds);
    source = "generated, " + std::to_string(o.count) + " per kind (" + o.kind + "), seed " + std::to_string(o.seed) +
             " (the files: apfstar scenes --count " + std::to_string(o.count) + " --seed " + std::to_string(o.seed) +
             (o.kind == "all" ? "" : " --kind " + o.kind) + ")";
  }
  ensure_directory(o.out);
  if (!o.quiet) bench.progress = print_progress;
  BenchReport report = run_bench(scenes, bench);
  report.source = source;
  report.machine = machine_description();
  const std::string md = bench_markdown(report);
  write_file_atomically(o.out + "/bench.md", md);
  write_file_atomically(o.out + "/bench.csv", bench_csv(report));
  write_file_atomically(o.out + "/bench-runs.csv", bench_runs_csv(report));
  write_file_atomically(o.out + "/bench.json", bench_json(report).dump(2) + "\n");
  std::cout << md << "\nwrote " << o.out << "/bench.md, bench.csv, bench-runs.csv and bench.json\n";
  if (report.certification_failures > 0) {
    std::cerr << "bench: " << report.certification_failures
              << " planner successes FAILED re-certification (counted as failures; see bench.md)\n";
    return kExitNoPath;
  }
  return kExitDone;
}

}  // namespace

void add_bench(CLI::App& app, Action& action) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "bench",
      "Planners side by side on a folder of scenarios, or on generated scenes of every kind: per-kind "
      "success, times, path lengths, clearance, target error, the targets; writes DIR/bench.md, "
      "DIR/bench.csv, DIR/bench-runs.csv, DIR/bench.json (exit 1 if a success failed re-certification)");
  sub->add_option("scenario_dir", o->scenario_dir, "Folder of scenario files (default: generated scenes)")
      ->check(path_given());
  o->count_option = sub->add_option("--count", o->count, "Generated scenes per kind")->capture_default_str();
  o->seed_option =
      sub->add_option("--seed", o->seed, "Seed of the generated scenes")->capture_default_str()->check(whole_seed());
  o->kind_option = sub->add_option("--kind", o->kind, "Generated kind, or all")->capture_default_str();
  std::string names;
  for (const std::string& n : default_bench_planners()) names += (names.empty() ? "" : ",") + n;
  sub->add_option("--planners", o->planners,
                  "Comma-separated planners (default " + names + "; also prm, rrt-star, bit-star)");
  sub->add_option("--out", o->out, "Output folder")->capture_default_str()->check(path_given());
  sub->add_option("--repeats", o->repeats, "Runs of each planner on each scene (for timing)")->capture_default_str();
  o->time_option =
      sub->add_option("--time-limit-s", o->time_limit_s, "Time budget of every run (default: each scene's, 10 s)");
  sub->add_option("--set", o->settings, "KEY=VALUE planner setting for every run (repeatable)");
  sub->add_flag("--quiet", o->quiet, "No progress bar on stderr");
  sub->add_flag("--raw", o->raw,
                "Measure the planners' paths as found, not shortened and smoothed as `plan` reports them");
  sub->callback([o, &action] { action = [o] { return run(*o); }; });
}

}  // namespace apfstar::cli
