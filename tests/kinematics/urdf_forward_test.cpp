// Forward kinematics and Jacobians of URDF robots: the shipped IRB120 URDF against the DH model
// (the paper's Table 1), and a general chain against plain Eigen products of its joint origins.
#include <gtest/gtest.h>

#include <random>

#include "apfstar/io/urdf_file.hpp"
#include "apfstar/kinematics/forward.hpp"
#include "apfstar/kinematics/inverse.hpp"
#include "apfstar/kinematics/jacobian.hpp"
#include "kinematics/finite_difference.hpp"
#include "robot/urdf_fixtures.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

double rotation_error(const Mat3& a, const Mat3& b) { return (a - b).cwiseAbs().maxCoeff(); }

TEST(UrdfForward, Irb120UrdfGivesTheDhModelsFramesOnTenThousandConfigurations) {
  const Robot dh = irb120();
  const Robot urdf = load_urdf_file(test::irb120_urdf_path());
  ASSERT_TRUE(urdf.chain.has_value());
  const ForwardKinematics fk_dh(dh), fk_urdf(urdf);
  ASSERT_TRUE(fk_urdf.is_chain());
  ASSERT_FALSE(fk_dh.is_chain());
  std::mt19937_64 rng(2024);
  double worst_m = 0, worst_rot = 0;
  const int n = test::scaled(10000);
  for (int k = 0; k < n; ++k) {
    const Joints q = test::random_joints(dh, rng);
    const FrameSet a = fk_dh.frames(q), b = fk_urdf.frames(q);
    // The flange, position and orientation.
    worst_m = std::max(worst_m, (a[kDof].origin_m - b[kDof].origin_m).norm());
    worst_rot = std::max(worst_rot, rotation_error(a[kDof].rotation, b[kDof].rotation));
    // Link frame i is DH frame i moved back by a_i along its x onto joint i's axis (the file's
    // stated convention); same rotation.
    for (int i = 1; i <= kDof; ++i) {
      const Vec3 expected = a[i].origin_m - dh.joints[i - 1].a_m * a[i].rotation.col(0);
      worst_m = std::max(worst_m, (expected - b[i].origin_m).norm());
      worst_rot = std::max(worst_rot, rotation_error(a[i].rotation, b[i].rotation));
    }
  }
  std::printf("IRB120 URDF vs DH, %d configurations: max position error %.3g m, rotation %.3g\n", n, worst_m,
              worst_rot);
  EXPECT_LT(worst_m, 1e-12);
  EXPECT_LT(worst_rot, 1e-12);
}

TEST(UrdfForward, Irb120UrdfHasTheDhModelsLimitsAndRates) {
  const Robot dh = irb120();
  const Robot urdf = load_urdf_file(test::irb120_urdf_path());
  for (int i = 0; i < kDof; ++i) {
    EXPECT_EQ(urdf.joints[i].name, dh.joints[i].name);
    EXPECT_NEAR(urdf.joints[i].min_rad, dh.joints[i].min_rad, 1e-15);
    EXPECT_NEAR(urdf.joints[i].max_rad, dh.joints[i].max_rad, 1e-15);
    EXPECT_NEAR(urdf.joints[i].max_velocity_rad_s, dh.joints[i].max_velocity_rad_s, 1e-14);
    EXPECT_NEAR(urdf.joints[i].max_acceleration_rad_s2, dh.joints[i].max_acceleration_rad_s2, 1e-12);
  }
}

TEST(UrdfForward, GeneralChainMatchesTheProductOfItsJointOrigins) {
  const test::GeneralChain spec = test::general_chain();
  const Robot r = parse_urdf_text(test::general_chain_urdf(spec), "general.urdf");
  const ForwardKinematics fk(r);
  std::mt19937_64 rng(7);
  double worst = 0;
  for (int k = 0; k < test::scaled(2000); ++k) {
    const Joints q = test::random_joints(r, rng);
    const FrameSet f = fk.frames(q);
    const auto ref = test::general_chain_frames(spec, q);
    ASSERT_EQ(ref.size(), static_cast<std::size_t>(kDof + 1));
    for (int i = 0; i <= kDof; ++i) {
      worst = std::max(worst, (f[i].origin_m - ref[i].translation()).norm());
      worst = std::max(worst, rotation_error(f[i].rotation, ref[i].linear()));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

void expect_jacobians_match_finite_differences(const Robot& robot, std::uint64_t seed) {
  const ForwardKinematics fk(robot);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int k = 0; k < test::scaled(1000); ++k) {
    const Joints q = test::random_joints(robot, rng);
    const FrameSet f = fk.frames(q);
    const Jacobian6 j = flange_jacobian(fk, f);
    const int link = k % (kDof + 1);
    const Vec3 local(u(rng), u(rng), u(rng));
    const PositionJacobian jp = point_jacobian(fk, f, link, f[link].apply(local));
    const Jacobian6 fd = test::finite_difference_flange_jacobian(fk, q);
    const PositionJacobian fdp = test::finite_difference_point_jacobian(fk, q, link, local);
    for (int i = 0; i < kDof; ++i) {
      ASSERT_LT((j.block<3, 1>(0, i) - fd.block<3, 1>(0, i)).norm(), 1e-8) << "joint " << i;
      ASSERT_LT((j.block<3, 1>(3, i) - fd.block<3, 1>(3, i)).norm(), 1e-8);
      ASSERT_LT((jp.col(i) - fdp.col(i)).norm(), 1e-8) << "link " << link << " joint " << i;
    }
  }
}

TEST(UrdfForward, JacobiansOfTheIrb120UrdfMatchFiniteDifferences) {
  expect_jacobians_match_finite_differences(load_urdf_file(test::irb120_urdf_path()), 31);
}

TEST(UrdfForward, JacobiansOfAGeneralChainWithATipMatchFiniteDifferences) {
  expect_jacobians_match_finite_differences(
      parse_urdf_text(test::general_chain_urdf(test::general_chain()), "general.urdf"), 32);
}

TEST(UrdfForward, AChainRobotUsesTheNumericIkNotTheClosedForm) {
  const Robot urdf = load_urdf_file(test::irb120_urdf_path());
  EXPECT_FALSE(ClosedFormIk::create(urdf).has_value());
  EXPECT_TRUE(ClosedFormIk::create(irb120()).has_value());
  const ForwardKinematics fk(urdf);
  std::mt19937_64 rng(5);
  int solved = 0;
  const int n = test::scaled(50);
  for (int k = 0; k < n; ++k) {
    const Joints q = test::random_joints(urdf, rng);
    const Vec3 p = fk.flange_position(q);
    const auto qs = solve_position(urdf, p, Joints::Zero());
    if (qs.empty()) continue;
    ++solved;
    EXPECT_LT((fk.flange_position(qs.front()) - p).norm(), 1e-9);
    EXPECT_TRUE(urdf.within_limits(qs.front()));
  }
  EXPECT_GE(solved, n * 9 / 10);
}

}  // namespace
}  // namespace apfstar
