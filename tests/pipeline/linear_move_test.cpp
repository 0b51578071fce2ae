// Linear moves of the TCP (pipeline/linear_move.hpp): seeded random lines checked against a DH
// forward kinematics written here; the workspace and collision errors by name.
#include "apfstar/pipeline/linear_move.hpp"

#include <gtest/gtest.h>

#include <random>

#include "apfstar/collision/motion_check.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

Eigen::Isometry3d dh_tcp(const Robot& robot, const Joints& q, const Frame& tcp) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kDof; ++i) {
    const DhJoint& j = robot.joints[static_cast<std::size_t>(i)];
    t = t * Eigen::AngleAxisd(q[i] + j.offset_rad, Vec3::UnitZ()) * Eigen::Translation3d(j.a_m, 0, j.d_m) *
        Eigen::AngleAxisd(j.alpha_rad, Vec3::UnitX());
  }
  return t * tcp.isometry();
}

TEST(LinearMove, EverySampleIsOnTheLineAtTheStartsOrientation) {
  const Robot robot = irb120();
  const CollisionModel model(robot, std::vector<Obstacle>{});
  Frame tcp;
  tcp.origin_m = Vec3(0, 0.01, 0.1);
  std::mt19937_64 rng(1818);
  int lines = 0;
  for (int n = 0; n < test::scaled(60); ++n) {
    const Joints q = test::random_joints(robot, rng);
    if (model.clearance_m(q) <= 0.01) continue;
    const Eigen::Isometry3d start = dh_tcp(robot, q, tcp);
    const Vec3 offset = -0.03 * start.linear().col(2);  // 3 cm back along the tool's axis
    const LinearMove m = linear_move(model, tcp, q, offset, 0.0);
    if (!m.error.empty()) continue;  // near a limit or a singularity: the error says which
    ++lines;
    ASSERT_EQ(m.path.front(), q);
    EXPECT_EQ(m.path.size(), 31u) << "one sample a millimetre";
    for (std::size_t i = 0; i < m.path.size(); ++i) {
      const Eigen::Isometry3d at = dh_tcp(robot, m.path[i], tcp);
      const Vec3 want = start.translation() + (static_cast<double>(i) / 30.0) * offset;
      EXPECT_LT((at.translation() - want).norm(), 1e-9);
      EXPECT_LT(Eigen::AngleAxisd(Mat3(at.linear().transpose() * start.linear())).angle(), 1e-9);
      if (i > 0) {
        EXPECT_LE((m.path[i] - m.path[i - 1]).cwiseAbs().maxCoeff(), kLinearMaxJointStepRad);
      }
    }
    EXPECT_TRUE(check_path(model, m.path).collision_free);
  }
  EXPECT_GT(lines, test::scaled(60) / 3);
}

TEST(LinearMove, ALineOutOfReachSaysWhereItLeavesTheWorkspace) {
  const Robot robot = irb120();
  const CollisionModel model(robot, std::vector<Obstacle>{});
  const Joints q = Joints(0, 20, 10, 0, 60, 0) * (kPi / 180.0);
  const LinearMove m = linear_move(model, Frame{}, q, Vec3(1.0, 0, 0), 0.0);
  EXPECT_NE(m.error.find("the straight line leaves the workspace at "), std::string::npos) << m.error;
}

TEST(LinearMove, ALineThroughAnObstacleNamesThePair) {
  const Robot robot = irb120();
  const Joints q = Joints(0, 20, 10, 0, 60, 0) * (kPi / 180.0);
  const Frame f = ForwardKinematics(robot).flange(q);
  const Vec3 z = f.rotation.col(2);  // ahead of the flange: free at q, on the line
  const CollisionModel model(robot, std::vector<Obstacle>{{Sphere{f.origin_m + 0.08 * z, 0.01}, "ball"}});
  ASSERT_GT(model.clearance_m(q), 0.0);
  const LinearMove m = linear_move(model, Frame{}, q, 0.15 * z, 0.005);
  EXPECT_NE(m.error.find("the straight line collides at "), std::string::npos) << m.error;
  EXPECT_NE(m.error.find("('ball')"), std::string::npos) << m.error;
}

}  // namespace
}  // namespace apfstar
