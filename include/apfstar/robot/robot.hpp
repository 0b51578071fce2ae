// The immutable description of a 6-axis serial robot, in one of two kinematic forms:
//  * standard DH (the paper's Eq. 1), the default:
//      T(i-1, i) = Rotz(theta_i) * Transz(d_i) * Transx(a_i) * Rotx(alpha_i),
//      theta_i = q_i + offset_i  (q = 0 is the robot's home);
//  * a general joint-origin chain (Robot::chain, e.g. from a URDF file):
//      T(i-1, i) = Origin_i * Rot(axis_i, q_i),  and frame 6 = T(0, 6) * Tip.
// In both, joint i (1-based) moves frames i..6 and frame 0 is the base.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "apfstar/core/types.hpp"

namespace apfstar {

/// One row of the DH table plus the joint's limits.
struct DhJoint {
  std::string name;
  double d_m = 0.0;
  double a_m = 0.0;
  double alpha_rad = 0.0;
  double offset_rad = 0.0;  ///< theta_i = q_i + offset_rad
  double min_rad = -kPi;
  double max_rad = kPi;
  double max_velocity_rad_s = 1.0;
  double max_acceleration_rad_s2 = 1.0;
};

/// A capsule (segment + radius) fixed in DH frame `frame` (0 = base, i = link i).
struct LinkCapsule {
  std::string name;
  int frame = 0;
  Vec3 start_m = Vec3::Zero();  ///< segment end point in the frame's coordinates
  Vec3 end_m = Vec3::Zero();
  double radius_m = 0.0;
};

/// One actuated revolute joint of a general chain: the child frame at q_i = 0 in the parent
/// frame, and the unit axis, in the child frame, the joint turns about (through its origin).
struct ChainJoint {
  Frame origin;
  Vec3 axis = Vec3::UnitZ();
};

/// A serial chain given by joint origins (URDF style). Frames 1..5 are the child link frames of
/// joints 1..5; frame 6 is the child link frame of joint 6 times `tip` (the fixed joints after
/// joint 6, identity if none), the flange. Fixed joints between revolute ones are folded into
/// the next origin.
struct JointChain {
  std::array<ChainJoint, kDof> joints;
  Frame tip;
};

struct Robot {
  std::string name;
  /// Names, limits and rates of the six joints; the DH numbers (d, a, alpha, offset) only when
  /// `chain` is empty (with a chain they are zero and unused).
  std::array<DhJoint, kDof> joints;
  /// When set, the kinematics is this chain, not DH (ForwardKinematics branches on it).
  std::optional<JointChain> chain;
  /// Moving link capsules, in chain order. Checked against obstacles (Eq. 5).
  std::vector<LinkCapsule> capsules;
  /// The static base column (frame 0). Obstacles may not intersect it; it never moves.
  LinkCapsule base_column;
  /// False (the default): the collision model checks every pair of bodies (base column, link
  /// capsules, tool) that is neither rigid nor joined (collision/self_pairs.hpp). True: exactly
  /// the pairs below, as a robot file's `self_collision` list gives them (Eq. 6).
  bool self_pairs_given = false;
  /// Pairs of indices into `capsules` checked for self-collision, when self_pairs_given.
  std::vector<std::array<int, 2>> self_collision_pairs;
  /// Indices into `capsules` checked against the base column, when self_pairs_given.
  std::vector<int> base_collision_capsules;

  [[nodiscard]] Joints lower_limits() const;
  [[nodiscard]] Joints upper_limits() const;
  [[nodiscard]] bool within_limits(const Joints& q, double tolerance_rad = 0.0) const;
  /// Index of the first joint outside its limits, or -1.
  [[nodiscard]] int first_joint_outside_limits(const Joints& q, double tolerance_rad = 0.0) const;
};

/// Largest distance from joint j's axis (0-based; joint j moves frames j+1..6) of any point of
/// capsule `c`, over all configurations: the per-joint rate of the certified motion check
/// (metres per radian). 0 when the capsule's frame is not moved by joint j.
[[nodiscard]] double joint_motion_bound_m(const Robot& robot, const LinkCapsule& c, int j);

/// The ABB IRB120 of the paper's Table 1, with its collision capsules
/// (see docs/paper-notes.md for the source of every number).
[[nodiscard]] Robot irb120();

}  // namespace apfstar
