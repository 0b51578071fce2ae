#include "apfstar/scenes/scene_generator.hpp"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <variant>

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/collision/motion_check.hpp"
#include "apfstar/core/overloaded.hpp"
#include "apfstar/geometry/distance.hpp"
#include "apfstar/kinematics/inverse.hpp"
#include "scene_stream.hpp"

namespace apfstar {

std::optional<Joints> scenes_detail::ring_endpoint(Stream& rng, const CollisionModel& model, const Joints& reference,
                                                   double clearance_m) {
  const double radius = rng.uniform(0.25, 0.55);
  const double azimuth = deg_to_rad(rng.uniform(-120.0, 120.0));
  const Vec3 p(radius * std::cos(azimuth), radius * std::sin(azimuth), rng.uniform(0.10, 0.70));
  for (const Joints& q : solve_position(model.robot(), p, reference)) {
    if (model.robot().within_limits(q) && model.clearance_m(q) >= clearance_m) return q;
  }
  return std::nullopt;
}

namespace {

using scenes_detail::ring_endpoint;
using scenes_detail::Stream;

constexpr int kForearm = 1;  // capsule indices of the IRB120 model (robots/irb120.yaml)
constexpr int kWrist = 2;
constexpr int kMaxSceneTries = 10000;
constexpr int kMaxSphereTries = 200;
const Vec3 kShoulder(0.0, 0.0, 0.29);
constexpr double kMaxCentreReach_m = 0.75;

/// What every placement is checked against.
struct Builder {
  const SceneRules* rules;
  Robot robot = irb120();
  CollisionModel bare{robot, {}};
  Capsule column;
  Joints start = Joints::Zero();
  Joints goal = Joints::Zero();
  LinkGeometry start_geometry, goal_geometry;
  std::vector<Sphere> spheres;
  double goal_clearance_m = 0.0;

  explicit Builder(const SceneRules& r) : rules(&r) {
    const ModelCapsule& base = bare.capsules()[robot.capsules.size()];
    column = Capsule{base.link.start_m, base.link.end_m, base.link.radius_m};
  }

  [[nodiscard]] Joints at(double t) const { return start + t * (goal - start); }

  /// Smallest surface distance from the robot's moving capsules at `g` to `s`.
  [[nodiscard]] double link_distance(const LinkGeometry& g, const Sphere& s) const {
    double d = std::numeric_limits<double>::infinity();
    for (const int i : bare.obstacle_capsules()) d = std::min(d, capsule_sphere_distance_m(g.capsules[i], s));
    return d;
  }

  /// The common rules: base gap, centre height and reach, endpoint clearances.
  [[nodiscard]] bool acceptable(const Sphere& s) const {
    if (s.center_m.z() < 0.0 || (s.center_m - kShoulder).norm() > kMaxCentreReach_m) return false;
    if (capsule_sphere_distance_m(column, s) < rules->base_gap_m) return false;
    if (link_distance(start_geometry, s) < rules->endpoint_clearance_m) return false;
    if (link_distance(goal_geometry, s) < goal_clearance_m) return false;
    return true;
  }

