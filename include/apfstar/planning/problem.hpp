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

}  // namespace apfstar
