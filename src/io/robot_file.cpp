#include "apfstar/io/robot_file.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "apfstar/io/urdf_file.hpp"
#include "robot_fields.hpp"

namespace apfstar {
namespace {

using io::Field;

/// An angle given either as KEY_deg (degrees) or KEY (radians), exactly one of them.
double angle(const Field& f, const std::string& key, std::optional<double> fallback) {
  const bool deg = f.has(key + "_deg"), rad = f.has(key);
  if (deg && rad) f.fail("give either '" + key + "' (radians) or '" + key + "_deg', not both");
  if (deg) return deg_to_rad(f[key + "_deg"].number());
  if (rad) return f[key].number();
  if (fallback) return *fallback;
  f.fail("missing required key '" + key + "_deg' (or '" + key + "' in radians)");
}

std::array<double, 2> limits(const Field& f) {
  const bool deg = f.has("limits_deg"), rad = f.has("limits");
  if (deg == rad) f.fail("give exactly one of 'limits_deg' or 'limits' (radians)");
  const Field l = deg ? f["limits_deg"] : f["limits"];
  std::vector<double> v = l.numbers(2);
  if (deg) v = {deg_to_rad(v[0]), deg_to_rad(v[1])};
  if (!(v[0] < v[1])) l.fail("the lower limit must be below the upper limit");
  if (v[1] - v[0] > 4.0 * 2.0 * kPi) l.fail("a joint range wider than 1440 deg is not plausible");
  return {v[0], v[1]};
}

/// A positive rate given in degrees (deg_key) or radians (rad_key), at most one of them, within
/// [lo, hi] (rad/s or rad/s^2; docs/file-formats.md).
double rate(const Field& f, const std::string& deg_key, const std::string& rad_key, double fallback, double lo,
            double hi, const char* per) {
  if (f.has(deg_key) && f.has(rad_key)) f.fail("give either '" + rad_key + "' or '" + deg_key + "', not both");
  if (f.has(deg_key)) return io::rate_in_range(f[deg_key], true, lo, hi, per);
  if (f.has(rad_key)) return io::rate_in_range(f[rad_key], false, lo, hi, per);
  return fallback;
}

Robot parse_robot(const std::string& text, const std::string& name);

}  // namespace

Robot parse_robot_text(const std::string& text, const std::string& name) {
  return io::guard_yaml(name, [&] { return parse_robot(text, name); });
}

namespace {
Robot parse_robot(const std::string& text, const std::string& name) {
  const Field root = io::parse_yaml_text(text, name);
  root.only_keys({"name", "joints", "capsules", "self_collision", "base_column"});
  Robot r;
  r.name = root.has("name") ? root["name"].text() : name;
  const Field joints = root["joints"];
  if (joints.size() != kDof) {
    joints.fail("expected " + std::to_string(kDof) + " joints, got " + std::to_string(joints.size()));
  }
  for (std::size_t i = 0; i < kDof; ++i) {
    const Field j = joints.at(i);
    j.only_keys({"name", "d", "a", "alpha_deg", "alpha", "offset_deg", "offset", "limits_deg", "limits",
                 "max_velocity_deg_s", "max_velocity", "max_acceleration_deg_s2", "max_acceleration"});
    DhJoint& out = r.joints[i];
    out.name = j.has("name") ? j["name"].text() : "joint_" + std::to_string(i + 1);
    out.d_m = j["d"].length_m();
    out.a_m = j["a"].length_m();
    out.alpha_rad = angle(j, "alpha", std::nullopt);
    out.offset_rad = angle(j, "offset", 0.0);
    const auto lim = limits(j);
    out.min_rad = lim[0];
    out.max_rad = lim[1];
    out.max_velocity_rad_s = rate(j, "max_velocity_deg_s", "max_velocity", deg_to_rad(180.0), io::kMinVelocityRadS,
                                  io::kMaxVelocityRadS, "/s");
    out.max_acceleration_rad_s2 = rate(j, "max_acceleration_deg_s2", "max_acceleration", deg_to_rad(720.0),
                                       io::kMinAccelerationRadS2, io::kMaxAccelerationRadS2, "/s^2");
  }
  if (root.has("capsules")) io::read_capsules(root["capsules"], r);
  r.base_column = root.has("base_column") ? io::read_base_column(root["base_column"]) : io::default_base_column();
  if (root.has("self_collision")) io::read_self_collision(root["self_collision"], r);
  return r;
}
}  // namespace

namespace io {

double rate_in_range(const Field& f, bool degrees, double lo, double hi, const char* per) {
  const double given = f.positive();
  const double v = degrees ? deg_to_rad(given) : given;
  if (v < lo || v > hi) {
    std::ostringstream m;
    m << "must be between " << (degrees ? rad_to_deg(lo) : lo) << " and " << (degrees ? rad_to_deg(hi) : hi)
      << (degrees ? " deg" : " rad") << per << ", got " << given;
    f.fail(m.str());
  }
  return v;
}

LinkCapsule read_capsule(const Field& f, int max_frame) {
  f.only_keys({"name", "frame", "from", "to", "radius"});
  LinkCapsule c;
  c.name = f.has("name") ? f["name"].text() : std::string();
  c.frame = f.has("frame") ? f["frame"].integer(0, max_frame) : 0;
  c.start_m = f["from"].point_m();
  c.end_m = f["to"].point_m();
  c.radius_m = f["radius"].positive_length_m();
  return c;
}

void read_capsules(const Field& caps, Robot& r) {
  std::map<std::string, int> by_name;
  for (std::size_t i = 0; i < caps.size(); ++i) {
    LinkCapsule c = read_capsule(caps.at(i), kDof);
    if (c.frame == 0) caps.at(i)["frame"].fail("moving capsules belong to frames 1..6");
    if (c.name.empty()) c.name = "capsule_" + std::to_string(i + 1);
    if (by_name.count(c.name)) caps.at(i)["name"].fail("duplicate capsule name '" + c.name + "'");
    by_name[c.name] = static_cast<int>(i);
    r.capsules.push_back(c);
  }
}

LinkCapsule read_base_column(const Field& f) {
  LinkCapsule c = read_capsule(f, 0);
  if (c.name.empty()) c.name = "base";
  return c;
}

LinkCapsule default_base_column() { return {"base", 0, Vec3::Zero(), Vec3::Zero(), 1e-3}; }

void read_self_collision(const Field& pairs, Robot& r) {
  r.self_pairs_given = true;
  std::map<std::string, int> by_name;
  for (std::size_t i = 0; i < r.capsules.size(); ++i) by_name[r.capsules[i].name] = static_cast<int>(i);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Field p = pairs.at(i);
    if (p.size() != 2) p.fail("expected a pair of capsule names");
    // -1 stands for the base column, which is named like a capsule.
    std::array<int, 2> ids{};
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string n = p.at(k).text();
      const auto it = by_name.find(n);
      if (n == r.base_column.name) {
        ids[k] = -1;
      } else if (it == by_name.end()) {
        p.at(k).fail("no capsule is named '" + n + "'");
      } else {
        ids[k] = it->second;
      }
    }
    if (ids[0] == ids[1]) p.fail("a capsule cannot collide with itself");
    if (ids[0] < 0 || ids[1] < 0) {
      r.base_collision_capsules.push_back(std::max(ids[0], ids[1]));
    } else {
      r.self_collision_pairs.push_back(ids);
    }
  }
}

}  // namespace io

bool has_urdf_suffix(const std::string& file) {
  if (file.size() < 5) return false;
  std::string ext = file.substr(file.size() - 5);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext == ".urdf";
}

Robot load_robot_file(const std::string& file) {
  if (has_urdf_suffix(file)) return load_urdf_file(file);
  return parse_robot_text(io::read_text_file(file), file);
}

Robot load_robot(const std::string& name_or_file) {
  if (name_or_file == "irb120") return irb120();
  return load_robot_file(name_or_file);
}

}  // namespace apfstar
