// The ABB RAPID module of a path (export.hpp): joint targets decimated from the path with their
// motions certified, zones sized to the clearance, and the reader that checks a module back.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "apfstar/core/error.hpp"
#include "apfstar/io/export.hpp"
#include "apfstar/trajectory/blended_path.hpp"
#include "csv_table.hpp"

namespace apfstar {
namespace {

/// What the RAPID targets' motions may give up of the path's clearance (m): far more than the
/// decimal rounding of the targets can take away.
constexpr double kRoundingAllowanceM = 1e-4;

std::string trim(const std::string& s) { return std::string(io::trimmed(s)); }
using io::split;

/// The joint value in degrees as written: fixed decimals, no negative zero.
std::string degrees_text(double q_rad, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, rad_to_deg(q_rad));
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace

// ---- RAPID.

const std::vector<RapidZone>& rapid_zones() {
  static const std::vector<RapidZone> zones = {{"z0", 0.3}, {"z1", 1},     {"z5", 5},     {"z10", 10},  {"z15", 15},
                                               {"z20", 20}, {"z30", 30},   {"z40", 40},   {"z50", 50},  {"z60", 60},
                                               {"z80", 80}, {"z100", 100}, {"z150", 150}, {"z200", 200}};
  return zones;
}

double rapid_rounded_rad(double q_rad, int decimals) {
  return deg_to_rad(std::strtod(degrees_text(q_rad, decimals).c_str(), nullptr));
}

RapidProgram rapid_program(const CollisionModel& model, std::span<const Joints> path, const RapidSettings& settings) {
  if (path.empty()) throw InputError("rapid: the path is empty");
  const bool named_zone = std::any_of(rapid_zones().begin(), rapid_zones().end(),
                                      [&](const RapidZone& z) { return settings.zone == z.name; });
  if (settings.zone != "auto" && settings.zone != "fine" && !named_zone) {
    throw InputError("rapid: unknown zone '" + settings.zone + "' (auto, fine, z0, z1, z5, ..., z200)");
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
  checks.margin_m =
      std::max(0.0, settings.clearance_m - kRoundingAllowanceM) + 2e-5 + rounding_rad * closing_rate_m_per_rad(model);
  // A task's targets: fine, named, never jumped over.
  std::map<std::size_t, std::string> stops;
  for (std::size_t k = 0; k < settings.stops.size(); ++k) {
    const RapidStop& st = settings.stops[k];
    if (st.waypoint < 0 || static_cast<std::size_t>(st.waypoint) >= n) {
      throw InputError("rapid: target " + std::to_string(k) + " is at waypoint " + std::to_string(st.waypoint) +
                       ", beyond the path's " + std::to_string(n));
    }
    std::string id = "t_" + std::to_string(k);
    if (!st.name.empty()) id += "_";
    for (const char ch : st.name) {
      if (id.size() >= 32) break;  // RAPID identifiers: at most 32 characters
      id += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    }
    stops[static_cast<std::size_t>(st.waypoint)] = id;
  }
  RapidProgram p;
  p.module_name = settings.module_name;
  p.v_tcp_mm_s = settings.v_tcp_mm_s;
  p.comments = settings.comments;
  p.waypoints = static_cast<int>(n);
  p.targets.push_back({rounded[0], "fine", 0, 0.0, ""});
  if (stops.count(0)) p.targets[0].name = stops[0];
  {
    const SegmentCheck c = check_segment(model, rounded[0], rounded[0], checks);
    if (!c.collision_free)
      throw InputError("rapid: the rounded start configuration is within the rounding margin of an obstacle");
    p.targets[0].clearance_m = c.min_clearance_m;
  }
  std::size_t i = 0;
  while (i + 1 < n) {
    bool found = false;
    const auto next_stop = stops.upper_bound(i);
    const std::size_t last = next_stop == stops.end() ? n - 1 : next_stop->first;
    for (std::size_t j = last; j > i; --j) {
      if (rounded[j] == rounded[i] && j + 1 < n) continue;
      const SegmentCheck c = check_segment(model, rounded[i], rounded[j], checks);
      if (!c.collision_free) continue;
      p.targets.push_back({rounded[j], "fine", static_cast<int>(j), c.min_clearance_m, ""});
      if (const auto st = stops.find(j); st != stops.end()) p.targets.back().name = st->second;
      i = j;
      found = true;
      break;
    }
    if (!found) {
      throw InputError("rapid: the motion from waypoint " + std::to_string(i) + " to " + std::to_string(i + 1) +
                       ", rounded to " + std::to_string(settings.decimals) +
                       " decimals of a degree, is not certified with the clearance to keep (" +
                       std::to_string(checks.margin_m) + " m)");
    }
  }
  // Zones of the fly-by targets.
  const ForwardKinematics& fk = model.kinematics();
  for (std::size_t k = 1; k + 1 < p.targets.size(); ++k) {
    if (!p.targets[k].name.empty()) continue;  // a task's target: a fine point
    if (settings.zone != "auto") {
      p.targets[k].zone = settings.zone;
      continue;
    }
    const double clear_mm = 1000.0 * std::min(p.targets[k].clearance_m, p.targets[k + 1].clearance_m);
    const Vec3 a = fk.flange_position(p.targets[k - 1].joints_rad), b = fk.flange_position(p.targets[k].joints_rad);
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
  for (const std::string& c : program.comments) out << "    !" << (c.empty() ? "" : " ") << c << "\n";
  char v[32];
  std::snprintf(v, sizeof v, "%.0f", std::max(1.0, std::ceil(program.v_tcp_mm_s)));
  out << "    CONST speeddata v_apfstar := [" << v << ",500,5000,1000];\n";
  const int width = program.targets.size() > 10 ? (program.targets.size() > 100 ? 3 : 2) : 1;
  auto target_name = [&](std::size_t k) {
    if (!program.targets[k].name.empty()) return program.targets[k].name;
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
    out << "        MoveAbsJ " << target_name(k) << "\\NoEOffs, v_apfstar, " << program.targets[k].zone << ", tool0;\n";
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
  enum class State { kBeforeModule, kModule, kMain, kAfterMain, kEnded } state = State::kBeforeModule;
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
        if (eq == std::string::npos || code.back() != ';') fail("expected 'CONST jointtarget name := [[...],[...]];'");
        const std::string id = trim(code.substr(18, eq - 18));
        std::string value = trim(code.substr(eq + 2));
        value.pop_back();  // ';'
        value = trim(value);
        if (value.size() < 4 || value.rfind("[[", 0) != 0 || value.substr(value.size() - 2) != "]]") {
          fail("expected [[6 joint values],[6 external axes]]");
        }
        const auto mid = value.find("],[");
        if (mid == std::string::npos) fail("expected [[6 joint values],[6 external axes]]");
        const std::vector<std::string> joints = split(value.substr(2, mid - 2), ',');
        const std::vector<std::string> ext = split(value.substr(mid + 3, value.size() - 2 - (mid + 3)), ',');
        if (joints.size() != kDof) fail("jointtarget " + id + ": expected 6 joint values");
        if (ext.size() != kDof) fail("jointtarget " + id + ": expected 6 external axis values");
        Joints q;
        for (int j = 0; j < kDof; ++j) {
          double deg = 0;
          if (!io::parse_finite(trim(joints[static_cast<std::size_t>(j)]), deg))
            fail("jointtarget " + id + ": '" + joints[static_cast<std::size_t>(j)] + "' is not a number");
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
    if (code.rfind("MoveAbsJ ", 0) != 0 || code.back() != ';') fail("expected 'MoveAbsJ target, speed, zone, tool0;'");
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
    const bool known_zone = zone == "fine" || std::any_of(rapid_zones().begin(), rapid_zones().end(),
                                                          [&](const RapidZone& z) { return zone == z.name; });
    if (!known_zone) fail("unknown zone data '" + zone + "'");
    out.targets_rad.push_back(it->second);
    out.zones.push_back(zone);
    out.speeds.push_back(speed);
  }
  if (state != State::kEnded) throw InputError(name + ": no ENDMODULE");
  if (out.targets_rad.empty()) throw InputError(name + ": PROC main() moves to no target");
  if (out.zones.back() != "fine") throw InputError(name + ": the last MoveAbsJ must end at a 'fine' point");
  return out;
}

}  // namespace apfstar
