#include "apfstar/io/export.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "apfstar/core/error.hpp"
#include "apfstar/io/report_file.hpp"
#include "apfstar/kinematics/jacobian.hpp"
#include "apfstar/trajectory/blended_path.hpp"
#include "csv_table.hpp"
#include "yaml_fields.hpp"

namespace apfstar {
namespace {

constexpr const char* kFormatNames[] = {"rapid", "trajectory-csv", "trajectory-json"};
constexpr const char* kFileNames[] = {"program.mod", "trajectory.csv", "trajectory.json"};
constexpr std::size_t kMaxRows = 10'000'000;

std::string known_formats() { return "rapid, trajectory-csv, trajectory-json"; }

void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v == 0.0 ? 0.0 : v);  // shortest exact; no "-0"
  out.append(buf, r.ptr);
}

/// A JSON value's type as a message names it: "a string", "a number", ...
std::string json_type_name(const nlohmann::json& v) {
  if (v.is_string()) return "a string";
  if (v.is_number()) return "a number";
  if (v.is_null()) return "null";
  if (v.is_array()) return "a list";
  if (v.is_object()) return "an object";
  return std::string("a ") + v.type_name();
}

}  // namespace

const char* to_string(ExportFormat format) { return kFormatNames[static_cast<int>(format)]; }
const char* export_file_name(ExportFormat format) { return kFileNames[static_cast<int>(format)]; }

std::optional<ExportFormat> parse_export_format(const std::string& name) {
  for (int i = 0; i < 3; ++i) {
    if (name == kFormatNames[i]) return static_cast<ExportFormat>(i);
  }
  return std::nullopt;
}

std::vector<ExportFormat> parse_export_formats(const std::string& list, const std::string& option) {
  std::vector<ExportFormat> out;
  for (const std::string& raw : io::split(list, ',')) {
    const std::string name(io::trimmed(raw));
    if (name.empty()) throw InputError(option + ": empty format in '" + list + "' (formats: " + known_formats() + ")");
    const auto f = parse_export_format(name);
    if (!f) throw InputError(option + ": unknown format '" + name + "' (formats: " + known_formats() + ")");
    if (std::find(out.begin(), out.end(), *f) != out.end()) throw InputError(option + ": '" + name + "' given twice");
    out.push_back(*f);
  }
  return out;
}

// ---- Trajectory CSV.

std::string trajectory_csv(std::span<const TrajectoryState> samples) {
  std::string out = "t";
  for (const char* p : {"q", "v", "a"}) {
    for (int j = 1; j <= kDof; ++j) {
      out.push_back(',');
      out.append(p);
      out.push_back(static_cast<char>('0' + j));
    }
  }
  out += "\n";
  for (const TrajectoryState& s : samples) {
    append_number(out, s.time_s);
    for (const Joints* v : {&s.position_rad, &s.velocity_rad_s, &s.acceleration_rad_s2}) {
      for (int j = 0; j < kDof; ++j) {
        out.push_back(',');
        append_number(out, (*v)[j]);
      }
    }
    out.push_back('\n');
  }
  return out;
}

std::vector<TrajectoryState> read_trajectory_csv(const std::string& text, const std::string& name) {
  io::CsvTable table(text, {.file = name,
                            .header = std::string(io::trimmed(trajectory_csv({}))),
                            .header_prefix = false,
                            .trim = true,
                            .max_rows = kMaxRows});
  std::vector<TrajectoryState> out;
  while (table.next()) {
    const std::span<const double> v = table.row();
    TrajectoryState s;
    s.time_s = v[0];
    for (int j = 0; j < kDof; ++j) {
      s.position_rad[j] = v[1 + j];
      s.velocity_rad_s[j] = v[1 + kDof + j];
      s.acceleration_rad_s2[j] = v[1 + 2 * kDof + j];
    }
    if (!out.empty() && !(s.time_s > out.back().time_s))
      throw InputError(table.where() + ", column t: times must increase");
    out.push_back(s);
  }
  if (out.empty()) throw InputError(name + ": no samples");
  return out;
}

