// The modified APF in joint space (Eqs. 18-21), and `apf-joint`: that descent alone.
#include <algorithm>
#include <limits>

#include "apfstar/planning/apf.hpp"
#include "apfstar/planning/planner.hpp"
#include "planner_common.hpp"

namespace apfstar {

ModifiedApf::ModifiedApf(const Problem& problem)
    : problem_(&problem),
      potential_(*problem.model, problem.goal, problem.goal_position_m, problem.settings.field),
      connect_(goal_connect_rule(problem.settings)),
      rule_(local_minimum_rule(problem.settings)),
      motion_(motion_settings(problem.settings)),
      step_rad_(deg_to_rad(problem.settings.descent.step_deg)),
      min_step_rad_(std::min(step_rad_, deg_to_rad(problem.settings.astar.step_deg))),
      normalised_(problem.settings.descent.normalised_step),
      finish_(problem.settings.descent.straight_line_finish) {}

bool ModifiedApf::try_goal(std::vector<Joints>& path) const {
  const Joints& q = path.back();
  if (q == problem_->goal) return true;
  if (!check_segment(*problem_->model, q, problem_->goal, motion_).collision_free) return false;
  path.push_back(problem_->goal);
  return true;
}

DescentStop ModifiedApf::descend(std::vector<Joints>& path, PlanBudget& budget) const {
  const CollisionModel& model = *problem_->model;
  const Robot& robot = model.robot();
  LocalMinimumDetector detector(rule_, step_rad_);
  DescentStop out;
  Joints q = path.back();
  Joints gradient;
  std::int64_t since_try = std::numeric_limits<std::int64_t>::max();  // try at once
  for (;;) {
    if (!finish_) {  // the paper's finish: the flange within the goal tolerance
      const double error_m = (model.kinematics().flange_position(q) - problem_->goal_position_m).norm();
      if (error_m <= problem_->settings.goal_tolerance_m) {
        out.kind = DescentStop::Kind::kGoal;
        return out;
      }
    } else if (connect_.due(since_try, q, problem_->goal)) {
      since_try = 0;
      if (try_goal(path)) {
        out.kind = DescentStop::Kind::kGoal;
        return out;
      }
    }
    const double u = potential_.value_and_gradient(q, gradient);
    if (detector.push(q, u) || !(gradient.squaredNorm() > 0.0)) {
      out.kind = DescentStop::Kind::kLocalMinimum;
      return out;
    }
    if (!budget.spend()) {
      out.kind = DescentStop::Kind::kBudget;
      return out;
    }
    // Descend (the paper's Eq. 11 sign slip resolved): q - lambda grad U / |grad U|, or the
    // paper's unnormalised q - lambda grad U.
    const Joints direction = -gradient;
    double step = normalised_ ? step_rad_ : step_rad_ * gradient.norm();
    const double min_step = std::min(min_step_rad_, step);
    for (;;) {
      const Joints next = limited_step(robot, q, direction, step);
      if (next == q) {  // every joint the gradient moves is pinned at a limit
        out.kind = DescentStop::Kind::kLocalMinimum;
        return out;
      }
      const SegmentCheck check = check_segment(model, q, next, motion_);
      if (check.collision_free) {
        q = next;
        break;
      }
      step *= 0.5;
      if (step < min_step * (1.0 - 1e-9)) {
        out.kind = DescentStop::Kind::kBlocked;
        out.blocking = check.stop_pair;
        return out;
      }
    }
    path.push_back(q);
    if (since_try < std::numeric_limits<std::int64_t>::max()) ++since_try;
  }
}

PlanResult plan_apf_joint(const Problem& problem) {
  const PlannerSettings& s = problem.settings;
  PlanBudget budget(s.budget.max_iterations, s.budget.time_limit_s);
  if (auto bad = detail::check_endpoints(problem, "apf-joint", true)) return *bad;
  const ModifiedApf apf(problem);
  PlanResult r;
  r.planner = "apf-joint";
  r.path.push_back(problem.start);
  const DescentStop stop = apf.descend(r.path, budget);
  const double error = detail::target_distance_m(problem, r.path.back());
  const std::string where = detail::where_text(budget.iterations(), error);
  switch (stop.kind) {
    case DescentStop::Kind::kGoal:
      r.status = PlanStatus::kReached;
      r.message = s.descent.straight_line_finish ? "reached the goal configuration " + where + " (straight-line finish)"
                                                 : "reached the target " + where;
      break;
    case DescentStop::Kind::kLocalMinimum:
      r.status = PlanStatus::kLocalMinimum;
      r.local_minima = 1;
      r.message = "stopped in a local minimum " + where;
      break;
    case DescentStop::Kind::kBlocked:
      r.status = PlanStatus::kBlocked;
      r.message = "blocked " + where + ": every step down the potential brings " +
                  problem.model->describe(stop.blocking) + " into contact";
      break;
    case DescentStop::Kind::kBudget:
      r.status = detail::budget_status(budget);
      r.message = std::string(budget.time_spent() ? "ran out of time " : "ran out of iterations ") + where;
      break;
  }
  detail::finish(r, budget);
  return r;
}

}  // namespace apfstar
