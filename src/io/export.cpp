#include "apfstar/io/export.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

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
/// What the RAPID targets' motions may give up of the path's clearance (m): far more than the
/// decimal rounding of the targets can take away.
constexpr double kRoundingAllowanceM = 1e-4;

std::string known_formats() { return "rapid, trajectory-csv, trajectory-json"; }

void append_number(std::string& out, double v) {
  char buf[32];
  const auto r =
      std::to_chars(buf, buf + sizeof buf, v == 0.0 ? 0.0 : v);  // shortest exact; no "-0"
  out.append(buf, r.ptr);
}

std::string trim(const std::string& s) { return std::string(io::trimmed(s)); }

/// A JSON value's type as a message names it: "a string", "a number", ...
std::string json_type_name(const nlohmann::json& v) {
  if (v.is_string()) return "a string";
  if (v.is_number()) return "a number";
  if (v.is_null()) return "null";
  if (v.is_array()) return "a list";
  if (v.is_object()) return "an object";
  return std::string("a ") + v.type_name();
}

/// The joint value in degrees as written: fixed decimals, no negative zero.
std::string degrees_text(double q_rad, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, rad_to_deg(q_rad));
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  for (;;) {
    const auto next = s.find(sep, pos);
    out.push_back(s.substr(pos, next == std::string::npos ? std::string::npos : next - pos));
    if (next == std::string::npos) return out;
    pos = next + 1;
  }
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
  for (const std::string& raw : split(list, ',')) {
    const std::string name = trim(raw);
    if (name.empty())
      throw InputError(option + ": empty format in '" + list + "' (formats: " + known_formats() +
                       ")");
    const auto f = parse_export_format(name);
    if (!f)
      throw InputError(option + ": unknown format '" + name + "' (formats: " + known_formats() +
                       ")");
    if (std::find(out.begin(), out.end(), *f) != out.end())
      throw InputError(option + ": '" + name + "' given twice");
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
                            .header = trim(trajectory_csv({})),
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
    auto nanosec =
        static_cast<std::int64_t>(std::llround((s.time_s - static_cast<double>(sec)) * 1e9));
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
  if (!j.contains("joint_names") || !j["joint_names"].is_array() ||
      j["joint_names"].size() != kDof) {
    fail("joint_names", "expected 6 names");
  }
  for (const auto& n : j["joint_names"]) {
    if (!n.is_string()) fail("joint_names", "expected strings");
    out.joint_names.push_back(n.get<std::string>());
  }
  if (!j.contains("points") || !j["points"].is_array() || j["points"].empty())
    fail("points", "expected a non-empty list");
  if (j["points"].size() > kMaxRows)
    fail("points", "more than " + std::to_string(kMaxRows) + " points");
  for (std::size_t i = 0; i < j["points"].size(); ++i) {
    const auto& p = j["points"][i];
    const std::string where = "points[" + std::to_string(i) + "]";
    if (!p.is_object()) fail(where, "expected an object");
    TrajectoryState s;
    const std::pair<const char*, Joints*> fields[] = {{"positions", &s.position_rad},
                                                      {"velocities", &s.velocity_rad_s},
                                                      {"accelerations", &s.acceleration_rad_s2}};
    for (const auto& [key, target] : fields) {
      if (!p.contains(key) || !p[key].is_array() || p[key].size() != kDof)
        fail(where + "." + key, "expected 6 numbers");
      for (int k = 0; k < kDof; ++k) {
        const auto& v = p[key][static_cast<std::size_t>(k)];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          fail(where + "." + key, "expected finite numbers");
        (*target)[k] = v.get<double>();
      }
    }
    if (!p.contains("time_from_start") || !p["time_from_start"].is_object())
      fail(where + ".time_from_start", "missing");
    const auto& t = p["time_from_start"];
    if (!t.contains("sec") || !t["sec"].is_number_integer() || t["sec"].get<std::int64_t>() < 0) {
      fail(where + ".time_from_start.sec", "expected an integer >= 0");
    }
    if (!t.contains("nanosec") || !t["nanosec"].is_number_integer() ||
        t["nanosec"].get<std::int64_t>() < 0 || t["nanosec"].get<std::int64_t>() > 999'999'999) {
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

// ---- RAPID.

const std::vector<RapidZone>& rapid_zones() {
  static const std::vector<RapidZone> zones = {
      {"z0", 0.3}, {"z1", 1},     {"z5", 5},     {"z10", 10},  {"z15", 15},
      {"z20", 20}, {"z30", 30},   {"z40", 40},   {"z50", 50},  {"z60", 60},
      {"z80", 80}, {"z100", 100}, {"z150", 150}, {"z200", 200}};
  return zones;
}

double rapid_rounded_rad(double q_rad, int decimals) {
  return deg_to_rad(std::strtod(degrees_text(q_rad, decimals).c_str(), nullptr));
}

RapidProgram rapid_program(const CollisionModel& model, std::span<const Joints> path,
                           const RapidSettings& settings) {
  if (path.empty()) throw InputError("rapid: the path is empty");
  const bool named_zone = std::any_of(rapid_zones().begin(), rapid_zones().end(),
                                      [&](const RapidZone& z) { return settings.zone == z.name; });
  if (settings.zone != "auto" && settings.zone != "fine" && !named_zone) {
    throw InputError("rapid: unknown zone '" + settings.zone +
                     "' (auto, fine, z0, z1, z5, ..., z200)");
  }
  const std::size_t n = path.size();
  std::vector<Joints> rounded(n);
  double rounding_rad = 0.0;  // RAPID's num is single precision: 2^-24 of each value
  for (std::size_t k = 0; k < n; ++k) {
    for (int j = 0; j < kDof; ++j) rounded[k][j] = rapid_rounded_rad(path[k][j], settings.decimals);
    rounding_rad = std::max(rounding_rad, rounded[k].cwiseAbs().norm() * 0x1.0p-24);
  }
  MotionCheckSettings checks;
  // The path keeps clearance_m; its waypoints rounded to the written decimals move by at most
  // 0.5e-4 deg per joint (~4e-6 m at the links), so the motions between rounded targets are asked
  // for clearance_m less 0.1 mm (or none), plus the single-precision rounding and 2e-5 m.
  checks.margin_m = std::max(0.0, settings.clearance_m - kRoundingAllowanceM) + 2e-5 +
                    rounding_rad * closing_rate_m_per_rad(model);
  RapidProgram p;
  p.module_name = settings.module_name;
  p.v_tcp_mm_s = settings.v_tcp_mm_s;
  p.comments = settings.comments;
  p.waypoints = static_cast<int>(n);
  p.targets.push_back({rounded[0], "fine", 0, 0.0});
  {
    const SegmentCheck c = check_segment(model, rounded[0], rounded[0], checks);
    if (!c.collision_free)
      throw InputError(
          "rapid: the rounded start configuration is within the rounding margin of an obstacle");
    p.targets[0].clearance_m = c.min_clearance_m;
  }
  std::size_t i = 0;
  while (i + 1 < n) {
    bool found = false;
    for (std::size_t j = n - 1; j > i; --j) {
      if (rounded[j] == rounded[i] && j + 1 < n) continue;
      const SegmentCheck c = check_segment(model, rounded[i], rounded[j], checks);
      if (!c.collision_free) continue;
      p.targets.push_back({rounded[j], "fine", static_cast<int>(j), c.min_clearance_m});
      i = j;
      found = true;
      break;
    }
    if (!found) {
      throw InputError("rapid: the motion from waypoint " + std::to_string(i) + " to " +
                       std::to_string(i + 1) + ", rounded to " + std::to_string(settings.decimals) +
                       " decimals of a degree, is not certified with the clearance to keep (" +
                       std::to_string(checks.margin_m) + " m)");
    }
  }
  // Zones of the fly-by targets.
  const ForwardKinematics& fk = model.kinematics();
  for (std::size_t k = 1; k + 1 < p.targets.size(); ++k) {
    if (settings.zone != "auto") {
      p.targets[k].zone = settings.zone;
      continue;
    }
    const double clear_mm =
        1000.0 * std::min(p.targets[k].clearance_m, p.targets[k + 1].clearance_m);
    const Vec3 a = fk.flange_position(p.targets[k - 1].joints_rad),
               b = fk.flange_position(p.targets[k].joints_rad);
    const Vec3 c = fk.flange_position(p.targets[k + 1].joints_rad);
    const double move_mm = 1000.0 * std::min((b - a).norm(), (c - b).norm());
    const double limit = 0.25 * std::min(clear_mm, move_mm);
    std::string zone = "fine";
    for (const RapidZone& z : rapid_zones()) {
      if (z.radius_mm <= limit) zone = z.name;
    }
    p.targets[k].zone = zone;
  }
  return p;
}

std::string rapid_module(const RapidProgram& program, int decimals) {
  std::ostringstream out;
  out << "MODULE " << program.module_name << "\n";
  for (const std::string& c : program.comments)
    out << "    !" << (c.empty() ? "" : " ") << c << "\n";
  char v[32];
  std::snprintf(v, sizeof v, "%.0f", std::max(1.0, std::ceil(program.v_tcp_mm_s)));
  out << "    CONST speeddata v_apfstar := [" << v << ",500,5000,1000];\n";
  const int width = program.targets.size() > 10 ? (program.targets.size() > 100 ? 3 : 2) : 1;
  auto target_name = [&](std::size_t k) {
    char b[32];
    std::snprintf(b, sizeof b, "jt_%0*zu", width, k);
    return std::string(b);
  };
  for (std::size_t k = 0; k < program.targets.size(); ++k) {
    const RapidTarget& t = program.targets[k];
    out << "    CONST jointtarget " << target_name(k) << " := [[";
    for (int j = 0; j < kDof; ++j) out << (j ? "," : "") << degrees_text(t.joints_rad[j], decimals);
    char note[96];
    std::snprintf(note, sizeof note, "waypoint %d, clearance %.4f m", t.waypoint, t.clearance_m);
    out << "],[9E9,9E9,9E9,9E9,9E9,9E9]]; ! "
        << (k == 0                            ? "start, "
            : k + 1 == program.targets.size() ? "goal, "
                                              : "")
        << note << "\n";
  }
  out << "\n    PROC main()\n";
  for (std::size_t k = 0; k < program.targets.size(); ++k) {
    out << "        MoveAbsJ " << target_name(k) << "\\NoEOffs, v_apfstar, "
        << program.targets[k].zone << ", tool0;\n";
  }
  out << "    ENDPROC\nENDMODULE\n";
  return out.str();
}

RapidModuleFile read_rapid_module(const std::string& text, const std::string& name) {
  RapidModuleFile out;
  std::map<std::string, Joints> targets;
  std::vector<std::string> speeds{"v_apfstar"};
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  enum class State {
    kBeforeModule,
    kModule,
    kMain,
    kAfterMain,
    kEnded
  } state = State::kBeforeModule;
  auto fail = [&](const std::string& what) -> void {
    throw InputError(name + ": line " + std::to_string(line_no) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    const auto bang = line.find('!');
    const std::string code = trim(bang == std::string::npos ? line : line.substr(0, bang));
    if (code.empty()) continue;
    if (state == State::kEnded) fail("text after ENDMODULE");
    if (state == State::kBeforeModule) {
      if (code.rfind("MODULE ", 0) != 0) fail("expected 'MODULE name'");
      out.module_name = trim(code.substr(7));
      state = State::kModule;
      continue;
    }
    if (code == "ENDMODULE") {
      if (state == State::kMain) fail("ENDMODULE inside PROC main");
      state = State::kEnded;
      continue;
    }
    if (state == State::kModule || state == State::kAfterMain) {
      if (code == "PROC main()") {
        state = State::kMain;
        continue;
      }
      if (code.rfind("CONST speeddata ", 0) == 0) {
        const auto eq = code.find(":=");
        if (eq == std::string::npos) fail("expected 'CONST speeddata name := [...];'");
        speeds.push_back(trim(code.substr(16, eq - 16)));
        continue;
      }
      if (code.rfind("CONST jointtarget ", 0) == 0) {
        const auto eq = code.find(":=");
        if (eq == std::string::npos || code.back() != ';')
          fail("expected 'CONST jointtarget name := [[...],[...]];'");
        const std::string id = trim(code.substr(18, eq - 18));
        std::string value = trim(code.substr(eq + 2));
        value.pop_back();  // ';'
        value = trim(value);
        if (value.size() < 4 || value.rfind("[[", 0) != 0 ||
            value.substr(value.size() - 2) != "]]") {
          fail("expected [[6 joint values],[6 external axes]]");
        }
        const auto mid = value.find("],[");
        if (mid == std::string::npos) fail("expected [[6 joint values],[6 external axes]]");
        const std::vector<std::string> joints = split(value.substr(2, mid - 2), ',');
        const std::vector<std::string> ext =
            split(value.substr(mid + 3, value.size() - 2 - (mid + 3)), ',');
        if (joints.size() != kDof) fail("jointtarget " + id + ": expected 6 joint values");
        if (ext.size() != kDof) fail("jointtarget " + id + ": expected 6 external axis values");
        Joints q;
        for (int j = 0; j < kDof; ++j) {
          double deg = 0;
          if (!io::parse_finite(trim(joints[static_cast<std::size_t>(j)]), deg))
            fail("jointtarget " + id + ": '" + joints[static_cast<std::size_t>(j)] +
                 "' is not a number");
          q[j] = deg_to_rad(deg);
        }
        for (const std::string& e : ext) {
          if (trim(e) != "9E9") fail("jointtarget " + id + ": external axes must be 9E9 (none)");
        }
        if (targets.count(id)) fail("jointtarget " + id + " declared twice");
        targets[id] = q;
        continue;
      }
      fail("unexpected '" + code + "'");
    }
    // Inside PROC main.
    if (code == "ENDPROC") {
      state = State::kAfterMain;
      continue;
    }
    if (code.rfind("MoveAbsJ ", 0) != 0 || code.back() != ';')
      fail("expected 'MoveAbsJ target, speed, zone, tool0;'");
    const std::vector<std::string> args = split(code.substr(9, code.size() - 10), ',');
    if (args.size() != 4) fail("expected 'MoveAbsJ target, speed, zone, tool0;'");
    std::string target = trim(args[0]);
    const auto sw = target.find('\\');
    if (sw != std::string::npos) {
      if (target.substr(sw) != "\\NoEOffs") fail("unexpected switch '" + target.substr(sw) + "'");
      target = target.substr(0, sw);
    }
    const auto it = targets.find(target);
    if (it == targets.end()) fail("MoveAbsJ to '" + target + "', which is not declared");
    const std::string speed = trim(args[1]), zone = trim(args[2]);
    if (std::find(speeds.begin(), speeds.end(), speed) == speeds.end())
      fail("speed data '" + speed + "' is not declared");
    const bool known_zone =
        zone == "fine" || std::any_of(rapid_zones().begin(), rapid_zones().end(),
                                      [&](const RapidZone& z) { return zone == z.name; });
    if (!known_zone) fail("unknown zone data '" + zone + "'");
    out.targets_rad.push_back(it->second);
    out.zones.push_back(zone);
    out.speeds.push_back(speed);
  }
  if (state != State::kEnded) throw InputError(name + ": no ENDMODULE");
  if (out.targets_rad.empty()) throw InputError(name + ": PROC main() moves to no target");
  if (out.zones.back() != "fine")
    throw InputError(name + ": the last MoveAbsJ must end at a 'fine' point");
  return out;
}

// ---- All three.

std::string export_text(ExportFormat format, const ExportSource& source) {
  const std::vector<TrajectoryState> samples =
      source.trajectory.sample(source.timing.sample_rate_hz);
  const CollisionModel& model = *source.model;
  if (format == ExportFormat::kTrajectoryCsv) return trajectory_csv(samples);
  if (format == ExportFormat::kTrajectoryJson)
    return joint_trajectory_json(samples, model.robot()).dump(1) + "\n";
  // RAPID: the speed data's TCP speed is the timed trajectory's peak flange speed (Jacobian times
  // joint velocity at the samples).
  double peak_m_s = 0.0;
  for (const TrajectoryState& s : samples) {
    const Jacobian6 jac =
        flange_jacobian(model.kinematics(), model.kinematics().frames(s.position_rad));
    peak_m_s = std::max(peak_m_s, (jac.topRows<3>() * s.velocity_rad_s).norm());
  }
  RapidSettings rs;
  rs.zone = source.zone;
  rs.clearance_m = source.clearance_m;
  rs.v_tcp_mm_s = 1000.0 * peak_m_s;
  RapidProgram program = rapid_program(model, source.path, rs);
  char buf[256];
  std::vector<std::string>& c = program.comments;
  c.push_back("Written by apfstar from " +
              (source.report.empty() ? std::string("a plan") : source.report) + ":");
  c.push_back("planner " + source.planner + ", scenario " + source.scenario + ", robot " +
              model.robot().name + ".");
  c.push_back("Joint targets in degrees, joint 1 first; 9E9: no external axis.");
  double min_clear = 1e300;
  for (std::size_t k = 1; k < program.targets.size(); ++k)
    min_clear = std::min(min_clear, program.targets[k].clearance_m);
  std::snprintf(buf, sizeof buf,
                "%zu targets decimated from the %d waypoints of the path: the straight joint",
                program.targets.size(), program.waypoints);
  c.push_back(buf);
  std::snprintf(buf, sizeof buf,
                "motion between consecutive targets, as written, is certified collision-free");
  c.push_back(buf);
  if (program.targets.size() > 1) {
    std::snprintf(buf, sizeof buf, "(kept clearance %.4f m; smallest met %.4f m).",
                  source.clearance_m, min_clear);
    c.push_back(buf);
  }
  if (source.zone == "fine") {
    c.push_back("Every target is a fine point: the robot moves exactly along those motions.");
  } else {
    c.push_back("Fly-by zones round the corners; that rounding is the controller's, not certified");
    c.push_back(
        "(a zone is at most a quarter of the local clearance and of the moves; 'export --zone");
    c.push_back("fine' stops at every target instead).");
  }
  c.push_back("The program first moves to the start (jt_0): run it with the robot at the start.");
  std::snprintf(buf, sizeof buf,
                "apfstar's timed trajectory: %.3f s at speed %g; v_apfstar: its peak flange speed.",
                source.trajectory.duration_s(), source.timing.speed_scale);
  c.push_back(buf);
  return rapid_module(program);
}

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
    throw InputError(file +
                     ": success is false: the plan did not reach the goal, nothing to export");
  }
  PlanReport r;
  r.path = read_path_file(file);
  r.timing = timing_settings_from_report(j, file);
  r.planner =
      j.contains("planner") && j["planner"].is_string() ? j["planner"].get<std::string>() : "";
  if (!j.contains("scenario") || !j["scenario"].is_string())
    throw InputError(file + ": scenario: missing");
  r.scenario = j["scenario"].get<std::string>();
  r.document = std::move(j);
  return r;
}

}  // namespace apfstar
