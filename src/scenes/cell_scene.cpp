// The cell kind of scene_generator.hpp: a floor, a table with fixtures, fences, a pillar and
// sometimes a ring part, with a start and goal that a certified three-segment path joins.
#include <cmath>
#include <memory>
#include <string>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/geometry/mesh_primitives.hpp"
#include "scene_stream.hpp"

namespace apfstar::scenes_detail {
namespace {

Obstacle& add(std::vector<Obstacle>& cell, std::string name) {
  Obstacle& o = cell.emplace_back();
  o.name = std::move(name);
  return o;
}

/// A box of full edge lengths size_m, turned by yaw_rad about z.
void add_box(std::vector<Obstacle>& cell, std::string name, const Vec3& centre_m, const Vec3& size_m, double yaw_rad) {
  add(cell, std::move(name))
      .shape.emplace<Cuboid>(
          Cuboid::from_quaternion(centre_m, size_m, Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()))));
}

Vec3 on_circle(double radius_m, double azimuth_rad, double z_m) {
  Vec3 p;
  p << radius_m * std::cos(azimuth_rad), radius_m * std::sin(azimuth_rad), z_m;
  return p;
}

/// The cell's obstacles (the header's definition), drawn from rng.
std::vector<Obstacle> make_cell(Stream& rng, const SceneRules& rules) {
  std::vector<Obstacle> cell;
  add(cell, "floor").shape.emplace<HalfSpace>();  // z = 0, solid below

  // The table top in front of the robot, its near edge clear of the base column.
  const double azimuth = deg_to_rad(rng.uniform(-60.0, 60.0));
  const double depth = rng.uniform(0.25, 0.40), width = rng.uniform(0.6, 1.0);
  const double top = rng.uniform(rules.cell_table_min_m, rules.cell_table_max_m);
  const double near_edge = rng.uniform(0.22, 0.32);
  const Vec3 table = on_circle(near_edge + 0.5 * depth, azimuth, top - 0.01);
  add_box(cell, "table top", table, {depth, width, 0.02}, azimuth);
  // A point on the top, (u, v) from its centre along its depth and width, keeping `inset` inside.
  const Vec3 along(std::cos(azimuth), std::sin(azimuth), 0.0), across(-std::sin(azimuth), std::cos(azimuth), 0.0);
  const auto on_table = [&](double inset, double z) {
    const double u = rng.uniform(-0.5 * depth + inset, 0.5 * depth - inset);
    const double v = rng.uniform(-0.5 * width + inset, 0.5 * width - inset);
    Vec3 p = table + u * along + v * across;
    p.z() = z;
    return p;
  };
  const int fixtures = rng.integer(1, 3);
  for (int i = 0; i < fixtures; ++i) {
    const Vec3 size(rng.uniform(0.04, 0.10), rng.uniform(0.04, 0.10), rng.uniform(0.04, 0.10));
    add_box(cell, "fixture " + std::to_string(i + 1), on_table(0.06, top + 0.5 * size.z()), size,
            rng.uniform(0.0, kPi));
  }
  // Fences behind the robot and (sometimes) beside it, a pillar anywhere around.
  const int fences = rng.integer(1, 2);
  for (int i = 0; i < fences; ++i) {
    const double side = i == 0 ? kPi : (rng.chance(0.5) ? 0.5 : -0.5) * kPi;
    const double a = azimuth + side + deg_to_rad(rng.uniform(-30.0, 30.0));
    add_box(cell, i == 0 ? "fence back" : "fence side", on_circle(rng.uniform(0.55, 0.70), a, 0.6), {0.02, 1.4, 1.2},
            a);
  }
  Cylinder& pillar = add(cell, "pillar").shape.emplace<Cylinder>();
  pillar.from_m = on_circle(rng.uniform(0.6, 0.75), rng.uniform(-kPi, kPi), 0.0);
  pillar.to_m = pillar.from_m;
  pillar.to_m.z() = 1.2;
  pillar.radius_m = rng.uniform(0.04, 0.07);
  if (rng.chance(0.5)) {
    // A ring part lying on the table.
    const double ring = rng.uniform(0.03, 0.05), tube = rng.uniform(0.010, 0.015);
    const Vec3 centre = on_table(ring + tube + 0.01, top + tube);
    add(cell, "part")
        .shape.emplace<MeshShape>(
            MeshShape{std::make_shared<const MeshObstacle>(torus_mesh(ring, tube, 24, 12, centre)), "(in place)"});
  }
  return cell;
}

}  // namespace

std::optional<GeneratedScene> try_cell_scene(Stream& rng, const SceneRules& rules) {
  GeneratedScene s;
  s.cell = make_cell(rng, rules);
  const CollisionModel model(irb120(), s.cell);
  const std::optional<Joints> start = ring_endpoint(rng, model, Joints::Zero(), rules.endpoint_clearance_m);
  if (!start) return std::nullopt;
  const std::optional<Joints> goal = ring_endpoint(rng, model, *start, rules.endpoint_clearance_m);
  if (!goal) return std::nullopt;
  const ForwardKinematics& fk = model.kinematics();
  if ((fk.flange_position(*start) - fk.flange_position(*goal)).norm() < rules.min_flange_travel_m) return std::nullopt;
  // Not the straight joint motion: something of the cell stands in its way.
  if (check_segment(model, *start, *goal).collision_free) return std::nullopt;
  // Solvable by construction: up to home at the start's joint 1, around at home, down to the goal.
  const auto raised = [](const Joints& q) {
    Joints r = Joints::Zero();
    r[0] = q[0];
    return r;
  };
  MotionCheckSettings margin;
  margin.margin_m = rules.cell_path_clearance_m;
  for (const auto& [a, b] :
       {std::pair{*start, raised(*start)}, std::pair{raised(*start), raised(*goal)}, std::pair{raised(*goal), *goal}}) {
    if (!check_segment(model, a, b, margin).collision_free) return std::nullopt;
  }
  s.start = *start;
  s.goal = *goal;
  return s;
}

}  // namespace apfstar::scenes_detail
