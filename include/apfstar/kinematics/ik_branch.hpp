// The IK branch of a configuration: which of the closed form's up to eight arm/wrist solutions
// (inverse.hpp, IkSolutionSet's order) it is, as a number 0..7 that a scenario's `goal_branch`
// pins (as the configuration data of an ABB robtarget pin one):
//   bit 2 (4): the shoulder is "back" (the wrist centre behind joint 1's axis, A < 0),
//   bit 1 (2): the elbow's sin(beta) < 0 (beta = theta3 + phi, docs/paper-notes.md),
//   bit 0 (1): the wrist is flipped (sin(theta5) < 0).
// Branch 0 is the closed form's first solution: shoulder front, sin(beta) >= 0, wrist unflipped.
// The +-360 deg copies of a joint belong to the same branch.
#pragma once

#include "apfstar/robot/robot.hpp"

namespace apfstar {

inline constexpr int kIkBranches = 8;

/// The branch (0..7) of q, or -1 for a robot without the closed form (a URDF chain).
[[nodiscard]] int ik_branch(const Robot& robot, const Joints& q);

/// ABB's configuration data (`confdata`) of q: cf1, cf4 and cf6 the quadrants of joints 1, 4
/// and 6 (floor(q / 90 deg): 0 for [0, 90), -1 for [-90, 0), ...), and cfx the branch, whose bits
/// are ABB's table for cfx: the wrist centre behind axis 1 (4), behind the lower arm (2), axis 5
/// negative (1). Joint values are the robot's (0 at home, as the controller counts them).
struct Confdata {
  int cf1 = 0, cf4 = 0, cf6 = 0, cfx = 0;
};
[[nodiscard]] Confdata abb_confdata(const Robot& robot, const Joints& q);

}  // namespace apfstar
