#include "apfstar/kinematics/jacobian.hpp"

namespace apfstar {

Jacobian6 flange_jacobian(const ForwardKinematics& fk, const FrameSet& frames) {
  Jacobian6 j;
  const Vec3& tip = frames[kDof].origin_m;
  for (int i = 0; i < kDof; ++i) {
    const JointAxis a = fk.joint_axis(frames, i);
    j.block<3, 1>(0, i) = a.direction.cross(tip - a.point_m);
    j.block<3, 1>(3, i) = a.direction;
  }
  return j;
}

PositionJacobian point_jacobian(const ForwardKinematics& fk, const FrameSet& frames, int link, const Vec3& point_m) {
  PositionJacobian j = PositionJacobian::Zero();
  for (int i = 0; i < link && i < kDof; ++i) {
    const JointAxis a = fk.joint_axis(frames, i);
    j.col(i) = a.direction.cross(point_m - a.point_m);
  }
  return j;
}

}  // namespace apfstar
