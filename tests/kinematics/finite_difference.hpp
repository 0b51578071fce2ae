// Jacobians by central finite differences of forward kinematics: the reference the analytic
// Jacobians (DH and URDF chains) are checked against.
#pragma once

#include <Eigen/Geometry>

#include "apfstar/kinematics/forward.hpp"
#include "apfstar/kinematics/jacobian.hpp"

namespace apfstar::test {

/// Step (rad): the differences then agree with the analytic Jacobians to 1e-8.
inline constexpr double kFiniteDifferenceStep = 1e-6;

/// Angular velocity from two orientations h either side: vee(R(q+h) R(q-h)^T) / 2h.
inline Vec3 rotation_rate(const Mat3& plus, const Mat3& minus, double h) {
  const Eigen::AngleAxisd aa(plus * minus.transpose());
  return aa.axis() * aa.angle() / (2 * h);
}

/// Calls column(i, frames at q + h e_i, frames at q - h e_i) for each joint i.
template <class Column>
void central_differences(const ForwardKinematics& fk, const Joints& q, Column&& column) {
  for (int i = 0; i < kDof; ++i) {
    Joints qp = q, qm = q;
    qp[i] += kFiniteDifferenceStep;
    qm[i] -= kFiniteDifferenceStep;
    column(i, fk.frames(qp), fk.frames(qm));
  }
}

/// The flange's geometric Jacobian: linear velocity on top, angular below.
inline Jacobian6 finite_difference_flange_jacobian(const ForwardKinematics& fk, const Joints& q) {
  const double h = kFiniteDifferenceStep;
  Jacobian6 j;
  central_differences(fk, q, [&](int i, const FrameSet& fp, const FrameSet& fm) {
    j.block<3, 1>(0, i) = (fp[kDof].origin_m - fm[kDof].origin_m) / (2 * h);
    j.block<3, 1>(3, i) = rotation_rate(fp[kDof].rotation, fm[kDof].rotation, h);
  });
  return j;
}

/// The Jacobian of the point at `local` in link `link`'s frame.
inline PositionJacobian finite_difference_point_jacobian(const ForwardKinematics& fk, const Joints& q, int link,
                                                         const Vec3& local) {
  const double h = kFiniteDifferenceStep;
  PositionJacobian j;
  central_differences(fk, q, [&](int i, const FrameSet& fp, const FrameSet& fm) {
    j.col(i) = (fp[link].apply(local) - fm[link].apply(local)) / (2 * h);
  });
  return j;
}

}  // namespace apfstar::test
