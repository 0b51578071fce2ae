// apfstar view: the digital twin page (docs/viewer.md) of a scenario and zero or more reports,
// and optionally the static figures of the same paths (path_figure.hpp).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apfstar/core/error.hpp"
#include "apfstar/io/atomic_file.hpp"
#include "apfstar/io/path_figure.hpp"
#include "apfstar/io/view_page.hpp"
#include "cli.hpp"

namespace apfstar::cli {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::vector<std::string> inputs;
  std::string scenario;
  std::string out = "view.html";
  std::string title;
  std::vector<std::string> labels;
  std::string figures;
};

enum class Kind { kReport, kPathCsv, kScenario };

std::string read_text(const std::string& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw InputError(file + ": is a folder, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot read the file (does it exist?)");
  // The readers' limit (src/io/yaml_fields.hpp, docs/errors.md E-LIM-01), checked before reading.
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{64} << 20;
  if (const std::uintmax_t size = fs::file_size(file, ec); !ec && size > kMaxBytes) {
    throw InputError(file + ": the file is " + std::to_string(size >> 20) +
                     " MiB, more than the limit of 64 MiB for an input file");
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A report is a JSON object with a `path`; a path.csv starts with its header; else a scenario.
Kind classify(const std::string& file) {
  const std::string text = read_text(file);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw InputError(file + ": the file is empty");
  if (text.compare(first, 3, "q1,") == 0) return Kind::kPathCsv;
  if (text[first] == '{') {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("path")) return Kind::kReport;
  }
  return Kind::kScenario;
}

/// The report's `scenario` as a file: as written (relative to the current folder), else relative
/// to the report's own folder.
std::string scenario_of_report(const ViewPath& v) {
  if (v.scenario.empty()) return {};
  require_name_fits(v.scenario, v.source + ": scenario", "; give --scenario FILE");
  const fs::path p(v.scenario);
  std::error_code ec;
  if (p.is_absolute() || fs::exists(p, ec)) return p.string();
  const fs::path beside = fs::path(v.source).parent_path() / p;
  if (fs::exists(beside, ec)) return beside.string();
  throw InputError(v.source + ": scenario: '" + v.scenario +
                   "' not found (neither from here nor beside the report); give --scenario FILE");
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return a == b || fs::equivalent(a, b, ec);
}

int run(const Options& o) {
  // Every output location is checked before the work (nothing written on bad input).
  check_output_file(o.out);
  if (!o.figures.empty()) {
    check_output_folder(o.figures);
    const std::string base = o.figures + "/" + fs::path(o.out).stem().string();
    for (const char* f : {"-projections.svg", "-joints.svg", "-projections.png", "-joints.png"}) {
      check_output_file(base + f);
    }
  }
  std::string scenario_file = o.scenario;
  std::vector<ViewPath> paths;
  for (const std::string& in : o.inputs) {
    const Kind k = classify(in);
    if (k == Kind::kScenario) {
      if (!scenario_file.empty() && !same_file(scenario_file, in)) {
        throw InputError(in + ": a second scenario (already " + scenario_file + "); give one scenario only");
      }
      scenario_file = in;
    } else {
      paths.push_back(read_view_path(in));
      if (k == Kind::kPathCsv) paths.back().label = fs::path(in).filename().string();
    }
  }
  if (scenario_file.empty()) {
    std::string from;
    for (const ViewPath& v : paths) {
      const std::string s = scenario_of_report(v);
      if (s.empty()) continue;
      if (scenario_file.empty()) {
        scenario_file = s;
        from = v.source;
      } else if (!same_file(scenario_file, s)) {
        throw InputError("the reports name different scenarios: " + scenario_file + " (" + from + ") and " + s +
                         " (" + v.source + "); choose one with --scenario FILE");
      }
    }
    if (scenario_file.empty()) {
      throw InputError(paths.empty() ? "view: give a scenario or at least one report"
                                     : paths.front().source + ": names no scenario; give --scenario FILE");
    }
  }
  if (o.labels.size() > paths.size()) {
    throw InputError("--label: " + std::to_string(o.labels.size()) + " labels for " + std::to_string(paths.size()) +
                     " paths");
  }
  for (std::size_t i = 0; i < o.labels.size(); ++i) paths[i].label = o.labels[i];
  // Default labels: the planner, and the file where two paths share a planner.
  for (std::size_t i = o.labels.size(); i < paths.size(); ++i) {
    if (!paths[i].label.empty()) continue;
    int same = 0;
    for (const ViewPath& v : paths) same += v.planner == paths[i].planner ? 1 : 0;
    paths[i].label = paths[i].planner.empty() ? fs::path(paths[i].source).filename().string()
                     : same > 1              ? paths[i].planner + " (" + paths[i].source + ")"
                                             : paths[i].planner;
  }
  const Scenario scenario = load_scenario(scenario_file);
  ViewOptions vo;
  vo.title = o.title;
  const std::string html = render_view_html(scenario, paths, vo);
  std::vector<std::string> figures;
  if (!o.figures.empty()) {
    PathFigureOptions fo;
    fo.title = o.title;
    fo.name = fs::path(o.out).stem().string();
    figures = write_path_figures(o.figures, scenario, paths, fo);
  }
  const fs::path parent = fs::path(o.out).parent_path();
  if (!parent.empty()) ensure_directory(parent.string());
  write_file_atomically(o.out, html);
  std::size_t waypoints = 0;
  for (const ViewPath& v : paths) waypoints += v.path.size();
  std::cout << "wrote " << o.out << " (" << (html.size() + 1023) / 1024 << " KiB): " << scenario_file << ", "
            << paths.size() << (paths.size() == 1 ? " path, " : " paths, ") << waypoints << " waypoints\n";
  for (const std::string& f : figures) std::cout << "wrote " << f << "\n";
  return kExitDone;
}

}  // namespace

void add_view(CLI::App& app, Action& action) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "view", "A self-contained 3D page (open it in a browser, works offline) of a scenario and the paths of "
              "reports, overlaid each in its own color; see docs/viewer.md");
  sub->add_option("inputs", o->inputs,
                  "report.json files (each names its scenario), path.csv files, and/or one scenario file")
      ->required()
      ->check(path_given());
  sub->add_option("--scenario", o->scenario, "The scenario (default: the one the reports name)")
      ->check(path_given());
  sub->add_option("--out", o->out, "The HTML file to write")->capture_default_str()->check(path_given());
  sub->add_option("--title", o->title, "Page title (default: the scenario's description)");
  sub->add_option("--label", o->labels, "Legend label of each report, in order (repeatable)");
  sub->add_option("--figures", o->figures,
                  "Also write static figures to this folder: OUT-projections.svg, OUT-joints.svg (and PNGs "
                  "where rsvg-convert is installed)")
      ->check(path_given());
  sub->callback([o, &action] { action = [o] { return run(*o); }; });
}

}  // namespace apfstar::cli
