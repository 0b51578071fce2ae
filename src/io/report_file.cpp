#include "apfstar/io/report_file.hpp"

#include <charconv>
#include <climits>
#include <cmath>
#include <filesystem>
#include <span>

#include "apfstar/core/error.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "csv_table.hpp"
#include "yaml_fields.hpp"

namespace apfstar {
namespace {

constexpr std::size_t kMaxPathRows = 5'000'000;

nlohmann::json joints_json(const Joints& q) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < kDof; ++i) a.push_back(q[i]);
  return a;
}

/// JSON has no infinity: an unbounded clearance (no obstacles) is written as null.
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

/// A path and its measurements, as both the report's top level and its `raw` block give them.
void put_path(nlohmann::json& j, const PathMetrics& m, std::span<const Joints> path) {
  j["path_length_m"] = m.path_length_m;
  j["joint_path_length_rad"] = m.joint_path_length_rad;
  j["target_error_m"] = m.target_error_m;
  j["min_clearance_m"] = finite_or_null(m.min_clearance_m);
  j["waypoints"] = m.waypoints;
  nlohmann::json rows = nlohmann::json::array();
  for (const Joints& q : path) rows.push_back(joints_json(q));
  j["path"] = std::move(rows);
}

std::vector<Joints> read_csv(const std::string& text, const std::string& file) {
  io::CsvTable table(text, {.file = file,
                            .header = "q1,q2,q3,q4,q5,q6",
                            .header_prefix = true,  // path.csv has always allowed more after q6
                            .trim = false,
                            .max_rows = kMaxPathRows});
  std::vector<Joints> path;
  while (table.next()) path.push_back(Eigen::Map<const Joints>(table.row().data()));
  if (path.empty()) throw InputError(file + ": the path has no rows");
  return path;
}

std::vector<Joints> read_report(const std::string& text, const std::string& file) {
  const io::Field root = io::parse_yaml_text(text, file);
  const io::Field p = root["path"];
  const std::size_t n = p.size();
  if (n == 0) p.fail("the path is empty");
  if (n > kMaxPathRows) p.fail("more than " + std::to_string(kMaxPathRows) + " waypoints");
  std::vector<Joints> path;
  path.reserve(n);
  for (std::size_t i = 0; i < n; ++i) path.push_back(p.at(i).vector<kDof>());
  return path;
}

}  // namespace

nlohmann::json report_json(const Problem& problem, const PlanResult& result, const PathMetrics& metrics,
                           const std::string& scenario_file) {
  nlohmann::json r;
  r["success"] = result.success() && metrics.collision_free;
  r["status"] = to_string(result.status);
  r["planner"] = result.planner;
  r["scenario"] = scenario_file;
  r["message"] = result.message;
  r["start_joints"] = joints_json(problem.start);
  r["goal_joints"] = joints_json(problem.goal);
  r["goal_position"] = {problem.goal_position_m.x(), problem.goal_position_m.y(), problem.goal_position_m.z()};
  r["iterations"] = result.iterations;
  r["local_minima"] = result.local_minima;
  r["astar_escapes"] = result.astar_escapes;
  r["planning_time_s"] = result.planning_time_s;
  r["raw_path_length_m"] = metrics.path_length_m;
  put_path(r, metrics, result.path);
  return r;
}

