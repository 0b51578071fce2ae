// Jacobians from the frames of forward kinematics.
#pragma once

#include "apfstar/kinematics/forward.hpp"

namespace apfstar {

using Jacobian6 = Eigen::Matrix<double, 6, kDof>;
using PositionJacobian = Eigen::Matrix<double, 3, kDof>;

/// Geometric Jacobian of the flange: rows 0-2 linear velocity (m/rad), rows 3-5 angular
/// velocity, both in the base frame. Joint i turns about fk.joint_axis (for DH, z of frame i-1).
[[nodiscard]] Jacobian6 flange_jacobian(const ForwardKinematics& fk, const FrameSet& frames);

/// 3xN position Jacobian of a point fixed on link `link` (frame `link`, 0..6), given in the
/// base frame as `point_m`. Columns of joints beyond `link` are zero.
[[nodiscard]] PositionJacobian point_jacobian(const ForwardKinematics& fk, const FrameSet& frames, int link,
                                              const Vec3& point_m);

}  // namespace apfstar
