// Our planners, each solve(problem) -> result with its settings in problem.settings. plan() by
// name, OMPL's baselines included, is registry/planners.hpp.
#pragma once

#include "apfstar/planning/problem.hpp"
#include "apfstar/planning/result.hpp"

namespace apfstar {

/// Classical APF (Eqs. 7-14) on the end effector in Cartesian space.
[[nodiscard]] PlanResult plan_apf(const Problem& problem);
/// The modified APF in joint space (Eqs. 18-21), alone.
[[nodiscard]] PlanResult plan_apf_joint(const Problem& problem);
/// Joint-space A* from start to goal (Eqs. 22-23).
[[nodiscard]] PlanResult plan_astar(const Problem& problem);
/// The paper's hybrid: modified APF, A* toward a virtual target at each local minimum, APF again.
[[nodiscard]] PlanResult plan_apf_astar(const Problem& problem);

}  // namespace apfstar
