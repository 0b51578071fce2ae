// Every planner by name: ours (planning/) and OMPL's baselines (baselines/). The one place that
// knows both, so that neither layer includes the other.
#pragma once

#include <string>
#include <vector>

#include "apfstar/planning/problem.hpp"
#include "apfstar/planning/result.hpp"

namespace apfstar {

/// The planner names `plan --planner` and a scenario's `planner.name` accept: ours first, then
/// the OMPL baselines.
[[nodiscard]] const std::vector<std::string>& planner_names();

/// Dispatches on problem.settings.name (one of planner_names()); an unknown name is a failed
/// result that says so.
[[nodiscard]] PlanResult plan(const Problem& problem);

}  // namespace apfstar
