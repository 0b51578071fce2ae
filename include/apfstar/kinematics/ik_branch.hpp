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

}  // namespace apfstar
