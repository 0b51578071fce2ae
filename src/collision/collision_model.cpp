#include "apfstar/collision/collision_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "apfstar/geometry/distance.hpp"

namespace apfstar {
namespace {

/// Largest distance of any point of `c` from joint j's axis (j = 0..5 turns frames j+1..6), in
/// every configuration, for DH and joint-origin chains alike (robot.hpp).
double motion_bound(const Robot& robot, const LinkCapsule& c, int j) {
  return joint_motion_bound_m(robot, c, j);
}

}  // namespace

CollisionModel::CollisionModel(const Robot& robot, std::vector<Sphere> obstacles,
                               std::optional<ToolCapsule> tool)
    : robot_(robot), fk_(robot), obstacles_(std::move(obstacles)) {
  for (const LinkCapsule& c : robot_.capsules) capsules_.push_back({c, true, {}});
  const int base = static_cast<int>(capsules_.size());
  capsules_.push_back({robot_.base_column, false, {}});
  for (int i = 0; i < base; ++i) obstacle_capsules_.push_back(i);
  self_pairs_ = robot_.self_collision_pairs;
  for (const auto& p : robot_.base_collision_capsules) self_pairs_.push_back({base, p});
  if (tool && tool->length_m > 0.0 && tool->radius_m > 0.0) {
    const int t = static_cast<int>(capsules_.size());
    LinkCapsule tc{"tool", kDof, Vec3(0, 0, tool->offset_m), Vec3(0, 0, tool->offset_m + tool->length_m),
                   tool->radius_m};
    capsules_.push_back({tc, true, {}});
    obstacle_capsules_.push_back(t);
    // The tool inherits the self-collision partners of the capsules on the flange's frame.
    const std::size_t n = self_pairs_.size();
    for (std::size_t k = 0; k < n; ++k) {
      for (int side = 0; side < 2; ++side) {
        const int me = self_pairs_[k][side], other = self_pairs_[k][1 - side];
        if (capsules_[me].link.frame == kDof && capsules_[me].moving) self_pairs_.push_back({other, t});
      }
    }
  }
  if (static_cast<int>(capsules_.size()) > kMaxCapsules) {
    throw std::invalid_argument("a robot may have at most " + std::to_string(kMaxCapsules - 2) +
                                " capsules");
  }
  for (ModelCapsule& c : capsules_) {
    for (int j = 0; j < kDof; ++j) c.motion_bound_m[j] = c.moving ? motion_bound(robot_, c.link, j) : 0.0;
  }
  // Static capsules (the base column) are placed once: their frame does not depend on q.
  const FrameSet home = fk_.frames(Joints::Zero());
  for (std::size_t i = 0; i < capsules_.size(); ++i) {
    const LinkCapsule& c = capsules_[i].link;
    if (!capsules_[i].moving) static_world_[i] = {home[c.frame].apply(c.start_m), home[c.frame].apply(c.end_m), c.radius_m};
  }
}

void CollisionModel::geometry(const Joints& q, LinkGeometry& out) const {
  fk_.frames(q, out.frames);
  const std::size_t n = capsules_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!capsules_[i].moving) {
      out.capsules[i] = static_world_[i];
      continue;
    }
    const LinkCapsule& c = capsules_[i].link;
    const Frame& f = out.frames[c.frame];
    out.capsules[i] = {f.apply(c.start_m), f.apply(c.end_m), c.radius_m};
  }
}

ClosestPair CollisionModel::closest(const LinkGeometry& g) const {
  ClosestPair best;
  for (const int i : obstacle_capsules_) {
    const Capsule& c = g.capsules[i];
    for (std::size_t o = 0; o < obstacles_.size(); ++o) {
      const double d = capsule_sphere_distance_m(c, obstacles_[o]);
      if (d < best.distance_m) {
        best.kind = ClosestPair::Kind::kObstacle;
        best.capsule = i;
        best.other = static_cast<int>(o);
        best.distance_m = d;
      }
    }
  }
  for (const auto& p : self_pairs_) {
    const double d = capsule_capsule_distance_m(g.capsules[p[0]], g.capsules[p[1]]);
    if (d < best.distance_m) {
      best.kind = ClosestPair::Kind::kSelf;
      best.capsule = p[0];
      best.other = p[1];
      best.distance_m = d;
    }
  }
  // The closest points of the winning pair only (the loop above compares values).
  if (best.kind == ClosestPair::Kind::kObstacle) {
    const SurfaceDistance s = capsule_sphere_distance(g.capsules[best.capsule], obstacles_[best.other]);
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
  geometry(q, g);
  double best = std::numeric_limits<double>::infinity();
  for (const int i : obstacle_capsules_) {
    for (const Sphere& s : obstacles_) best = std::min(best, capsule_sphere_distance_m(g.capsules[i], s));
  }
  for (const auto& p : self_pairs_) {
    best = std::min(best, capsule_capsule_distance_m(g.capsules[p[0]], g.capsules[p[1]]));
  }
  return best;
}

std::string CollisionModel::describe(const ClosestPair& pair) const {
  switch (pair.kind) {
    case ClosestPair::Kind::kObstacle:
      return "link '" + capsules_[pair.capsule].link.name + "' and obstacle " +
             std::to_string(pair.other + 1);
    case ClosestPair::Kind::kSelf:
      return "links '" + capsules_[pair.capsule].link.name + "' and '" +
             capsules_[pair.other].link.name + "'";
    case ClosestPair::Kind::kNone:
      break;
  }
  return "nothing (no obstacles and no self-collision pairs)";
}

}  // namespace apfstar
