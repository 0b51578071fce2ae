// The collision model against hand-computed geometry and a brute-force independent clearance.
#include "apfstar/collision/collision_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "test_support.hpp"

namespace apfstar {
namespace {

// Minimum of a convex function on [0, 1]: a grid, then ternary search around the best node.
template <typename F>
double convex_min(F f) {
  const int n = 64;
  int best = 0;
  for (int i = 1; i <= n; ++i) {
    if (f(double(i) / n) < f(double(best) / n)) best = i;
  }
  double lo = std::max(0.0, (best - 1.0) / n), hi = std::min(1.0, (best + 1.0) / n);
  for (int it = 0; it < 100; ++it) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (f(m1) < f(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return f((lo + hi) / 2);
}

// Independent of the closed forms: the distance from a point of one axis to the other axis is
// convex along each axis, so nested searches find the minimum.
double sampled_capsule_sphere(const Capsule& c, const Sphere& s) {
  return convex_min([&](double t) { return (c.a_m + t * (c.b_m - c.a_m) - s.center_m).norm(); }) - c.radius_m -
         s.radius_m;
}

double sampled_capsule_capsule(const Capsule& a, const Capsule& b) {
  return convex_min([&](double u) {
    return sampled_capsule_sphere(b, Sphere{a.a_m + u * (a.b_m - a.a_m), a.radius_m});
  });
}

/// Where random_spheres puts its spheres: centres in [-xy, xy]^2 x [z_lo, z_hi], radii in [r_lo, r_hi].
struct SphereBox {
  double xy_m, z_lo_m, z_hi_m, r_lo_m, r_hi_m;
};

std::vector<Sphere> random_spheres(std::mt19937_64& rng, int n, const SphereBox& box) {
  std::uniform_real_distribution<double> xy(-box.xy_m, box.xy_m), z(box.z_lo_m, box.z_hi_m), r(box.r_lo_m, box.r_hi_m);
  std::vector<Sphere> out;
  for (int i = 0; i < n; ++i) {
    const double x = xy(rng), y = xy(rng);
    out.push_back({Vec3(x, y, z(rng)), r(rng)});
  }
  return out;
}

TEST(CollisionModel, Irb120CapsulesAtHomeSitWhereTheArmIs) {
  const CollisionModel model(irb120(), {});
  LinkGeometry g;
  model.geometry(Joints::Zero(), g);
  ASSERT_EQ(model.capsules().size(), 4u);                           // three links + the base column
  EXPECT_LT((g.capsules[0].a_m - Vec3(0, 0, 0.29)).norm(), 1e-15);  // upper arm: shoulder
  EXPECT_LT((g.capsules[0].b_m - Vec3(0, 0, 0.56)).norm(), 1e-15);  // ... to elbow
  EXPECT_LT((g.capsules[1].a_m - Vec3(0, 0, 0.63)).norm(), 1e-15);  // forearm
  EXPECT_LT((g.capsules[1].b_m - Vec3(0.302, 0, 0.63)).norm(), 1e-15);
  EXPECT_LT((g.capsules[2].a_m - Vec3(0.302, 0, 0.63)).norm(), 1e-15);  // wrist + flange
  EXPECT_LT((g.capsules[2].b_m - Vec3(0.374, 0, 0.63)).norm(), 1e-15);
  EXPECT_EQ(model.capsules()[3].moving, false);
}

TEST(CollisionModel, ClearanceIsTheSmallestPairDistanceByBruteForce) {
  const Robot robot = irb120();
  std::mt19937_64 rng(5);
  for (int k = 0; k < test::scaled(1000); ++k) {
    const std::vector<Sphere> obstacles = random_spheres(rng, 1 + k % 6, {0.7, -0.2, 1.0, 0.02, 0.15});
    const CollisionModel model(robot, obstacles, ToolCapsule{0.1, 0.02, 0.0});
    const Joints q = test::random_joints(robot, rng);
    LinkGeometry g;
    model.geometry(q, g);
    double expected = std::numeric_limits<double>::infinity();
    for (const int c : model.obstacle_capsules()) {
      for (const Sphere& s : obstacles) expected = std::min(expected, sampled_capsule_sphere(g.capsules[c], s));
    }
    for (const auto& p : model.self_pairs()) {
      expected = std::min(expected, sampled_capsule_capsule(g.capsules[p[0]], g.capsules[p[1]]));
    }
    const ClosestPair pair = model.closest(q);
    ASSERT_NEAR(pair.distance_m, expected, 1e-9) << "case " << k;
    ASSERT_EQ(model.clearance_m(q), pair.distance_m);
    // The reported points are the pair's closest axis points.
    if (pair.kind == ClosestPair::Kind::kObstacle) {
      const Sphere& s = obstacles[pair.other];
      ASSERT_NEAR((pair.on_capsule_m - s.center_m).norm() - g.capsules[pair.capsule].radius_m - s.radius_m,
                  pair.distance_m, 1e-12);
    }
  }
}

/// The pair loop's bounds reject only pairs that do not matter: every pair closer than the
/// limit is visited with its exact distance, and the clearance equals the minimum over all pairs
/// computed one by one, bit for bit.
TEST(CollisionModel, PairLoopSkipsOnlyPairsBeyondItsLimit) {
  const Robot robot = irb120();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> lim(-0.05, 0.6);
  int skipped = 0, visited = 0;
  for (int k = 0; k < test::scaled(3000); ++k) {
    const int n = 1 + k % 32;
    const std::vector<Sphere> obstacles = random_spheres(rng, n, {0.9, -0.2, 1.2, 0.01, 0.2});
    const CollisionModel model(robot, obstacles, ToolCapsule{0.1, 0.02, 0.0});
    const Joints q = test::random_joints(robot, rng);
    LinkGeometry g;
    model.geometry(q, g);
    const auto exact = [&](const PairIndex& p) {
      return p.kind == ClosestPair::Kind::kObstacle
                 ? capsule_sphere_distance_m(g.capsules[p.capsule], obstacles[p.other])
                 : capsule_capsule_distance_m(g.capsules[p.capsule], g.capsules[p.other]);
    };
    double expected = std::numeric_limits<double>::infinity();
    for (const int c : model.obstacle_capsules()) {
      for (const Sphere& s : obstacles) expected = std::min(expected, capsule_sphere_distance_m(g.capsules[c], s));
    }
    for (const auto& p : model.self_pairs()) {
      expected = std::min(expected, capsule_capsule_distance_m(g.capsules[p[0]], g.capsules[p[1]]));
    }
    ASSERT_EQ(model.clearance_m(q), expected) << "case " << k;
    ASSERT_EQ(model.clearance_m(q, g), expected) << "case " << k;
    ASSERT_EQ(model.closest(q).distance_m, expected) << "case " << k;

    const double limit = lim(rng);
    std::vector<PairIndex> seen;
    model.for_each_pair(
        g, [&](const PairIndex&) { return limit; },
        [&](const PairIndex& p, double d) {
          ASSERT_EQ(d, exact(p));
          seen.push_back(p);
        });
    const auto was_seen = [&](ClosestPair::Kind kind, int a, int b) {
      return std::any_of(seen.begin(), seen.end(),
                         [&](const PairIndex& p) { return p.kind == kind && p.capsule == a && p.other == b; });
    };
    for (const int c : model.obstacle_capsules()) {
      for (int o = 0; o < n; ++o) {
        const PairIndex p{ClosestPair::Kind::kObstacle, c, o, -1};
        const bool seen_here = was_seen(p.kind, c, o);
        ASSERT_TRUE(seen_here || !(exact(p) < limit)) << "case " << k << " capsule " << c << " obstacle " << o;
        seen_here ? ++visited : ++skipped;
      }
    }
    for (const auto& sp : model.self_pairs()) {
      const PairIndex p{ClosestPair::Kind::kSelf, sp[0], sp[1], -1};
      const bool seen_here = was_seen(p.kind, sp[0], sp[1]);
      ASSERT_TRUE(seen_here || !(exact(p) < limit)) << "case " << k << " self pair";
      seen_here ? ++visited : ++skipped;
    }
  }
  // The bounds do reject pairs (else the loop would be the plain one).
  EXPECT_GT(skipped, visited / 4) << skipped << " skipped, " << visited << " visited";
}

TEST(CollisionModel, WithAGivenListTheToolInheritsTheFlangeCapsulesSelfCollisionPartners) {
  Robot robot = irb120();
  robot.self_pairs_given = true;  // as a robot file's self_collision list (else generated: self_pairs_test)
  robot.self_collision_pairs = {{0, 2}};
  const CollisionModel model(robot, {}, ToolCapsule{0.1, 0.02, 0.0});
  // upper_arm-wrist from the robot, then upper_arm-tool inherited.
  ASSERT_EQ(model.self_pairs().size(), 2u);
  EXPECT_EQ(model.capsules()[model.self_pairs()[1][1]].link.name, "tool");
  EXPECT_EQ(model.capsules()[model.self_pairs()[1][0]].link.name, "upper_arm");
}

TEST(CollisionModel, MotionBoundsHoldForRandomJointSteps) {
  const Robot robot = irb120();
  const CollisionModel model(robot, {}, ToolCapsule{0.15, 0.02, 0.01});
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> step(-0.05, 0.05), along(0.0, 1.0);
  LinkGeometry ga, gb;
  for (int k = 0; k < test::scaled(100000); ++k) {
    const Joints q = test::random_joints(robot, rng);
    Joints d;
    for (int j = 0; j < kDof; ++j) d[j] = step(rng);
    model.geometry(q, ga);
    model.geometry(q + d, gb);
    const double t = along(rng);
    for (std::size_t c = 0; c < model.capsules().size(); ++c) {
      double bound = 0;
      for (int j = 0; j < kDof; ++j) bound += model.capsules()[c].motion_bound_m[j] * std::fabs(d[j]);
      const Vec3 pa = ga.capsules[c].a_m + t * (ga.capsules[c].b_m - ga.capsules[c].a_m);
      const Vec3 pb = gb.capsules[c].a_m + t * (gb.capsules[c].b_m - gb.capsules[c].a_m);
      // The chord of an arc is shorter than the arc, so the bound on speed bounds displacement.
      ASSERT_LE((pb - pa).norm(), bound + 1e-12) << "capsule " << c;
    }
  }
}

}  // namespace
}  // namespace apfstar
