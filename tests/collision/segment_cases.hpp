// Seeded random segments with obstacles near the swept arm, certified by check_segment and
// re-checked by dense sampling: the shared harness of the motion-check tests (any robot).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "test_support.hpp"

namespace apfstar::test {

/// Dense independent check: every `step_rad` of the largest joint motion.
inline bool dense_free(const CollisionModel& model, const Joints& a, const Joints& b, double step_rad) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / step_rad)));
  for (int i = 0; i <= n; ++i) {
    if (!(model.clearance_m(a + (double(i) / n) * (b - a)) > 0.0)) return false;
  }
  return true;
}

struct SegmentCounts {
  int cases = 0;
  int certified_free = 0;
  int rejected = 0;
  int dense_colliding = 0;
};

/// `n` segments of up to 20 deg per joint; 1-3 spheres (3 mm to 8 cm, some thin) near a point the
/// arm sweeps through, so that both outcomes occur. Fails the test at the first segment certified
/// free that dense sampling at 0.01 deg finds colliding.
inline void certify_random_segments(const Robot& robot, std::uint64_t seed, int n, SegmentCounts& out) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> delta(-deg_to_rad(20), deg_to_rad(20)), u(0, 1), rad(0.003, 0.08),
      offset(-0.15, 0.15);
  const int ncaps = static_cast<int>(robot.capsules.size());
  ASSERT_GT(ncaps, 0);
  const CollisionModel probe(robot, {});
  out = {};
  for (int k = 0; k < n; ++k) {
    const Joints a = random_joints(robot, rng);
    Joints b = a;
    for (int j = 0; j < kDof; ++j)
      b[j] = std::clamp(a[j] + delta(rng), robot.joints[j].min_rad, robot.joints[j].max_rad);
    LinkGeometry g;
    probe.geometry(a + u(rng) * (b - a), g);
    std::vector<Sphere> obstacles;
    for (int i = 0; i < 1 + k % 3; ++i) {
      const Capsule& c = g.capsules[k % ncaps];
      const Vec3 p = c.a_m + u(rng) * (c.b_m - c.a_m) + Vec3(offset(rng), offset(rng), offset(rng));
      obstacles.push_back({p, rad(rng)});
    }
    const CollisionModel model(robot, obstacles);
    const SegmentCheck check = check_segment(model, a, b);
    const bool dense = dense_free(model, a, b, deg_to_rad(0.01));
    ++out.cases;
    if (check.collision_free) {
      ++out.certified_free;
      ASSERT_TRUE(dense) << robot.name << ": certified free but dense sampling collides, case " << k;
      ASSERT_GT(check.min_clearance_m, 0.0);
    } else {
      ++out.rejected;
    }
    if (!dense) ++out.dense_colliding;
  }
}

}  // namespace apfstar::test