// ---- JointTrajectory JSON.

nlohmann::json joint_trajectory_json(std::span<const TrajectoryState> samples, const Robot& robot) {
  nlohmann::json j;
  j["header"] = {{"stamp", {{"sec", 0}, {"nanosec", 0}}}, {"frame_id", ""}};
  nlohmann::json names = nlohmann::json::array();
  for (const DhJoint& joint : robot.joints) names.push_back(joint.name);
  j["joint_names"] = names;
  nlohmann::json points = nlohmann::json::array();
  auto vec = [](const Joints& q) {
    nlohmann::json a = nlohmann::json::array();
    for (int i = 0; i < kDof; ++i) a.push_back(q[i]);
    return a;
  };
  for (const TrajectoryState& s : samples) {
    auto sec = static_cast<std::int64_t>(std::floor(s.time_s));
    auto nanosec = static_cast<std::int64_t>(std::llround((s.time_s - static_cast<double>(sec)) * 1e9));
    if (nanosec >= 1'000'000'000) {
      ++sec;
      nanosec -= 1'000'000'000;
    }
    points.push_back({{"positions", vec(s.position_rad)},
                      {"velocities", vec(s.velocity_rad_s)},
                      {"accelerations", vec(s.acceleration_rad_s2)},
                      {"effort", nlohmann::json::array()},
                      {"time_from_start", {{"sec", sec}, {"nanosec", nanosec}}}});
  }
  j["points"] = std::move(points);
  return j;
}

JointTrajectoryFile read_joint_trajectory_json(const std::string& text, const std::string& name) {
  nlohmann::json j;
  try {
    j = io::parse_json_unique_keys(text, name);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name + ": not JSON: " + e.what());
  }
  auto fail = [&](const std::string& key, const std::string& what) -> void {
    throw InputError(name + ": " + key + ": " + what);
  };
  if (!j.is_object()) fail("(top)", "expected an object");
  JointTrajectoryFile out;
  if (!j.contains("joint_names") || !j["joint_names"].is_array() || j["joint_names"].size() != kDof) {
    fail("joint_names", "expected 6 names");
  }
  for (const auto& n : j["joint_names"]) {
    if (!n.is_string()) fail("joint_names", "expected strings");
    out.joint_names.push_back(n.get<std::string>());
  }
  if (!j.contains("points") || !j["points"].is_array() || j["points"].empty())
    fail("points", "expected a non-empty list");
  if (j["points"].size() > kMaxRows) fail("points", "more than " + std::to_string(kMaxRows) + " points");
  for (std::size_t i = 0; i < j["points"].size(); ++i) {
    const auto& p = j["points"][i];
    const std::string where = "points[" + std::to_string(i) + "]";
    if (!p.is_object()) fail(where, "expected an object");
    TrajectoryState s;
    const std::pair<const char*, Joints*> fields[] = {
        {"positions", &s.position_rad}, {"velocities", &s.velocity_rad_s}, {"accelerations", &s.acceleration_rad_s2}};
    for (const auto& [key, target] : fields) {
      if (!p.contains(key) || !p[key].is_array() || p[key].size() != kDof)
        fail(where + "." + key, "expected 6 numbers");
      for (int k = 0; k < kDof; ++k) {
        const auto& v = p[key][static_cast<std::size_t>(k)];
        if (!v.is_number() || !std::isfinite(v.get<double>())) fail(where + "." + key, "expected finite numbers");
        (*target)[k] = v.get<double>();
      }
    }
    if (!p.contains("time_from_start") || !p["time_from_start"].is_object())
      fail(where + ".time_from_start", "missing");
    const auto& t = p["time_from_start"];
    if (!t.contains("sec") || !t["sec"].is_number_integer() || t["sec"].get<std::int64_t>() < 0) {
      fail(where + ".time_from_start.sec", "expected an integer >= 0");
    }
    if (!t.contains("nanosec") || !t["nanosec"].is_number_integer() || t["nanosec"].get<std::int64_t>() < 0 ||
        t["nanosec"].get<std::int64_t>() > 999'999'999) {
      fail(where + ".time_from_start.nanosec", "expected an integer in [0, 999999999]");
    }
    s.time_s = static_cast<double>(t["sec"].get<std::int64_t>()) +
               1e-9 * static_cast<double>(t["nanosec"].get<std::int64_t>());
    if (!out.points.empty() && !(s.time_s > out.points.back().time_s))
      fail(where + ".time_from_start", "times must increase");
    out.points.push_back(s);
  }
  return out;
}

