#include "apfstar/planning/problem.hpp"

#include <utility>

namespace apfstar {

Problem make_problem(std::shared_ptr<const CollisionModel> model, const Joints& start, const Joints& goal,
                     PlannerSettings settings) {
  Problem p;
  p.goal_position_m = model->kinematics().flange_position(goal);
  p.model = std::move(model);
  p.start = start;
  p.goal = goal;
  p.settings = std::move(settings);
  return p;
}

}  // namespace apfstar
