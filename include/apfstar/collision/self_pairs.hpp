// Which pairs of robot bodies (the base column, the link capsules, the tool) the self-collision
// check visits (Eq. 6): by default every pair that can change its distance and that is not joined.
#pragma once

#include <array>
#include <vector>

#include "apfstar/kinematics/forward.hpp"
#include "apfstar/robot/robot.hpp"

namespace apfstar {

/// What a pair of bodies is to the self-collision check.
enum class BodyPairKind {
  kChecked,  ///< can meet and can part: checked
  kRigid,    ///< fixed in the same frame (or both static): their distance never changes
  kJoined,   ///< in contact in every probe configuration: they meet at a joint by construction
};

struct BodyPair {
  int first = -1;  ///< index into the bodies given
  int second = -1;
  BodyPairKind kind = BodyPairKind::kChecked;
};

/// A body of the robot: a capsule in a frame of the chain (0 = the base, which never moves).
struct RobotBody {
  LinkCapsule capsule;
  bool moving = true;
};

/// The configurations that decide "joined": home (q = 0 clamped into the limits), the lower and
/// the upper limits, and kJoinedProbes more drawn from a fixed seed within the limits. A pair in
/// contact in all of them overlaps at a joint (upper arm and forearm at the elbow, forearm and
/// wrist at the wrist centre); checking it would refuse every configuration. A pair apart in any
/// one of them can part, so it can also meet unseen, and is checked.
inline constexpr int kJoinedProbes = 256;
[[nodiscard]] std::vector<Joints> joined_probe_configurations(const Robot& robot);

/// Every pair (i < k) of `bodies`, classified.
[[nodiscard]] std::vector<BodyPair> classify_body_pairs(const Robot& robot, const ForwardKinematics& fk,
                                                        const std::vector<RobotBody>& bodies);

/// The checked pairs only, in order (i, k) with i < k.
[[nodiscard]] std::vector<std::array<int, 2>> default_self_pairs(const Robot& robot, const ForwardKinematics& fk,
                                                                 const std::vector<RobotBody>& bodies);

}  // namespace apfstar
