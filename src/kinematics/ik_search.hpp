// What the IK search (inverse.cpp) and its messages (inverse_messages.cpp) share. Internal to
// src/kinematics.
#pragma once

#include <vector>

#include "apfstar/robot/robot.hpp"

namespace apfstar::ik_search {

/// Necessary conditions for a flange position (closed-form structure only): distance from the
/// shoulder within [inner, reach]. `inner` is 0 where no sound bound is known (a1 != 0).
struct ReachBounds {
  double distance = 0, reach = 0, inner = 0;
};
[[nodiscard]] ReachBounds reach_bounds(const Robot& robot, const Vec3& p);

/// Fallback level 1 of the position search: the six axis directions, then 64 of a Fibonacci sphere.
[[nodiscard]] const std::vector<Vec3>& coarse_directions();
/// Fallback level 2: 4096 directions of a Fibonacci sphere (about 3.2 deg apart).
[[nodiscard]] const std::vector<Vec3>& fine_directions();

}  // namespace apfstar::ik_search
