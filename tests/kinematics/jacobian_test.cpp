// Jacobians against central finite differences of forward kinematics.
#include "apfstar/kinematics/jacobian.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"

namespace apfstar {
namespace {

// Angular velocity from a finite rotation difference: vee(R(q+h) R(q-h)^T) / 2h.
Vec3 rotation_rate(const Mat3& plus, const Mat3& minus, double h) {
  const Eigen::AngleAxisd aa(plus * minus.transpose());
  return aa.axis() * aa.angle() / (2 * h);
}

TEST(Jacobian, FlangeJacobianMatchesFiniteDifferences) {
  const Robot robot = irb120();
  const ForwardKinematics fk(robot);
  std::mt19937_64 rng(11);
  const double h = 1e-6;
  for (int k = 0; k < test::scaled(2000); ++k) {
    const Joints q = test::random_joints(robot, rng);
    const Jacobian6 j = flange_jacobian(fk, fk.frames(q));
    for (int i = 0; i < kDof; ++i) {
      Joints qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Frame fp = fk.flange(qp), fm = fk.flange(qm);
      const Vec3 v = (fp.origin_m - fm.origin_m) / (2 * h);
      ASSERT_LT((j.block<3, 1>(0, i) - v).norm(), 1e-8) << "joint " << i;
      ASSERT_LT((j.block<3, 1>(3, i) - rotation_rate(fp.rotation, fm.rotation, h)).norm(), 1e-8);
    }
  }
}

TEST(Jacobian, PointJacobianOfAPointFixedOnEachLink) {
  const Robot robot = irb120();
  const ForwardKinematics fk(robot);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const double h = 1e-6;
  for (int k = 0; k < test::scaled(2000); ++k) {
    const Joints q = test::random_joints(robot, rng);
    const FrameSet f = fk.frames(q);
    const int link = k % (kDof + 1);
    const Vec3 local(u(rng), u(rng), u(rng));
    const PositionJacobian j = point_jacobian(fk, f, link, f[link].apply(local));
    for (int i = 0; i < kDof; ++i) {
      Joints qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Vec3 v = (fk.frames(qp)[link].apply(local) - fk.frames(qm)[link].apply(local)) / (2 * h);
      ASSERT_LT((j.col(i) - v).norm(), 1e-8) << "link " << link << " joint " << i;
      if (i >= link) {
        ASSERT_EQ(j.col(i).norm(), 0.0);  // later joints do not move the link
      }
    }
  }
}

TEST(Jacobian, PointJacobianOfTheFlangeIsTheLinearPartOfTheGeometricOne) {
  const ForwardKinematics fk(irb120());
  const FrameSet f = fk.frames((Joints() << 0.1, -0.4, 0.3, 1.0, -0.7, 2.0).finished());
  EXPECT_LT((point_jacobian(fk, f, kDof, f[kDof].origin_m) - flange_jacobian(fk, f).topRows<3>()).norm(),
            1e-15);
}

}  // namespace
}  // namespace apfstar
