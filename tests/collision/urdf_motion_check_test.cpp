// The certified motion check of URDF robots (general joint-origin chains): the per-joint motion
// bounds hold in every sampled configuration, and the check never calls free what dense sampling
// finds colliding.
#include <gtest/gtest.h>

#include <random>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/io/urdf_file.hpp"
#include "collision/segment_cases.hpp"
#include "robot/urdf_fixtures.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

Robot general_robot() { return parse_urdf_text(test::general_chain_urdf(test::general_chain()), "general.urdf"); }

double line_distance(const Vec3& x, const JointAxis& a) {
  const Vec3 w = x - a.point_m;
  return (w - w.dot(a.direction) * a.direction).norm();
}

void expect_bounds_hold(const Robot& robot, std::uint64_t seed) {
  ASSERT_FALSE(robot.capsules.empty());
  const ForwardKinematics fk(robot);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  double tightest = 1e9;  // smallest slack seen, to show the bound is not vacuous
  for (int k = 0; k < test::scaled(5000); ++k) {
    const Joints q = test::random_joints(robot, rng);
    const FrameSet f = fk.frames(q);
    for (const LinkCapsule& c : robot.capsules) {
      const Vec3 p = f[c.frame].apply(c.start_m + u(rng) * (c.end_m - c.start_m));
      for (int j = 0; j < kDof; ++j) {
        const double bound = joint_motion_bound_m(robot, c, j);
        if (c.frame <= j) {
          EXPECT_EQ(bound, 0.0);
          continue;
        }
        const double d = line_distance(p, fk.joint_axis(f, j));
        ASSERT_LE(d, bound + 1e-12) << c.name << " joint " << j;
        tightest = std::min(tightest, bound - d);
      }
    }
  }
  EXPECT_LT(tightest, 0.05);
}

TEST(UrdfMotionCheck, PerJointBoundsHoldEverywhere) {
  expect_bounds_hold(load_urdf_file(test::irb120_urdf_path()), 1);
  expect_bounds_hold(general_robot(), 2);
}

void expect_never_free_when_dense_collides(const Robot& robot, std::uint64_t seed) {
  const int n = test::scaled(3000);
  test::SegmentCounts c;
  test::certify_random_segments(robot, seed, n, c);
  ASSERT_EQ(c.cases, n);
  // Both outcomes well represented, or the test proves little.
  EXPECT_GT(c.certified_free, n / 10);
  EXPECT_GT(c.dense_colliding, n / 10);
  std::printf("%s: %d of %d segments certified free, %d colliding by dense sampling\n", robot.name.c_str(),
              c.certified_free, n, c.dense_colliding);
}

TEST(UrdfMotionCheck, Irb120UrdfNeverCallsFreeWhatDenseSamplingFindsColliding) {
  expect_never_free_when_dense_collides(load_urdf_file(test::irb120_urdf_path()), 42);
}

TEST(UrdfMotionCheck, GeneralChainNeverCallsFreeWhatDenseSamplingFindsColliding) {
  expect_never_free_when_dense_collides(general_robot(), 43);
}

TEST(UrdfMotionCheck, Irb120UrdfCapsulesAreTheDhModelsInEveryConfiguration) {
  const CollisionModel dh(irb120(), {}), urdf(load_urdf_file(test::irb120_urdf_path()), {});
  ASSERT_EQ(dh.capsules().size(), urdf.capsules().size());
  ASSERT_EQ(dh.self_pairs(), urdf.self_pairs());
  std::mt19937_64 rng(9);
  LinkGeometry a, b;
  double worst = 0;
  for (int k = 0; k < test::scaled(2000); ++k) {
    const Joints q = test::random_joints(irb120(), rng);
    dh.geometry(q, a);
    urdf.geometry(q, b);
    for (std::size_t i = 0; i < dh.capsules().size(); ++i) {
      EXPECT_EQ(dh.capsules()[i].link.name, urdf.capsules()[i].link.name);
      worst = std::max({worst, (a.capsules[i].a_m - b.capsules[i].a_m).norm(),
                        (a.capsules[i].b_m - b.capsules[i].b_m).norm(),
                        std::fabs(a.capsules[i].radius_m - b.capsules[i].radius_m)});
    }
  }
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace apfstar
