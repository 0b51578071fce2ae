// Internal to the planners: the pieces every plan_* function shares (input checks, result
// assembly, the numbers in messages).
#pragma once

#include <optional>
#include <sstream>
#include <string>

#include "apfstar/core/number_text.hpp"
#include "apfstar/planning/budget.hpp"
#include "apfstar/planning/problem.hpp"
#include "apfstar/planning/result.hpp"

namespace apfstar::detail {

/// A number for a message: 3 significant digits ("0.123", "1.35e-07").
inline std::string num(double v) { return number_text(v, 3); }

/// "after 123 iterations at 0.12 m from the target"
inline std::string where_text(std::int64_t iterations, double distance_m) {
  return "after " + std::to_string(iterations) + " iteration" + (iterations == 1 ? "" : "s") + " at " +
         num(distance_m) + " m from the target";
}

/// Why the budget stopped a planner: the status and the clause for the message.
inline PlanStatus budget_status(const PlanBudget& b) {
  return b.time_spent() ? PlanStatus::kTimeBudget : PlanStatus::kIterationBudget;
}

inline double target_distance_m(const Problem& p, const Joints& q) {
  return (p.model->kinematics().flange_position(q) - p.goal_position_m).norm();
}

/// A result with the path started; an error result if the start (or, when `need_goal`, the
/// goal) is unusable: outside the limits or not collision-free.
std::optional<PlanResult> check_endpoints(const Problem& problem, const char* planner, bool need_goal);

/// Fills iterations and time.
void finish(PlanResult& r, const PlanBudget& budget);

}  // namespace apfstar::detail
