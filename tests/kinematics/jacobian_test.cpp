// Jacobians against central finite differences of forward kinematics.
#include "apfstar/kinematics/jacobian.hpp"

#include <gtest/gtest.h>

#include <random>

#include "kinematics/finite_difference.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

TEST(Jacobian, FlangeJacobianMatchesFiniteDifferences) {
  const Robot robot = irb120();
  const ForwardKinematics fk(robot);
  std::mt19937_64 rng(11);
  for (int k = 0; k < test::scaled(2000); ++k) {
    const Joints q = test::random_joints(robot, rng);
    const Jacobian6 j = flange_jacobian(fk, fk.frames(q));
    const Jacobian6 fd = test::finite_difference_flange_jacobian(fk, q);
    for (int i = 0; i < kDof; ++i) {
      ASSERT_LT((j.block<3, 1>(0, i) - fd.block<3, 1>(0, i)).norm(), 1e-8) << "joint " << i;
      ASSERT_LT((j.block<3, 1>(3, i) - fd.block<3, 1>(3, i)).norm(), 1e-8);
    }
  }
}

TEST(Jacobian, PointJacobianOfAPointFixedOnEachLink) {
  const Robot robot = irb120();
  const ForwardKinematics fk(robot);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int k = 0; k < test::scaled(2000); ++k) {
    const Joints q = test::random_joints(robot, rng);
    const FrameSet f = fk.frames(q);
    const int link = k % (kDof + 1);
    const Vec3 local(u(rng), u(rng), u(rng));
    const PositionJacobian j = point_jacobian(fk, f, link, f[link].apply(local));
    const PositionJacobian fd = test::finite_difference_point_jacobian(fk, q, link, local);
    for (int i = 0; i < kDof; ++i) {
      ASSERT_LT((j.col(i) - fd.col(i)).norm(), 1e-8) << "link " << link << " joint " << i;
      if (i >= link) {
        ASSERT_EQ(j.col(i).norm(), 0.0);  // later joints do not move the link
      }
    }
  }
}

TEST(Jacobian, PointJacobianOfTheFlangeIsTheLinearPartOfTheGeometricOne) {
  const ForwardKinematics fk(irb120());
  const FrameSet f = fk.frames((Joints() << 0.1, -0.4, 0.3, 1.0, -0.7, 2.0).finished());
  EXPECT_LT((point_jacobian(fk, f, kDof, f[kDof].origin_m) - flange_jacobian(fk, f).topRows<3>()).norm(), 1e-15);
}

}  // namespace
}  // namespace apfstar
