// Forward kinematics against hand-computed poses and an independent second method.
#include "apfstar/kinematics/forward.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "apfstar/kinematics/fast_trig.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

// The second method: the paper's Eq. (1) as literal Eigen 4x4 products, std::sin/std::cos.
Eigen::Matrix4d naive_flange(const Robot& robot, const Joints& q, int up_to = kDof) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int i = 0; i < up_to; ++i) {
    const DhJoint& j = robot.joints[i];
    const Eigen::Affine3d a = Eigen::AngleAxisd(q[i] + j.offset_rad, Vec3::UnitZ()) *
                              Eigen::Translation3d(0, 0, j.d_m) * Eigen::Translation3d(j.a_m, 0, 0) *
                              Eigen::AngleAxisd(j.alpha_rad, Vec3::UnitX());
    t = t * a.matrix();
  }
  return t;
}

TEST(ForwardKinematics, HomePutsTheIrb120FlangeAtItsDataSheetPose) {
  const ForwardKinematics fk(irb120());
  const FrameSet f = fk.frames(Joints::Zero());
  EXPECT_NEAR(f[6].origin_m.x(), 0.374, 1e-15);
  EXPECT_NEAR(f[6].origin_m.y(), 0.0, 1e-15);
  EXPECT_NEAR(f[6].origin_m.z(), 0.630, 1e-15);
  // Wrist centre (frame 4 and 5 origins) at (0.302, 0, 0.630); shoulder at z = 0.29.
  EXPECT_NEAR((f[4].origin_m - Vec3(0.302, 0, 0.630)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f[1].origin_m - Vec3(0, 0, 0.29)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f[2].origin_m - Vec3(0, 0, 0.56)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f[3].origin_m - Vec3(0, 0, 0.63)).norm(), 0.0, 1e-15);
  // At home the flange's z axis points along +x of the base (tool pointing forward).
  EXPECT_NEAR((f[6].rotation.col(2) - Vec3::UnitX()).norm(), 0.0, 1e-15);
}

TEST(ForwardKinematics, HandComputedConfigurations) {
  const ForwardKinematics fk(irb120());
  Joints q = Joints::Zero();
  // Joint 1 at +90 deg swings the home pose onto the +y axis.
  q[0] = deg_to_rad(90);
  EXPECT_NEAR((fk.flange_position(q) - Vec3(0, 0.374, 0.630)).norm(), 0, 1e-15);
  // Joint 2 at +90 deg lays the upper arm forward: shoulder (0,0,0.29), elbow (0.27,0,0.29),
  // the forearm then points down: wrist centre at (0.27 + 0.07, 0, 0.29 - 0.302).
  q.setZero();
  q[1] = deg_to_rad(90);
  EXPECT_NEAR((fk.frames(q)[4].origin_m - Vec3(0.34, 0, -0.012)).norm(), 0, 1e-15);
  EXPECT_NEAR((fk.flange_position(q) - Vec3(0.34, 0, -0.084)).norm(), 0, 1e-15);
  // Joint 5 at -90 deg points the flange straight up from the wrist centre.
  q.setZero();
  q[4] = deg_to_rad(-90);
  EXPECT_NEAR((fk.flange_position(q) - Vec3(0.302, 0, 0.702)).norm(), 0, 1e-15);
  // Joint 3 at -90 deg turns the elbow L rigidly: the 0.07 offset now points back (-x) and the
  // forearm up: wrist centre at (-0.07, 0, 0.56 + 0.302).
  q.setZero();
  q[2] = deg_to_rad(-90);
  EXPECT_NEAR((fk.frames(q)[4].origin_m - Vec3(-0.07, 0, 0.862)).norm(), 0, 1e-15);
}

/// The IRB120 twists by 0 and +-90 deg only (the kernel's shortcuts); this robot has every kind,
/// the general one (30 and -45 deg) included, and offsets.
Robot every_twist_robot() {
  Robot r = irb120();
  const double alpha_deg[kDof] = {30, -90, 0, 90, -45, 0};
  for (int i = 0; i < kDof; ++i) {
    r.joints[i].alpha_rad = deg_to_rad(alpha_deg[i]);
    r.joints[i].offset_rad = 0.1 * i;
  }
  return r;
}