nlohmann::json report_json(const Problem& problem, const PipelineResult& result, const std::string& scenario_file) {
  nlohmann::json r = report_json(problem, result.planner, result.raw, scenario_file);
  nlohmann::json raw;
  put_path(raw, result.raw, result.planner.path);
  raw["collision_free"] = result.raw.collision_free;
  r["raw"] = std::move(raw);
  r["success"] = result.success();
  put_path(r, result.metrics, result.path);
  const ShorteningOutcome& sh = result.shortening;
  if (sh.applied) {
    r["shortening"] = {{"applied", true},
                       {"time_s", result.times.shortening_s},
                       {"shortcut_attempts", sh.shortcut_attempts},
                       {"seed", sh.seed},
                       {"random_shortcuts", sh.random_shortcuts},
                       {"greedy_shortcuts", sh.greedy_shortcuts},
                       {"smoothing_deviation_deg", sh.smoothing_deviation_deg},
                       {"smoothed_corners", sh.smoothed_corners},
                       {"kept_corners", sh.kept_corners},
                       {"clearance_kept_m", sh.clearance_kept_m}};
  } else {
    r["shortening"] = {{"applied", false}, {"reason", sh.reason}};
  }
  r["stage_times_s"] = {{"planning", result.times.planning_s},
                        {"measuring", result.times.measuring_s},
                        {"shortening", result.times.shortening_s},
                        {"trajectory", result.times.trajectory_s}};
  if (result.trajectory) {
    const TimedPath& timed = *result.trajectory;
    const TimingSettings& settings = result.timing;
    const Trajectory& tr = timed.trajectory;
    r["trajectory_duration_s"] = tr.duration_s();
    nlohmann::json t;
    t["duration_s"] = tr.duration_s();
    t["speed_scale"] = settings.speed_scale;
    t["sample_rate_hz"] = settings.sample_rate_hz;
    t["samples"] = tr.sample(settings.sample_rate_hz).size();
    t["blend_deviation_deg"] = rad_to_deg(settings.blend_deviation_rad);
    t["blend_deviation_rad"] = settings.blend_deviation_rad;  // exact, for export
    t["blend_clearance_m"] = settings.motion.margin_m;
    t["max_blend_deviation_deg"] = rad_to_deg(timed.max_deviation_rad);
    t["blended_corners"] = timed.blended_corners;
    t["stopped_corners"] = timed.stopped_corners;
    t["max_velocity_rad_s"] = joints_json(result.limits.velocity_rad_s);
    t["max_acceleration_rad_s2"] = joints_json(result.limits.acceleration_rad_s2);
    t["time_s"] = result.times.trajectory_s;
    r["trajectory"] = std::move(t);
  }
  return r;
}

TimingSettings timing_settings_from_report(const nlohmann::json& report, const std::string& file) {
  if (!report.is_object() || !report.contains("trajectory") || !report["trajectory"].is_object()) {
    throw InputError(file +
                     ": no 'trajectory' object (the plan did not reach the goal, or the report "
                     "predates trajectories)");
  }
  const nlohmann::json& t = report["trajectory"];
  auto number = [&](const char* key, double lo, double hi) {
    if (!t.contains(key) || !t[key].is_number())
      throw InputError(file + ": trajectory." + key + ": missing or not a number");
    const double v = t[key].get<double>();
    if (!(v >= lo && v <= hi)) {
      throw InputError(file + ": trajectory." + key + ": " + std::to_string(v) + " is outside [" + std::to_string(lo) +
                       ", " + std::to_string(hi) + "]");
    }
    return v;
  };
  TimingSettings s;
  s.speed_scale = number("speed_scale", 1e-3, 1.0);
  s.sample_rate_hz = number("sample_rate_hz", 1.0, 1e5);
  s.blend_deviation_rad = number("blend_deviation_rad", 0.0, deg_to_rad(90.0));
  s.motion.margin_m = number("blend_clearance_m", 0.0, 1.0);
  return s;
}

void add_scenario_sources(nlohmann::json& report, const Scenario& scenario,
                          const std::vector<SettingOverride>& overrides) {
  nlohmann::json files = nlohmann::json::array();
  for (const SourceFile& f : scenario.sources) files.push_back({{"file", f.file}, {"text", f.text}});
  report["scenario_sources"] = std::move(files);
  nlohmann::json settings = nlohmann::json::array();
  for (const SettingOverride& o : overrides) settings.push_back({{"key", o.key}, {"value", o.value}});
  report["scenario_settings"] = std::move(settings);
}