  void add(const Sphere& s) { spheres.push_back(s); }
};

/// A sphere of radius r near the straight motion: centred `offset_m` beyond the surface of a
/// link (forearm or wrist; any link when `any_link`) at q(t) in direction `dir`.
Sphere near_motion(Stream& rng, const Builder& b, double r, double offset_lo, double offset_hi, bool any_link) {
  LinkGeometry g;
  b.bare.geometry(b.at(rng.uniform(0.2, 0.8)), g);
  const int c = any_link ? rng.integer(0, 2) : rng.integer(kForearm, kWrist);
  const Capsule& cap = g.capsules[c];
  const Vec3 p = cap.a_m + rng.uniform(0, 1) * (cap.b_m - cap.a_m);
  return Sphere{p + rng.unit() * (cap.radius_m + r + rng.uniform(offset_lo, offset_hi)), r};
}

bool place_open(Stream& rng, Builder& b, int n) {
  MotionCheckSettings margin;
  margin.margin_m = b.rules->open_path_clearance_m;
  for (int i = 0; i < n; ++i) {
    bool placed = false;
    for (int k = 0; k < kMaxSphereTries && !placed; ++k) {
      const Sphere s = near_motion(rng, b, rng.uniform(0.05, 0.12), b.rules->open_path_clearance_m, 0.25, true);
      if (!b.acceptable(s)) continue;
      const CollisionModel with(b.robot, {s});
      if (!check_segment(with, b.start, b.goal, margin).collision_free) continue;
      b.add(s);
      placed = true;
    }
    if (!placed) return false;
  }
  // Each sphere kept the margin alone, and the check is a minimum over obstacles: together too.
  return true;
}

bool place_trap(Stream& rng, Builder& b) {
  for (int k = 0; k < kMaxSphereTries; ++k) {
    LinkGeometry g;
    const double t = rng.uniform(0.35, 0.65);
    b.bare.geometry(b.at(t), g);
    const Capsule& cap = g.capsules[rng.integer(kForearm, kWrist)];
    const Vec3 axis_point = cap.a_m + rng.uniform(0, 1) * (cap.b_m - cap.a_m);
    const double r = rng.uniform(0.08, 0.13);
    const Sphere first{axis_point + rng.unit() * rng.uniform(0.0, 0.5 * r), r};
    if (!b.acceptable(first)) continue;
    b.add(first);
    if (rng.chance(0.7)) {
      for (int j = 0; j < kMaxSphereTries; ++j) {
        const double r2 = rng.uniform(0.06, 0.12);
        const Sphere second{first.center_m + rng.unit() * (r + r2 + rng.uniform(0.03, 0.15)), r2};
        if (b.acceptable(second)) {
          b.add(second);
          break;
        }
      }
    }
    return true;
  }
  return false;
}

bool place_near_goal(Stream& rng, Builder& b) {
  const Vec3 target = b.bare.kinematics().flange_position(b.goal);
  bool placed = false;
  for (int k = 0; k < kMaxSphereTries && !placed; ++k) {
    const double r = rng.uniform(0.04, 0.08);
    const Sphere s{target + rng.unit() * (r + rng.uniform(b.rules->near_goal_min_m, b.rules->near_goal_max_m)), r};
    if (!b.acceptable(s)) continue;
    b.add(s);
    placed = true;
  }
  if (!placed) return false;
  if (rng.chance(0.5)) {
    for (int k = 0; k < kMaxSphereTries; ++k) {
      const Sphere s = near_motion(rng, b, rng.uniform(0.05, 0.12), 0.0, 0.15, true);
      if (b.acceptable(s)) {
        b.add(s);
        break;
      }
    }
  }
  return true;
}

bool place_narrow(Stream& rng, Builder& b) {
  for (int k = 0; k < kMaxSphereTries; ++k) {
    const double t = rng.uniform(0.35, 0.65);
    constexpr double h = 1e-3;
    LinkGeometry g0, g1, g;
    b.bare.geometry(b.at(t), g);
    b.bare.geometry(b.at(t - h), g0);
    b.bare.geometry(b.at(t + h), g1);
    const auto mid = [](const Capsule& c) -> Vec3 { return 0.5 * (c.a_m + c.b_m); };
    const Vec3 p = mid(g.capsules[kWrist]);
    const Vec3 v = mid(g1.capsules[kWrist]) - mid(g0.capsules[kWrist]);
    if (v.norm() < 1e-9) continue;
    Vec3 n = v.cross(rng.unit());
    if (n.norm() < 1e-3) continue;
    n.normalize();
    const double gap = rng.uniform(b.rules->narrow_gap_min_m, b.rules->narrow_gap_max_m);
    const double r1 = rng.uniform(0.08, 0.12);
    const double r2 = rng.uniform(0.08, 0.12);
    const Sphere s1{p + n * (0.5 * gap + r1), r1};
    const Sphere s2{p - n * (0.5 * gap + r2), r2};
    if (!b.acceptable(s1) || !b.acceptable(s2)) continue;
    b.add(s1);
    b.add(s2);
    return true;
  }
  return false;
}

bool place_clutter(Stream& rng, Builder& b) {
  const int n = rng.integer(b.rules->clutter_min, b.rules->clutter_max);
  for (int i = 0; i < n; ++i) {
    bool placed = false;
    for (int k = 0; k < kMaxSphereTries && !placed; ++k) {
      const double r = rng.uniform(0.04, 0.09);
      Sphere s;
      if (i % 2 == 0) {
        LinkGeometry g;
        b.bare.geometry(b.at(rng.uniform(0.1, 0.9)), g);
        const Capsule& cap = g.capsules[rng.integer(0, 2)];
        const Vec3 p = cap.a_m + rng.uniform(0, 1) * (cap.b_m - cap.a_m);
        s = Sphere{p + rng.unit() * rng.uniform(0.0, 1.5) * r, r};
      } else {
        s = Sphere{kShoulder + rng.unit() * rng.uniform(0.15, 0.65), r};
      }
      if (!b.acceptable(s)) continue;
      b.add(s);
      placed = true;
    }
    if (!placed) return false;
  }
  return true;
}

std::string padded(int index, int width) {
  std::string s = std::to_string(index);
  if (static_cast<int>(s.size()) < width) s.insert(0, static_cast<std::size_t>(width) - s.size(), '0');
  return s;
}

/// Shortest text that reads back to the same double.
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string list(const double* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + exact(v[i]);
  return s + "]";
}

std::string fixed3(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.3f, %.3f, %.3f]", p.x(), p.y(), p.z());
  return buf;
}

nlohmann::ordered_json point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

/// A cell obstacle as the scenario file writes it (docs/file-formats.md).
nlohmann::ordered_json cell_obstacle_json(const Obstacle& o) {
  nlohmann::ordered_json j;
  if (!o.name.empty()) j["name"] = o.name;
  std::visit(Overloaded{
                 [&](const Sphere& x) {
                   j["center"] = point(x.center_m);
                   j["radius"] = x.radius_m;
                 },
                 [&](const Cuboid& x) {
                   const Eigen::Quaterniond q(x.rotation);
                   j["cuboid"] = {{"center", point(x.center_m)},
                                  {"size", point(2.0 * x.half_size_m)},
                                  {"orientation", {q.w(), q.x(), q.y(), q.z()}}};
                 },
                 [&](const Cylinder& x) {
                   j["cylinder"] = {{"from", point(x.from_m)}, {"to", point(x.to_m)}, {"radius", x.radius_m}};
                 },
                 [&](const Capsule& x) {
                   j["capsule"] = {{"from", point(x.a_m)}, {"to", point(x.b_m)}, {"radius", x.radius_m}};
                 },
                 [&](const HalfSpace& x) {
                   j["plane"] = {{"point", point(x.point_m)}, {"normal", point(x.normal)}};
                 },
                 [&](const MeshShape& x) {
                   nlohmann::ordered_json vertices = nlohmann::ordered_json::array();
                   for (const Vec3& v : x.mesh->mesh().vertices_m) vertices.push_back(point(v));
                   j["mesh"] = {{"vertices", std::move(vertices)}, {"triangles", x.mesh->mesh().triangles}};
                 },
             },
             o.shape);
  return j;
}

std::string description(const GeneratedScene& s) {
  return std::string("generated ") + to_string(s.kind) + " scene " + std::to_string(s.index) + " (seed " +
         std::to_string(s.seed) + ")";
}

}  // namespace

