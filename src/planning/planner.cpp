#include "apfstar/planning/planner.hpp"

#include "apfstar/collision/motion_check.hpp"
#include "planner_common.hpp"

namespace apfstar {
namespace detail {

std::optional<PlanResult> check_endpoints(const Problem& problem, const char* planner, bool need_goal) {
  const CollisionModel& model = *problem.model;
  const Robot& robot = model.robot();
  const double floor_m = problem.settings.clearance_margin_m + MotionCheckSettings{}.contact_tolerance_m;
  auto fail = [&](PlanStatus status, const std::string& message, const Joints& q) {
    PlanResult r;
    r.planner = planner;
    r.status = status;
    r.path = {q};
    r.message = message;
    return r;
  };
  const int out = robot.first_joint_outside_limits(problem.start, 1e-9);
  if (out >= 0) {
    return fail(PlanStatus::kBlocked,
                "the start configuration has joint " + std::to_string(out + 1) + " outside its limits", problem.start);
  }
  const ClosestPair s = model.closest(problem.start);
  if (!(s.distance_m > floor_m)) {
    return fail(
        PlanStatus::kBlocked,
        "the start configuration is in collision (" + model.describe(s) + ", clearance " + num(s.distance_m) + " m)",
        problem.start);
  }
  if (need_goal) {
    const int gout = robot.first_joint_outside_limits(problem.goal, 1e-9);
    if (gout >= 0) {
      return fail(PlanStatus::kNoPath,
                  "the goal configuration has joint " + std::to_string(gout + 1) + " outside its limits",
                  problem.start);
    }
    const ClosestPair g = model.closest(problem.goal);
    if (!(g.distance_m > floor_m)) {
      return fail(
          PlanStatus::kNoPath,
          "the goal configuration is in collision (" + model.describe(g) + ", clearance " + num(g.distance_m) + " m)",
          problem.start);
    }
  }
  return std::nullopt;
}

void finish(PlanResult& r, const PlanBudget& budget) {
  r.iterations = budget.iterations();
  r.planning_time_s = budget.elapsed_s();
}

}  // namespace detail

}  // namespace apfstar
