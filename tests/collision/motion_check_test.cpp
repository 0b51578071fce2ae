// The certified segment check against dense sampling: it never calls free what dense sampling
// finds colliding.
#include "apfstar/collision/motion_check.hpp"

#include <gtest/gtest.h>

#include <random>

#include "collision/segment_cases.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

TEST(MotionCheck, NeverCallsFreeWhatDenseSamplingFindsColliding) {
  const int n = test::scaled(10000);
  test::SegmentCounts c;
  test::certify_random_segments(irb120(), 42, n, c);
  ASSERT_EQ(c.cases, n);
  // Both outcomes must be well represented, or the test proves little.
  EXPECT_GT(c.certified_free, n / 5);
  EXPECT_GT(c.dense_colliding, n / 5);
  // Conservative, but not absurdly so: most segments the check rejects really collide.
  EXPECT_LT(c.rejected - c.dense_colliding, n / 20) << "rejected but dense-free: " << c.rejected - c.dense_colliding;
  std::printf("segments: %d certified free, %d rejected, %d colliding by dense sampling\n", c.certified_free,
              c.rejected, c.dense_colliding);
}

TEST(MotionCheck, ThinObstacleBetweenFarApartCheckpointsIsCaught) {
  // A 4 mm sphere just beyond the arc that the flange's cap sweeps when joint 1 turns 90 deg: it is
  // touched only within about 1.5 deg of 43 deg, so a fixed-resolution check at 10 deg steps over it.
  const Robot robot = irb120();
  const Joints a = Joints::Zero();
  Joints b = a;
  b[0] = deg_to_rad(90);
  const double angle = deg_to_rad(43);
  const double radius = 0.421;  // flange 0.374 + cap 0.045 + 0.002 of overlap at 43 deg
  const Sphere thin{Vec3(radius * std::cos(angle), radius * std::sin(angle), 0.63), 0.004};
  const CollisionModel model(robot, {thin});
  EXPECT_FALSE(check_segment(model, a, b).collision_free);
  EXPECT_FALSE(test::dense_free(model, a, b, deg_to_rad(0.01)));
  bool coarse_free = true;
  for (int i = 0; i <= 9; ++i) coarse_free = coarse_free && model.clearance_m(a + (i / 9.0) * (b - a)) > 0;
  EXPECT_TRUE(coarse_free) << "the obstacle should slip between 10-degree samples";
}

TEST(MotionCheck, ZeroLengthSegmentIsAConfigurationCheck) {
  const Robot robot = irb120();
  const CollisionModel model(robot, {{Vec3(0.374, 0, 0.63), 0.05}});
  EXPECT_FALSE(check_segment(model, Joints::Zero(), Joints::Zero()).collision_free);
  const CollisionModel empty(robot, {});
  EXPECT_TRUE(check_segment(empty, Joints::Zero(), Joints::Zero()).collision_free);
}

TEST(MotionCheck, PathCheckNamesTheFirstCollidingSegment) {
  const Robot robot = irb120();
  Joints q1 = Joints::Zero(), q2 = Joints::Zero(), q3 = Joints::Zero();
  q2[0] = deg_to_rad(30);
  q3[0] = deg_to_rad(90);
  const CollisionModel model(robot, {{Vec3(0, 0.374, 0.63), 0.03}});
  const std::vector<Joints> path = {q1, q2, q3};
  const PathCheck c = check_path(model, path);
  EXPECT_FALSE(c.collision_free);
  EXPECT_EQ(c.first_colliding_segment, 1);
  EXPECT_EQ(c.first_failure.stop_pair.kind, ClosestPair::Kind::kObstacle);
  EXPECT_GT(c.first_failure.stop_t, 0.5);
}

}  // namespace
}  // namespace apfstar
