#include "apfstar/collision/collision_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "apfstar/collision/self_pairs.hpp"
#include "apfstar/core/cpu_dispatch.hpp"
#include "apfstar/geometry/distance.hpp"

namespace apfstar {
namespace {

/// Largest distance of any point of `c` from joint j's axis (j = 0..5 turns frames j+1..6), in
/// every configuration, for DH and joint-origin chains alike (robot.hpp).
double motion_bound(const Robot& robot, const LinkCapsule& c, int j) { return joint_motion_bound_m(robot, c, j); }

CapsuleBounds bounds_of(const Capsule& c, double reach_m) {
  const Vec3 axis = c.b_m - c.a_m;
  return {axis, axis.squaredNorm(), c.a_m + 0.5 * axis, reach_m};
}

}  // namespace

CollisionModel::CollisionModel(const Robot& robot, const std::vector<Sphere>& obstacles,
                               std::optional<ToolCapsule> tool)
    : CollisionModel(robot, sphere_obstacles(obstacles), tool) {}

CollisionModel::CollisionModel(const Robot& robot, std::vector<Obstacle> obstacles, std::optional<ToolCapsule> tool)
    : robot_(robot), fk_(robot), obstacles_(std::move(obstacles)) {
  // Spheres take the vectorized pair loop; the other shapes their exact kernels (cell_pairs).
  for (std::size_t k = 0; k < obstacles_.size(); ++k) {
    const int index = static_cast<int>(k);
    const ObstacleShape& shape = obstacles_[k].shape;
    const std::optional<Sphere> bound = enclosing_sphere(shape);
    if (const auto* s = std::get_if<Sphere>(&shape)) {
      spheres_.push_back(*s);
      sphere_index_.push_back(index);
    } else if (const auto* h = std::get_if<HalfSpace>(&shape)) {
      planes_.push_back({index, *h});
    } else if (const auto* b = std::get_if<Cuboid>(&shape)) {
      cuboids_.push_back({index, *b, bound->center_m, bound->radius_m});
    } else if (const auto* y = std::get_if<Cylinder>(&shape)) {
      cylinders_.push_back({index, *y, bound->center_m, bound->radius_m});
    } else if (const auto* c = std::get_if<Capsule>(&shape)) {
      capsule_obstacles_.push_back({index, *c, bound->center_m, bound->radius_m});
    } else if (const auto* m = std::get_if<MeshShape>(&shape)) {
      meshes_.push_back({index, m->mesh.get(), bound->center_m, bound->radius_m});
    }
  }
  obstacle_columns_ = SphereColumns(spheres_);
  for (const LinkCapsule& c : robot_.capsules) capsules_.push_back({c, true, {}});
  const int base = static_cast<int>(capsules_.size());
  capsules_.push_back({robot_.base_column, false, {}});
  for (int i = 0; i < base; ++i) obstacle_capsules_.push_back(i);
  const bool has_tool = tool && tool->length_m > 0.0 && tool->radius_m > 0.0;
  if (has_tool) {
    obstacle_capsules_.push_back(static_cast<int>(capsules_.size()));
    capsules_.push_back({LinkCapsule{"tool", kDof, Vec3(0, 0, tool->offset_m),
                                     Vec3(0, 0, tool->offset_m + tool->length_m), tool->radius_m},
                         true,
                         {}});
  }
  if (static_cast<int>(capsules_.size()) > kMaxCapsules) {
    throw std::invalid_argument("a robot may have at most " + std::to_string(kMaxCapsules - 2) + " capsules");
  }
  if (!robot_.self_pairs_given) {
    std::vector<RobotBody> bodies;
    for (const ModelCapsule& c : capsules_) bodies.push_back({c.link, c.moving});
    self_pairs_ = default_self_pairs(robot_, fk_, bodies);
  } else {
    self_pairs_ = robot_.self_collision_pairs;
    for (const auto& p : robot_.base_collision_capsules) self_pairs_.push_back({base, p});
    if (has_tool) {
      // A given list: the tool inherits the self-collision partners of the capsules on the
      // flange's frame.
      const int t = static_cast<int>(capsules_.size()) - 1;
      const std::size_t n = self_pairs_.size();
      for (std::size_t k = 0; k < n; ++k) {
        for (int side = 0; side < 2; ++side) {
          const int me = self_pairs_[k][side], other = self_pairs_[k][1 - side];
          if (capsules_[me].link.frame == kDof && capsules_[me].moving) self_pairs_.push_back({other, t});
        }
      }
    }
  }
  for (ModelCapsule& c : capsules_) {
    c.reach_m = 0.5 * (c.link.end_m - c.link.start_m).norm() + c.link.radius_m;
    for (int j = 0; j < kDof; ++j) c.motion_bound_m[j] = c.moving ? motion_bound(robot_, c.link, j) : 0.0;
  }
  // Static capsules (the base column) are placed once: their frame does not depend on q.
  const FrameSet home = fk_.frames(Joints::Zero());
  for (std::size_t i = 0; i < capsules_.size(); ++i) {
    const LinkCapsule& c = capsules_[i].link;
    if (!capsules_[i].moving) {
      static_world_[i] = {home[c.frame].apply(c.start_m), home[c.frame].apply(c.end_m), c.radius_m};
      static_bounds_[i] = bounds_of(static_world_[i], capsules_[i].reach_m);
    }
  }
}

void CollisionModel::geometry(const Joints& q, LinkGeometry& out) const {
  fk_.frames(q, out.frames);
  const std::size_t n = capsules_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!capsules_[i].moving) {
      out.capsules[i] = static_world_[i];
      out.bounds[i] = static_bounds_[i];
      continue;
    }
    const LinkCapsule& c = capsules_[i].link;
    const Frame& f = out.frames[c.frame];
    out.capsules[i] = {f.apply(c.start_m), f.apply(c.end_m), c.radius_m};
    out.bounds[i] = bounds_of(out.capsules[i], capsules_[i].reach_m);
  }
}

