// What a planner needs: start and goal configurations, the collision model, the settings.
// No file formats below this line.
#pragma once

#include <memory>
#include <string>

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/planning/settings.hpp"

namespace apfstar {

struct Problem {
  std::shared_ptr<const CollisionModel> model;  ///< shared by copies of a problem (immutable)
  Joints start = Joints::Zero();
  Joints goal = Joints::Zero();
  /// The goal's flange position: Eq. (24)'s X_t (FK of `goal` when the goal was joints).
  Vec3 goal_position_m = Vec3::Zero();
  PlannerSettings settings;
};

/// A problem by hand: `goal_position_m` is the flange position at `goal` (forward kinematics),
/// as resolve_problem (io/scenario_problem.hpp) derives it for a scenario's goal joints.
[[nodiscard]] Problem make_problem(std::shared_ptr<const CollisionModel> model, const Joints& start, const Joints& goal,
                                   PlannerSettings settings = {});

}  // namespace apfstar