// ---- All three.

ExportSource export_source(const Problem& problem, const PipelineResult& result, const std::string& scenario_file,
                           const std::string& report_file) {
  if (!result.trajectory) throw std::logic_error("export_source: the run has no trajectory");
  ExportSource source;
  source.model = problem.model.get();
  source.path = result.path;
  source.trajectory = result.trajectory->trajectory;
  source.timing = result.timing;
  source.clearance_m = result.timing.motion.margin_m;
  source.planner = result.planner.planner;
  source.scenario = scenario_file;
  source.report = report_file;
  return source;
}

std::string export_text(ExportFormat format, const ExportSource& source) {
  const std::vector<TrajectoryState> samples = source.trajectory.sample(source.timing.sample_rate_hz);
  const CollisionModel& model = *source.model;
  if (format == ExportFormat::kTrajectoryCsv) return trajectory_csv(samples);
  if (format == ExportFormat::kTrajectoryJson) return joint_trajectory_json(samples, model.robot()).dump(1) + "\n";
  // RAPID: the speed data's TCP speed is the timed trajectory's peak flange speed (Jacobian times
  // joint velocity at the samples).
  double peak_m_s = 0.0;
  for (const TrajectoryState& s : samples) {
    const Jacobian6 jac = flange_jacobian(model.kinematics(), model.kinematics().frames(s.position_rad));
    peak_m_s = std::max(peak_m_s, (jac.topRows<3>() * s.velocity_rad_s).norm());
  }
  RapidSettings rs;
  rs.zone = source.zone;
  rs.clearance_m = source.clearance_m;
  rs.v_tcp_mm_s = 1000.0 * peak_m_s;
  rs.stops = source.stops;
  rs.lines = source.lines;
  rs.tcp = source.tcp;
  RapidProgram program = rapid_program(model, source.path, rs);
  char buf[256];
  std::vector<std::string>& c = program.comments;
  c.push_back("Written by apfstar from " + (source.report.empty() ? std::string("a plan") : source.report) + ":");
  c.push_back("planner " + source.planner + ", scenario " + source.scenario + ", robot " + model.robot().name + ".");
  c.push_back("Joint targets in degrees, joint 1 first; 9E9: no external axis.");
  double min_clear = 1e300;
  for (std::size_t k = 1; k < program.targets.size(); ++k)
    min_clear = std::min(min_clear, program.targets[k].clearance_m);
  std::snprintf(buf, sizeof buf, "%zu targets decimated from the %d waypoints of the path: the straight joint",
                program.targets.size(), program.waypoints);
  c.push_back(buf);
  std::snprintf(buf, sizeof buf, "motion between consecutive targets, as written, is certified collision-free");
  c.push_back(buf);
  if (program.targets.size() > 1) {
    std::snprintf(buf, sizeof buf, "(kept clearance %.4f m; smallest met %.4f m).", source.clearance_m, min_clear);
    c.push_back(buf);
  }
  if (source.zone == "fine") {
    c.push_back("Every target is a fine point: the robot moves exactly along those motions.");
  } else {
    c.push_back("Fly-by zones round the corners; that rounding is the controller's, not certified");
    c.push_back("(a zone is at most a quarter of the local clearance and of the moves; 'export --zone");
    c.push_back("fine' stops at every target instead).");
  }
  c.push_back("The program first moves to the start (jt_0): run it with the robot at the start.");
  std::snprintf(buf, sizeof buf, "apfstar's timed trajectory: %.3f s at speed %g; v_apfstar: its peak flange speed.",
                source.trajectory.duration_s(), source.timing.speed_scale);
  c.push_back(buf);
  return rapid_module(program);
}