ClosestPair CollisionModel::closest(const LinkGeometry& g) const {
  ClosestPair best;
  for_each_pair<PairLimit::kTightening>(
      g, [&](const PairIndex&) { return best.distance_m; },
      [&](const PairIndex& pair, double d) {
        if (d < best.distance_m) {
          best.kind = pair.kind;
          best.capsule = pair.capsule;
          best.other = pair.other;
          best.distance_m = d;
        }
      });
  // The closest points of the winning pair only (the loop above compares values).
  if (best.kind == ClosestPair::Kind::kObstacle) {
    const CellDistance s = obstacle_distance(g.capsules[best.capsule], best.other);
    best.on_capsule_m = s.on_first_m;
    best.on_other_m = s.on_second_m;
  } else if (best.kind == ClosestPair::Kind::kSelf) {
    const SurfaceDistance s = capsule_capsule_distance(g.capsules[best.capsule], g.capsules[best.other]);
    best.on_capsule_m = s.on_first_m;
    best.on_other_m = s.on_second_m;
  }
  return best;
}

ClosestPair CollisionModel::closest(const Joints& q) const {
  LinkGeometry g;
  geometry(q, g);
  return closest(g);
}

double CollisionModel::clearance_m(const Joints& q) const {
  LinkGeometry g;
  return clearance_m(q, g);
}

// The planners' validity check: flattened, so that the placement and the pair loop inline and the
// minimum stays in a register, and built for x86-64 and AVX2 (core/cpu_dispatch.hpp).
APFSTAR_CPU_CLONES [[gnu::flatten]] double CollisionModel::clearance_m(const Joints& q, LinkGeometry& scratch) const {
  geometry(q, scratch);
  double best = std::numeric_limits<double>::infinity();
  for_each_pair<PairLimit::kTightening>(
      scratch, [&](const PairIndex&) { return best; }, [&](const PairIndex&, double d) { best = std::min(best, d); });
  return best;
}

std::string CollisionModel::describe(const ClosestPair& pair) const {
  switch (pair.kind) {
    case ClosestPair::Kind::kObstacle:
      return "link '" + capsules_[pair.capsule].link.name + "' and " +
             obstacle_label(obstacles_[static_cast<std::size_t>(pair.other)], pair.other);
    case ClosestPair::Kind::kSelf:
      return "links '" + capsules_[pair.capsule].link.name + "' and '" + capsules_[pair.other].link.name + "'";
    case ClosestPair::Kind::kNone:
      break;
  }
  return "nothing (no obstacles and no self-collision pairs)";
}

}  // namespace apfstar
