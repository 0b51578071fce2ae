// ik_branch (kinematics/ik_branch.hpp): the branch number of a configuration is its arm/wrist
// solution's place in the closed form's order (inverse.hpp), the oracle being the closed form itself
// on an IRB120 whose limits are [-pi, pi] (one solution per branch, no 2 pi copies).
#include "apfstar/kinematics/ik_branch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "apfstar/kinematics/inverse.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

TEST(IkBranch, IsThePlaceOfTheSolutionInTheClosedFormsOrder) {
  Robot wide = irb120();
  for (DhJoint& j : wide.joints) {
    j.min_rad = -kPi;
    j.max_rad = kPi;
  }
  const auto ik = ClosedFormIk::create(wide);
  ASSERT_TRUE(ik);
  std::mt19937_64 rng(18);
  int full = 0;
  for (int n = 0; n < test::scaled(2000); ++n) {
    const Joints q = test::random_joints(wide, rng);
    IkSolutionSet set;
    ik->solve(ForwardKinematics(wide).flange(q), set);
    if (set.count != kIkBranches) continue;  // a singular pose or a value on +-pi: fewer or more
    ++full;
    for (int k = 0; k < set.count; ++k) {
      EXPECT_EQ(ik_branch(wide, set.solutions[static_cast<std::size_t>(k)]), k) << "solution " << k;
    }
  }
  EXPECT_GT(full, test::scaled(2000) / 2);
}

TEST(IkBranch, TheTwoPiCopiesOfAJointKeepTheBranch) {
  const Robot robot = irb120();
  std::mt19937_64 rng(7);
  for (int n = 0; n < test::scaled(200); ++n) {
    Joints q = test::random_joints(robot, rng);
    q[5] = std::clamp(q[5], -kPi, kPi);
    const int b = ik_branch(robot, q);
    ASSERT_GE(b, 0);
    ASSERT_LT(b, kIkBranches);
    Joints copy = q;
    copy[5] += 2 * kPi;
    EXPECT_EQ(ik_branch(robot, copy), b);
  }
}

TEST(IkBranch, ConfdataQuadrantsAreFloorsOfNinetyDegrees) {
  const Robot robot = irb120();
  const Joints q = Joints(95, 10, 0, -30, 40, -200) * (kPi / 180.0);
  const Confdata c = abb_confdata(robot, q);
  EXPECT_EQ(c.cf1, 1);
  EXPECT_EQ(c.cf4, -1);
  EXPECT_EQ(c.cf6, -3);
  EXPECT_EQ(c.cfx, ik_branch(robot, q));
  EXPECT_EQ(abb_confdata(robot, Joints::Zero()).cfx, 0) << "home: front, in front of the lower arm, axis 5 at 0";
}

TEST(IkBranch, IsMinusOneForARobotWithoutTheClosedForm) {
  Robot bent = irb120();
  bent.joints[1].alpha_rad = 0.3;  // no longer ortho-parallel
  EXPECT_EQ(ik_branch(bent, Joints::Zero()), -1);
}

}  // namespace
}  // namespace apfstar
