// The tool centre point (TCP): a frame fixed in the flange frame (a scenario's `tool.tcp`), the
// point and orientation that targets, `fk`, `ik` and the task reports speak of. The identity
// frame is the flange itself. Its inverse kinematics go through the flange's (inverse.hpp).
#pragma once

#include <vector>

#include "apfstar/kinematics/forward.hpp"

namespace apfstar {

/// How far the TCP may be from the flange's origin (m): a tool is held by the flange, and beyond
/// this a typo (millimetres for metres) is more likely than a tool (docs/file-formats.md).
inline constexpr double kMaxTcpOffsetM = 0.5;

/// The TCP's pose in the base frame at q: flange(q) * tcp.
[[nodiscard]] Frame tcp_pose(const ForwardKinematics& fk, const Frame& tcp, const Joints& q);

/// The flange pose that puts the TCP at `tcp_target`: tcp_target * tcp^-1.
[[nodiscard]] Frame flange_pose_for_tcp(const Frame& tcp_target, const Frame& tcp);

/// Every solution (within the limits) that puts the TCP at `tcp_target`, closest to `reference`
/// first (solve_pose of flange_pose_for_tcp).
[[nodiscard]] std::vector<Joints> solve_tcp_pose(const Robot& robot, const Frame& tcp, const Frame& tcp_target,
                                                 const Joints& reference);

/// Position-only IK of the TCP's origin. For a TCP on the flange's origin, solve_position. Else
/// the rule of solve_position carried over to the TCP: keep the reference's flange orientation,
/// then that orientation turned by the shortest rotation of its z axis onto each of a fixed set of
/// 70 directions (the axes, then 64 of a Fibonacci sphere); the first orientation with any
/// solution gives all of its solutions, closest to the reference first. Empty when none does.
[[nodiscard]] std::vector<Joints> solve_tcp_position(const Robot& robot, const Frame& tcp, const Vec3& position_m,
                                                     const Joints& reference);

/// The TCP's path length (m) along a joint path, each straight joint segment subdivided as
/// flange_path_length_m does (no joint more than 0.25 deg between samples).
[[nodiscard]] double tcp_path_length_m(const ForwardKinematics& fk, const Frame& tcp, const std::vector<Joints>& path);

/// The angle (rad) of the rotation between two orientations, in [0, pi].
[[nodiscard]] double rotation_angle_rad(const Mat3& a, const Mat3& b);

}  // namespace apfstar