std::string obstacle_json(const Obstacle& obstacle) { return cell_obstacle_json(obstacle).dump(); }

const std::vector<SceneKind>& all_scene_kinds() {
  static const std::vector<SceneKind> kinds = {SceneKind::kOpen,   SceneKind::kTrap,    SceneKind::kNearGoal,
                                               SceneKind::kNarrow, SceneKind::kClutter, SceneKind::kCell};
  return kinds;
}

const char* to_string(SceneKind kind) {
  switch (kind) {
    case SceneKind::kOpen:
      return "open";
    case SceneKind::kTrap:
      return "trap";
    case SceneKind::kNearGoal:
      return "near-goal";
    case SceneKind::kNarrow:
      return "narrow";
    case SceneKind::kClutter:
      return "clutter";
    case SceneKind::kCell:
      return "cell";
  }
  return "unknown";
}

std::optional<SceneKind> parse_scene_kind(const std::string& name) {
  for (const SceneKind k : all_scene_kinds()) {
    if (name == to_string(k)) return k;
  }
  return std::nullopt;
}

GeneratedScene generate_scene(SceneKind kind, std::uint64_t seed, int index, const SceneRules& rules) {
  Stream rng(seed, kind, index);
  const auto named = [&](GeneratedScene s) {
    s.kind = kind;
    s.seed = seed;
    s.index = index;
    s.name = std::string(to_string(kind)) + "-" + padded(index, 3);
    return s;
  };
  for (int attempt = 0; attempt < kMaxSceneTries; ++attempt) {
    if (kind == SceneKind::kCell) {
      if (std::optional<GeneratedScene> s = scenes_detail::try_cell_scene(rng, rules)) return named(std::move(*s));
      continue;
    }
    Builder b(rules);
    b.goal_clearance_m = kind == SceneKind::kNearGoal ? rules.near_goal_clearance_m : rules.endpoint_clearance_m;
    const std::optional<Joints> start = ring_endpoint(rng, b.bare, Joints::Zero(), rules.endpoint_clearance_m);
    if (!start) continue;
    const std::optional<Joints> goal = ring_endpoint(rng, b.bare, *start, rules.endpoint_clearance_m);
    if (!goal) continue;
    b.start = *start;
    b.goal = *goal;
    const ForwardKinematics& fk = b.bare.kinematics();
    if ((fk.flange_position(b.start) - fk.flange_position(b.goal)).norm() < rules.min_flange_travel_m) continue;
    b.bare.geometry(b.start, b.start_geometry);
    b.bare.geometry(b.goal, b.goal_geometry);
    bool ok = false;
    switch (kind) {
      case SceneKind::kOpen:
        ok = place_open(rng, b, rng.integer(1, 3));
        break;
      case SceneKind::kTrap:
        ok = place_trap(rng, b);
        break;
      case SceneKind::kNearGoal:
        ok = place_near_goal(rng, b);
        break;
      case SceneKind::kNarrow:
        ok = place_narrow(rng, b);
        break;
      case SceneKind::kClutter:
        ok = place_clutter(rng, b);
        break;
      case SceneKind::kCell:  // above
        break;
    }
    if (!ok) continue;
    const CollisionModel model(b.robot, b.spheres);
    if (kind == SceneKind::kTrap && check_segment(model, b.start, b.goal).collision_free) continue;
    GeneratedScene s;
    s.start = b.start;
    s.goal = b.goal;
    s.obstacles = std::move(b.spheres);
    return named(std::move(s));
  }
  throw std::runtime_error(std::string("scene generator: could not make ") + to_string(kind) + " scene " +
                           std::to_string(index) + " for seed " + std::to_string(seed));
}