Scenario scenario_of_report(const nlohmann::json& report, const std::string& report_file) {
  namespace fs = std::filesystem;
  const auto text_at = [&](const nlohmann::json& j, const char* key, const std::string& where) {
    if (!j.is_object() || !j.contains(key) || !j[key].is_string()) {
      throw InputError(report_file + ": " + where + "." + key + ": expected a string");
    }
    return j[key].get<std::string>();
  };
  if (report.is_object() && report.contains("scenario_sources")) {
    const nlohmann::json& files = report["scenario_sources"];
    if (!files.is_array() || files.empty()) {
      throw InputError(report_file + ": scenario_sources: expected a list of {file, text}");
    }
    std::vector<SourceFile> sources;
    for (std::size_t i = 0; i < files.size(); ++i) {
      const std::string where = "scenario_sources[" + std::to_string(i) + "]";
      sources.push_back({text_at(files[i], "file", where), text_at(files[i], "text", where)});
    }
    Scenario s;
    try {
      s = parse_scenario_sources(sources);
    } catch (const InputError& e) {
      throw InputError(report_file + ": the embedded scenario: " + e.what());
    }
    if (report.contains("scenario_settings")) {
      const nlohmann::json& settings = report["scenario_settings"];
      if (!settings.is_array()) throw InputError(report_file + ": scenario_settings: expected a list of {key, value}");
      for (std::size_t i = 0; i < settings.size(); ++i) {
        const std::string where = "scenario_settings[" + std::to_string(i) + "]";
        apply_planner_setting(s.planner, text_at(settings[i], "key", where), text_at(settings[i], "value", where),
                              report_file + ": " + where);
      }
    }
    return s;
  }
  // A report from before the embedded sources: the file it names.
  const std::string named = text_at(report, "scenario", "(top level)");
  // A name no file can have would make the file system's calls throw: say so instead.
  for (const fs::path& part : fs::path(named)) {
    if (const std::size_t n = part.string().size(); n > NAME_MAX) {
      throw InputError(report_file + ": scenario: '" + named + "': a file name of " + std::to_string(n) +
                       " bytes, more than the " + std::to_string(NAME_MAX) +
                       " a file name can have on this system; give --scenario FILE");
    }
  }
  std::string file = named;
  std::error_code ec;
  if (!fs::path(named).is_absolute() && !fs::exists(named, ec)) {
    const fs::path beside = fs::path(report_file).parent_path() / named;
    if (fs::exists(beside, ec)) file = beside.string();
  }
  try {
    return load_scenario(file);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (the report's scenario; give it with --scenario)");
  }
}

std::optional<nlohmann::json> parse_report_json(const std::string& text, const std::string& file) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '{') return std::nullopt;
  nlohmann::json j;
  try {
    j = io::parse_json_unique_keys(text, file);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // not JSON: YAML in flow style, say (the caller reads it as such)
  }
  if (!j.is_object() || !j.contains("path")) return std::nullopt;
  return j;
}

Scenario load_scenario_or_report(const std::string& file) {
  const std::string text = io::read_text_file(file);
  if (const auto report = parse_report_json(text, file)) return scenario_of_report(*report, file);
  return parse_scenario_text(text, file);
}

std::string path_csv(const std::vector<Joints>& path) {
  std::string out = "q1,q2,q3,q4,q5,q6\n";
  char buf[32];
  for (const Joints& q : path) {
    for (int i = 0; i < kDof; ++i) {
      const auto r = std::to_chars(buf, buf + sizeof buf, q[i]);  // shortest exact round trip
      out.append(buf, r.ptr);
      out.push_back(i + 1 < kDof ? ',' : '\n');
    }
  }
  return out;
}

std::vector<Joints> read_path_file(const std::string& file) {
  const std::string text = io::read_text_file(file);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') return read_report(text, file);
  return read_csv(text, file);
}

}  // namespace apfstar
