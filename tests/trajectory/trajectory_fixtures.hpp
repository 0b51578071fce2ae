// Fixtures of the trajectory tests: seeded random scenes with random zig-zag paths whose every
// segment is certified, and independent measurements (distance to a polyline, dense clearance).
#pragma once

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/geometry/distance.hpp"
#include "apfstar/planning/path_metrics.hpp"
#include "test_support.hpp"

namespace apfstar::test {

inline double uniform_in(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

struct ZigZagCase {
  std::shared_ptr<CollisionModel> model;
  std::vector<Joints> path;  ///< 3..16 waypoints, every segment certified by check_segment
};

/// A scene of 1-6 spheres (r 0.04-0.15 m) anywhere within reach (none within 0.02 m of the base
/// column), and a random walk from a start with 0.02 m of clearance: each step a random direction
/// in joint space of 0.05-0.8 rad, within the limits and certified, up to 16 waypoints. Half the
/// spheres are put beside the walk's links after it is made, clear of it, so that some shortcuts
/// are blocked.
inline ZigZagCase random_zigzag(std::mt19937_64& rng) {
  const Robot robot = irb120();
  const Capsule column{robot.base_column.start_m, robot.base_column.end_m, robot.base_column.radius_m};
  for (;;) {
    std::vector<Sphere> spheres;
    const int n = std::uniform_int_distribution<int>(1, 3)(rng);
    for (int i = 0; i < n; ++i) {
      Sphere s;
      s.radius_m = uniform_in(rng, 0.04, 0.15);
      Vec3 v;
      do {
        v = Vec3(uniform_in(rng, -1, 1), uniform_in(rng, -1, 1), uniform_in(rng, -1, 1));
      } while (v.squaredNorm() > 1.0);
      s.center_m = Vec3(0, 0, 0.29) + 0.7 * v;
      if (capsule_sphere_distance_m(column, s) > 0.02) spheres.push_back(s);
    }
    auto model = std::make_shared<CollisionModel>(robot, spheres);
    Joints q = random_joints(robot, rng);
    if (!(model->clearance_m(q) > 0.02)) continue;
    std::vector<Joints> path{q};
    const int target = std::uniform_int_distribution<int>(3, 16)(rng);
    for (int tries = 0; tries < 200 && static_cast<int>(path.size()) < target; ++tries) {
      Joints d;
      for (int j = 0; j < kDof; ++j) d[j] = uniform_in(rng, -1, 1);
      const Joints next = path.back() + d.normalized() * uniform_in(rng, 0.05, 0.8);
      if (!robot.within_limits(next)) continue;
      if (!check_segment(*model, path.back(), next).collision_free) continue;
      path.push_back(next);
    }
    if (path.size() < 3) continue;
    // More spheres beside the walk (clear of it by 5 mm), to block some shortcuts.
    const CollisionModel bare(robot, {});
    LinkGeometry g;
    const int extra = std::uniform_int_distribution<int>(0, 3)(rng);
    for (int i = 0; i < extra; ++i) {
      const std::size_t k = std::uniform_int_distribution<std::size_t>(0, path.size() - 2)(rng);
      bare.geometry(Joints(path[k] + uniform_in(rng, 0, 1) * (path[k + 1] - path[k])), g);
      const Capsule& cap = g.capsules[std::uniform_int_distribution<std::size_t>(0, 2)(rng)];
      Sphere s;
      s.radius_m = uniform_in(rng, 0.03, 0.1);
      Vec3 dir(uniform_in(rng, -1, 1), uniform_in(rng, -1, 1), uniform_in(rng, -1, 1));
      s.center_m = cap.a_m + uniform_in(rng, 0, 1) * (cap.b_m - cap.a_m) +
                   dir.normalized() * (s.radius_m + cap.radius_m + uniform_in(rng, 0.0, 0.15));
      if (!(capsule_sphere_distance_m(column, s) > 0.02)) continue;
      std::vector<Sphere> more = spheres;
      more.push_back(s);
      auto candidate = std::make_shared<CollisionModel>(robot, more);
      MotionCheckSettings keep;
      keep.margin_m = 0.005;
      if (!check_path(*candidate, path, keep).collision_free) continue;
      spheres = std::move(more);
      model = std::move(candidate);
    }
    return {model, path};
  }
}

inline double joint_length(const std::vector<Joints>& p) {
  double s = 0;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) s += (p[k + 1] - p[k]).norm();
  return s;
}

/// Euclidean distance in joint space from q to the polyline.
inline double distance_to_polyline(const Joints& q, const std::vector<Joints>& p) {
  double best = (q - p.front()).norm();
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    const Joints d = p[k + 1] - p[k];
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((q - p[k]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (q - (p[k] + t * d)).norm());
  }
  return best;
}

}  // namespace apfstar::test