namespace {
/// A task report's `tcp` ({position, orientation}); identity when absent.
Frame tcp_of_report(const nlohmann::json& j, const std::string& file) {
  Frame tcp;
  if (!j.contains("tcp")) return tcp;
  const nlohmann::json& t = j["tcp"];
  const auto numbers = [&](const char* key, std::size_t count) {
    if (!t.is_object() || !t.contains(key) || !t[key].is_array() || t[key].size() != count) {
      throw InputError(file + ": tcp." + key + ": expected " + std::to_string(count) + " numbers");
    }
    std::vector<double> v;
    for (const auto& x : t[key]) {
      if (!x.is_number()) throw InputError(file + ": tcp." + key + ": expected numbers");
      v.push_back(x.get<double>());
    }
    return v;
  };
  const std::vector<double> p = numbers("position", 3), q = numbers("orientation", 4);
  tcp.origin_m = Vec3(p[0], p[1], p[2]);
  const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
  if (std::fabs(quat.norm() - 1.0) > 1e-6) throw InputError(file + ": tcp.orientation: not a unit quaternion");
  tcp.rotation = quat.normalized().toRotationMatrix();
  return tcp;
}
}  // namespace

PlanReport read_plan_report(const std::string& file) {
  const std::string text = io::read_text_file(file);
  nlohmann::json j;
  try {
    j = io::parse_json_unique_keys(text, file);
  } catch (const nlohmann::json::exception&) {
    throw InputError(file + ": not a report.json (not JSON)");
  }
  if (!j.is_object() || !j.contains("path") || !j.contains("success")) {
    throw InputError(file + ": not a report.json (expected an object with 'path' and 'success')");
  }
  if (!j["success"].is_boolean()) {
    throw InputError(file + ": success must be true or false, got " + json_type_name(j["success"]));
  }
  if (!j["success"].get<bool>()) {
    throw InputError(file + ": success is false: the plan did not reach the goal, nothing to export");
  }
  PlanReport r;
  r.path = read_path_file(file);
  r.timing = timing_settings_from_report(j, file);
  r.planner = j.contains("planner") && j["planner"].is_string() ? j["planner"].get<std::string>() : "";
  if (!j.contains("scenario") || !j["scenario"].is_string()) throw InputError(file + ": scenario: missing");
  r.scenario = j["scenario"].get<std::string>();
  if (j.contains("legs") && j["legs"].is_array()) {  // a task: its targets are fine, named targets
    for (std::size_t k = 0; k < j["legs"].size(); ++k) {
      const nlohmann::json& leg = j["legs"][k];
      if (!leg.is_object() || !leg.contains("end_index") || !leg["end_index"].is_number_integer()) {
        throw InputError(file + ": legs[" + std::to_string(k) + "].end_index: expected a whole number");
      }
      const std::string name = leg.contains("name") && leg["name"].is_string() ? leg["name"].get<std::string>() : "";
      r.stops.push_back({leg["end_index"].get<int>(), name});
      const int end = leg["end_index"].get<int>();
      if (leg.contains("approach_start_index") && leg["approach_start_index"].is_number_integer()) {
        r.lines.push_back({leg["approach_start_index"].get<int>(), end});
      }
      if (leg.contains("retreat_end_index") && leg["retreat_end_index"].is_number_integer()) {
        r.lines.push_back({end, leg["retreat_end_index"].get<int>()});
      }
    }
    r.tcp = tcp_of_report(j, file);
  }
  r.document = std::move(j);
  return r;
}

}  // namespace apfstar
