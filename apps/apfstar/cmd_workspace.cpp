// apfstar workspace: the Monte Carlo workspace (Table 2, Fig. 6).
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "apfstar/core/error.hpp"
#include "apfstar/io/atomic_file.hpp"
#include "apfstar/io/robot_file.hpp"
#include "apfstar/io/svg_figure.hpp"
#include "apfstar/kinematics/workspace.hpp"
#include "apfstar/viewer/view_page.hpp"
#include "cli.hpp"
#include "json_out.hpp"

namespace apfstar::cli {
namespace {

struct Options {
  std::string robot = "irb120";
  std::int64_t samples = 20000;
  std::uint64_t seed = 1;
  std::string out = ".";
  std::int64_t csv_max = 1'000'000;
  bool json = false;
  bool quiet = false;
  std::string view;  ///< --view FILE.html: the point cloud in the viewer (Fig. 6)
};

constexpr std::int64_t kMaxSamples = 2'000'000'000;
/// Points written to workspace.csv at most (about 37 bytes each: 370 MB).
constexpr std::int64_t kMaxCsvPoints = 10'000'000;

void append_number(std::string& line, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9);
  line.append(buf, r.ptr);
}

int run(const Options& o) {
  if (o.samples < 1 || o.samples > kMaxSamples) {
    throw InputError("--samples: must be between 1 and " + std::to_string(kMaxSamples) + ", got " +
                     std::to_string(o.samples));
  }
  if (o.csv_max < 0 || o.csv_max > kMaxCsvPoints) {
    throw InputError("--csv-max: must be between 0 and " + std::to_string(kMaxCsvPoints) + ", got " +
                     std::to_string(o.csv_max));
  }
  const Robot robot = load_robot(o.robot);
  if (!o.view.empty() && !view_page_available()) (void)render_workspace_html(robot, {}, 0);  // says why
  // Every output location is checked before the work (nothing written on bad input).
  const std::string csv_path = o.out + "/workspace.csv";
  const std::string svg_path = o.out + "/workspace.svg";
  check_output_folder(o.out);
  check_output_file(csv_path);
  check_output_file(svg_path);
  if (!o.view.empty()) check_output_file(o.view);
  ensure_directory(o.out);
  if (!o.view.empty()) {
    const std::filesystem::path parent = std::filesystem::path(o.view).parent_path();
    if (!parent.empty()) ensure_directory(parent.string());
  }
  // Keep an evenly strided subset for the CSV and the picture, so memory stays bounded.
  const std::int64_t csv_stride = o.csv_max == 0 ? 0 : (o.samples + o.csv_max - 1) / o.csv_max;
  const std::int64_t fig_stride = std::max<std::int64_t>(1, o.samples / 20000);
  const std::int64_t view_stride = std::max<std::int64_t>(1, o.samples / 100000);
  std::vector<Vec3> view_points;
  AtomicFile csv(csv_path);
  csv.stream() << "x,y,z\n";
  std::string line;
  Figure fig;
  fig.title = "Monte Carlo workspace of " + robot.name + " (" + std::to_string(o.samples) + " samples, seed " +
              std::to_string(o.seed) + ")";
  fig.layers.push_back({FigureLayer::Kind::kPoints, {}, "#1f77b4", "flange positions", 0.8});
  WorkspaceCallbacks cb;
  cb.on_point = [&](std::int64_t k, const Vec3& p) {
    if (csv_stride > 0 && k % csv_stride == 0) {
      line.clear();
      append_number(line, p.x());
      line.push_back(',');
      append_number(line, p.y());
      line.push_back(',');
      append_number(line, p.z());
      line.push_back('\n');
      csv.stream() << line;
    }
    if (k % fig_stride == 0) fig.layers[0].points_m.push_back(p);
    if (!o.view.empty() && k % view_stride == 0) view_points.push_back(p);
  };
  const bool show_progress = !o.quiet && o.samples >= 1'000'000;
  const auto t0 = std::chrono::steady_clock::now();
  cb.progress_every = std::max<std::int64_t>(1, o.samples / 100);
  if (show_progress) {
    cb.on_progress = [&](std::int64_t done) {
      std::fprintf(stderr, "\rworkspace: %lld / %lld samples (%.0f%%)", static_cast<long long>(done),
                   static_cast<long long>(o.samples),
                   100.0 * static_cast<double>(done) / static_cast<double>(o.samples));
      std::fflush(stderr);
    };
  }
  const WorkspaceBounds b = sample_workspace(robot, o.samples, o.seed, cb);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (show_progress) std::fprintf(stderr, "\n");
  csv.commit();
  write_file_atomically(svg_path, render_projections_svg(fig));
  if (!o.view.empty()) write_file_atomically(o.view, render_workspace_html(robot, view_points, o.samples));

  if (o.json) {
    nlohmann::json out;
    out["robot"] = robot.name;
    out["samples"] = b.samples;
    out["seed"] = o.seed;
    out["x"] = {b.min_m.x(), b.max_m.x()};
    out["y"] = {b.min_m.y(), b.max_m.y()};
    out["z"] = {b.min_m.z(), b.max_m.z()};
    out["max_reach_m"] = b.max_reach_m;
    out["time_s"] = seconds;
    out["points_csv"] = csv_path;
    out["figure_svg"] = svg_path;
    std::cout << out.dump(2) << "\n";
    return kExitDone;
  }
  std::printf("Monte Carlo workspace of %s: %lld samples, seed %llu, %.3f s\n", robot.name.c_str(),
              static_cast<long long>(b.samples), static_cast<unsigned long long>(o.seed), seconds);
  const bool paper = robot.name == "irb120";
  const char* paper_rows[3] = {"[-0.65, 0.65]", "[-0.65, 0.65]", "[-0.18, 0.94]"};
  std::printf("%-6s %-22s %s\n", "axis", "range (m)", paper ? "paper, Table 2 (m)" : "");
  for (int a = 0; a < 3; ++a) {
    char range[64];
    std::snprintf(range, sizeof range, "[%.3f, %.3f]", b.min_m[a], b.max_m[a]);
    std::printf("%-6s %-22s %s\n", a == 0 ? "x" : a == 1 ? "y" : "z", range, paper ? paper_rows[a] : "");
  }
  std::printf("largest distance from the shoulder: %.3f m\n", b.max_reach_m);
  std::printf("wrote %s and %s\n", csv_path.c_str(), svg_path.c_str());
  if (!o.view.empty()) std::printf("wrote %s\n", o.view.c_str());
  return kExitDone;
}

}  // namespace

void add_workspace(CLI::App& app, Action& action) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("workspace",
                                     "Monte Carlo workspace: x/y/z ranges beside the paper's Table 2; writes "
                                     "DIR/workspace.csv (points) and DIR/workspace.svg (three projections)");
  sub->add_option("--robot", o->robot, "Built-in robot name or robot file (YAML, or URDF: *.urdf)")
      ->capture_default_str()
      ->check(path_given());
  sub->add_option("--samples", o->samples, "Number of random configurations")->capture_default_str();
  sub->add_option("--seed", o->seed, "Seed of the random generator")->capture_default_str()->check(whole_seed());
  sub->add_option("--out", o->out, "Output folder")->capture_default_str()->check(path_given());
  sub->add_option("--csv-max", o->csv_max, "Write at most this many points to the CSV (an even subset beyond; 0: none)")
      ->capture_default_str();
  sub->add_flag("--json", o->json, "Print JSON: samples, x, y, z (each [min, max])");
  sub->add_flag("--quiet", o->quiet, "No progress on stderr");
  sub->add_option("--view", o->view, "Also write the point cloud as a 3D page (docs/viewer.md)")->check(path_given());
  sub->callback([o, &action] { action = [o] { return run(*o); }; });
}

}  // namespace apfstar::cli
