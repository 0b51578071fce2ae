// The tool centre point (kinematics/tcp.hpp): its pose against a DH forward kinematics written
// here, and its IK round trips on seeded random configurations.
#include "apfstar/kinematics/tcp.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"

namespace apfstar {
namespace {

Eigen::Isometry3d dh_flange(const Robot& robot, const Joints& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kDof; ++i) {
    const DhJoint& j = robot.joints[static_cast<std::size_t>(i)];
    t = t * Eigen::AngleAxisd(q[i] + j.offset_rad, Vec3::UnitZ()) * Eigen::Translation3d(j.a_m, 0, j.d_m) *
        Eigen::AngleAxisd(j.alpha_rad, Vec3::UnitX());
  }
  return t;
}

Frame random_tcp(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  Frame tcp;
  tcp.origin_m = Vec3(u(rng), u(rng), 0.05 + u(rng) + 0.1);
  Eigen::Quaterniond q(1.0 + u(rng), u(rng), u(rng), u(rng));
  tcp.rotation = q.normalized().toRotationMatrix();
  return tcp;
}

TEST(Tcp, PoseIsTheFlangeTimesTheTcp) {
  const Robot robot = irb120();
  const ForwardKinematics fk(robot);
  std::mt19937_64 rng(118);
  for (int n = 0; n < test::scaled(200); ++n) {
    const Joints q = test::random_joints(robot, rng);
    const Frame tcp = random_tcp(rng);
    const Eigen::Isometry3d want = dh_flange(robot, q) * tcp.isometry();
    const Frame got = tcp_pose(fk, tcp, q);
    EXPECT_LT((got.origin_m - want.translation()).norm(), 1e-12);
    EXPECT_LT(rotation_angle_rad(got.rotation, want.linear()), 1e-9);
    // The flange pose for that TCP pose is the flange's.
    const Frame flange = flange_pose_for_tcp(got, tcp);
    EXPECT_LT((flange.origin_m - dh_flange(robot, q).translation()).norm(), 1e-12);
  }
}

TEST(Tcp, PoseIkRoundTripsEverySolution) {
  const Robot robot = irb120();
  std::mt19937_64 rng(218);
  for (int n = 0; n < test::scaled(200); ++n) {
    const Joints q = test::random_joints(robot, rng);
    const Frame tcp = random_tcp(rng);
    const Eigen::Isometry3d target = dh_flange(robot, q) * tcp.isometry();
    const std::vector<Joints> sols =
        solve_tcp_pose(robot, tcp, Frame{target.linear(), target.translation()}, Joints::Zero());
    ASSERT_FALSE(sols.empty()) << "q itself is a solution";
    for (const Joints& s : sols) {
      const Eigen::Isometry3d at = dh_flange(robot, s) * tcp.isometry();
      EXPECT_LT((at.translation() - target.translation()).norm(), 1e-9);
      EXPECT_LT(rotation_angle_rad(at.linear(), target.linear()), 1e-9);
    }
  }
}

TEST(Tcp, PositionIkPutsTheTcpOnThePosition) {
  const Robot robot = irb120();
  std::mt19937_64 rng(318);
  int solved = 0;
  for (int n = 0; n < test::scaled(100); ++n) {
    const Joints q = test::random_joints(robot, rng);
    const Frame tcp = random_tcp(rng);
    const Vec3 p = (dh_flange(robot, q) * tcp.isometry()).translation();
    const std::vector<Joints> sols = solve_tcp_position(robot, tcp, p, Joints::Zero());
    solved += sols.empty() ? 0 : 1;
    for (const Joints& s : sols) {
      EXPECT_TRUE(robot.within_limits(s, 1e-9));
      EXPECT_LT(((dh_flange(robot, s) * tcp.isometry()).translation() - p).norm(), 1e-9);
    }
  }
  EXPECT_GT(solved, test::scaled(100) * 9 / 10) << "nearly every reachable position is found";
}

TEST(Tcp, PathLengthOfAnIdentityTcpIsTheFlanges) {
  const Robot robot = irb120();
  const ForwardKinematics fk(robot);
  const std::vector<Joints> path = {Joints::Zero(), Joints::Constant(0.3), Joints::Constant(-0.2)};
  double flange = 0.0;
  // A fine polyline of the flange, independent of the subdivision rule.
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    Vec3 prev = dh_flange(robot, path[k]).translation();
    for (int i = 1; i <= 20000; ++i) {
      const Vec3 p = dh_flange(robot, Joints(path[k] + (i / 20000.0) * (path[k + 1] - path[k]))).translation();
      flange += (p - prev).norm();
      prev = p;
    }
  }
  EXPECT_NEAR(tcp_path_length_m(fk, Frame{}, path), flange, 1e-4 * flange);
}

}  // namespace
}  // namespace apfstar
