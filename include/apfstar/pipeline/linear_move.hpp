// A linear move of the TCP (a task target's `approach` or `retreat`, docs/file-formats.md): the
// TCP on a straight line at a fixed orientation, its joint path obtained by IK along the line and
// certified like every other segment.
#pragma once

#include <string>
#include <vector>

#include "apfstar/collision/collision_model.hpp"

namespace apfstar {

/// The spacing of the IK samples along a linear move (m).
inline constexpr double kLinearStepM = 0.001;
/// The most any joint may turn between two samples: more means the line passes (near) a
/// singularity, where the joints would have to jump (rad; 5 deg for 1 mm).
inline constexpr double kLinearMaxJointStepRad = 5.0 * kPi / 180.0;

struct LinearMove {
  std::vector<Joints> path;  ///< from q_from to the line's end, one sample per kLinearStepM or less
  std::string error;         ///< empty when the move is possible; else why not, and where on the line
};

/// The joint path that moves the TCP from where q_from puts it by `offset_m` (in the base frame)
/// at q_from's TCP orientation: samples at most kLinearStepM apart, each the IK solution closest
/// to the sample before (so the branch is kept), every segment certified with `clearance_m`.
/// An error: a sample the robot cannot reach ("leaves the workspace"), a joint step beyond
/// kLinearMaxJointStepRad ("crosses a singularity"), or a segment in collision (the pair named).
[[nodiscard]] LinearMove linear_move(const CollisionModel& model, const Frame& tcp, const Joints& q_from,
                                     const Vec3& offset_m, double clearance_m);

}  // namespace apfstar