std::vector<GeneratedScene> generate_scenes(const std::vector<SceneKind>& kinds, int count, std::uint64_t seed,
                                            const SceneRules& rules) {
  const int width = std::max<int>(3, static_cast<int>(std::to_string(std::max(0, count - 1)).size()));
  std::vector<GeneratedScene> out;
  out.reserve(kinds.size() * static_cast<std::size_t>(std::max(0, count)));
  for (const SceneKind k : kinds) {
    for (int i = 0; i < count; ++i) {
      GeneratedScene s = generate_scene(k, seed, i, rules);
      s.name = std::string(to_string(k)) + "-" + padded(i, width);
      out.push_back(std::move(s));
    }
  }
  return out;
}

std::string scene_yaml(const GeneratedScene& s) {
  const CollisionModel bare(irb120(), {});
  const Vec3 ps = bare.kinematics().flange_position(s.start);
  const Vec3 pg = bare.kinematics().flange_position(s.goal);
  std::string y;
  y += "# " + description(s) + " by `apfstar scenes`; docs/benchmarks.md defines the kinds.\n";
  y += "# Start flange at " + fixed3(ps) + " m, goal flange at " + fixed3(pg) + " m.\n";
  y += "description: \"" + description(s) + "\"\n";
  y += std::string("kind: ") + to_string(s.kind) + "\n";
  y += "robot: irb120\n";
  y += "start: {joints: " + list(s.start.data(), kDof) + "}\n";
  y += "goal: {joints: " + list(s.goal.data(), kDof) + "}\n";
  y += "obstacles:\n";
  for (const Sphere& o : s.obstacles) {
    y += "  - {center: " + list(o.center_m.data(), 3) + ", radius: " + exact(o.radius_m) + "}\n";
  }
  // The cell's shapes as JSON flow mappings (YAML reads them as they are); numbers round-trip.
  for (const Obstacle& o : s.cell) y += "  - " + obstacle_json(o) + "\n";
  return y;
}

std::string scene_json(const GeneratedScene& s) {
  nlohmann::ordered_json j;
  j["description"] = description(s);
  j["kind"] = to_string(s.kind);
  j["robot"] = "irb120";
  j["start"]["joints"] = std::vector<double>(s.start.data(), s.start.data() + kDof);
  j["goal"]["joints"] = std::vector<double>(s.goal.data(), s.goal.data() + kDof);
  j["obstacles"] = nlohmann::ordered_json::array();
  for (const Sphere& o : s.obstacles) {
    j["obstacles"].push_back({{"center", {o.center_m.x(), o.center_m.y(), o.center_m.z()}}, {"radius", o.radius_m}});
  }
  for (const Obstacle& o : s.cell) j["obstacles"].push_back(cell_obstacle_json(o));
  return j.dump(2) + "\n";
}

}  // namespace apfstar