TEST(ForwardKinematics, AgreesWithLiteralEigenProductsOnRandomConfigurations) {
  for (const Robot& robot : {irb120(), every_twist_robot()}) {
    const ForwardKinematics fk(robot);
    std::mt19937_64 rng(20261212);
    const int n = test::scaled(10000);
    for (int k = 0; k < n; ++k) {
      const Joints q = test::random_joints(robot, rng);
      const FrameSet f = fk.frames(q);
      for (int i = 1; i <= kDof; ++i) {
        const Eigen::Matrix4d t = naive_flange(robot, q, i);
        ASSERT_LT((f[i].origin_m - t.block<3, 1>(0, 3)).norm(), 1e-14) << "frame " << i << " q " << q.transpose();
        ASSERT_LT((f[i].rotation - t.block<3, 3>(0, 0)).norm(), 1e-14) << "frame " << i;
      }
    }
  }
}

/// The IRB120 with other twists: the patterns the batch compiles (IRB120's own, mirrored, PUMA
/// 560, Universal Robots) and two it does not (the general block).
std::vector<Robot> twist_pattern_robots() {
  std::vector<Robot> robots{irb120(), every_twist_robot()};
  const double patterns_deg[][kDof] = {
      {90, 0, 90, -90, 90, 0}, {90, 0, -90, 90, -90, 0}, {90, 0, 0, 90, -90, 0}, {0, 90, 0, -90, 0, 90}};
  for (const auto& alpha_deg : patterns_deg) {
    Robot r = irb120();
    for (int i = 0; i < kDof; ++i) r.joints[i].alpha_rad = deg_to_rad(alpha_deg[i]);
    robots.push_back(r);
  }
  return robots;
}

TEST(ForwardKinematics, BatchEqualsOneByOne) {
  for (const Robot& robot : twist_pattern_robots()) {
    const ForwardKinematics fk(robot);
    std::mt19937_64 rng(7);
    std::vector<Joints> qs(257);
    for (auto& q : qs) q = test::random_joints(robot, rng);
    // Bit for bit, for every length (whole vectorized blocks and each remainder), angles beyond
    // +-360 deg included (the wrist's range) and one out of the fast sine's range.
    qs[5][5] = 7.0;
    qs[9][0] = 2e5;
    for (std::size_t n = 0; n <= qs.size(); n += (n < 12 ? 1 : 61)) {
      std::vector<Vec3> out(n);
      fk.flange_positions(std::span(qs).first(n), out);
      for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(out[k], fk.flange_position(qs[k])) << n << " " << k;
    }
  }
}

TEST(FastTrig, WithinTwoUlpOfTheStandardLibrary) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> small(-20.0, 20.0), large(-1e5, 1e5);
  const int n = test::scaled(200000);
  for (int k = 0; k < n; ++k) {
    const double x = (k % 4 == 0) ? large(rng) : small(rng);
    double s = 0, c = 0;
    sincos_fast(x, s, c);
    ASSERT_NEAR(s, std::sin(x), 4.5e-16) << x;
    ASSERT_NEAR(c, std::cos(x), 4.5e-16) << x;
  }
  // Exact points and the fallback branch.
  double s = 1, c = 0;
  sincos_fast(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  sincos_fast(1e9, s, c);
  EXPECT_EQ(s, std::sin(1e9));
  sincos_fast(std::nan(""), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

TEST(FastTrig, TheArrayFormGivesTheScalarValuesInEveryQuadrant) {
  // Quadrant boundaries (multiples of pi/4 and their neighbours), signed zeros, and a run with
  // one out-of-range value, which sends the whole array through the checked path.
  std::vector<double> x;
  for (int k = -16; k <= 16; ++k) {
    const double b = k * (kPi / 4.0);
    for (const double e : {-1e-12, 0.0, 1e-12}) x.push_back(b + e);
  }
  x.push_back(-0.0);
  x.push_back(1e5);
  x.push_back(-1e5);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int k = 0; k < test::scaled(20000); ++k) x.push_back(u(rng));
  for (const bool with_large : {false, true}) {
    if (with_large) x.push_back(3e7);
    std::vector<double> s(x.size()), c(x.size());
    sincos_fast(x.data(), s.data(), c.data(), x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      double si = 0, ci = 0;
      sincos_fast(x[i], si, ci);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(s[i]), std::bit_cast<std::uint64_t>(si)) << x[i];
      ASSERT_EQ(std::bit_cast<std::uint64_t>(c[i]), std::bit_cast<std::uint64_t>(ci)) << x[i];
      ASSERT_NEAR(si, std::sin(x[i]), 4.5e-16) << x[i];
      ASSERT_NEAR(ci, std::cos(x[i]), 4.5e-16) << x[i];
    }
  }
}

}  // namespace
}  // namespace apfstar
