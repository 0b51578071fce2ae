// Classical APF (Eqs. 7-14) and the joint-space stepping pieces shared with the modified APF.
#include "apfstar/planning/apf.hpp"

#include <cmath>

#include "apfstar/kinematics/inverse.hpp"
#include "apfstar/kinematics/jacobian.hpp"
#include "apfstar/planning/planner.hpp"
#include "planner_common.hpp"

namespace apfstar {
namespace {

/// The classical APF's Cartesian step (classical_jacobian off) per radian of lambda: 3.5 mm for
/// lambda = 2 deg, the step of the paper's Table 4 (1.363 m in 356 iterations, 3.8 mm each). The
/// paper prints no update for its classical APF; the step is fixed, as its normalised one.
constexpr double kCartesianStepPerRad_m = 0.1;

}  // namespace

Joints limited_step(const Robot& robot, const Joints& q, const Joints& direction, double step_rad) {
  constexpr double kAtLimit_rad = 1e-12;
  Joints d = direction;
  for (int pass = 0; pass <= kDof; ++pass) {
    bool removed = false;
    for (int i = 0; i < kDof; ++i) {
      const DhJoint& j = robot.joints[i];
      if ((d[i] < 0.0 && q[i] <= j.min_rad + kAtLimit_rad) || (d[i] > 0.0 && q[i] >= j.max_rad - kAtLimit_rad)) {
        d[i] = 0.0;
        removed = true;
      }
    }
    if (!removed) break;
  }
  const double norm = d.norm();
  if (!(norm > 0.0)) return q;
  Joints next = q + (step_rad / norm) * d;
  for (int i = 0; i < kDof; ++i) next[i] = std::clamp(next[i], robot.joints[i].min_rad, robot.joints[i].max_rad);
  return next;
}

Joints classical_joint_force(const ForwardKinematics& fk, const CartesianPotential& field, const Joints& q) {
  FrameSet frames;
  fk.frames(q, frames);
  const Vec3& x = frames[kDof].origin_m;
  return point_jacobian(fk, frames, kDof, x).transpose() * field.force(x);
}

GoalConnectRule goal_connect_rule(const PlannerSettings& s) {
  return {s.descent.goal_check_every, deg_to_rad(s.descent.goal_check_radius_deg)};
}

LocalMinimumRule local_minimum_rule(const PlannerSettings& s) {
  LocalMinimumRule r;
  r.window =
      static_cast<int>(std::clamp<std::int64_t>(s.descent.local_minimum_window, 2, LocalMinimumRule::kMaxWindow));
  r.progress = s.descent.local_minimum_progress;
  r.decrease = s.descent.local_minimum_decrease;
  r.relative_to_path = !s.descent.normalised_step;  // the step length varies
  return r;
}

MotionCheckSettings motion_settings(const PlannerSettings& s) {
  MotionCheckSettings m;
  m.margin_m = s.clearance_margin_m;
  return m;
}

PlanResult plan_apf(const Problem& problem) {
  const PlannerSettings& s = problem.settings;
  PlanBudget budget(s.budget.max_iterations, s.budget.time_limit_s);
  if (auto bad = detail::check_endpoints(problem, "apf", false)) return *bad;
  const CollisionModel& model = *problem.model;
  const ForwardKinematics& fk = model.kinematics();
  const CartesianPotential field(model.obstacles(), problem.goal_position_m, s.field);
  const MotionCheckSettings motion = motion_settings(s);
  const double step = deg_to_rad(s.descent.step_deg);
  LocalMinimumDetector detector(local_minimum_rule(s), step);

  PlanResult r;
  r.planner = "apf";
  r.path.push_back(problem.start);
  Joints q = problem.start;
  auto stop = [&](PlanStatus status, const std::string& why) {
    r.status = status;
    r.message = why;
    detail::finish(r, budget);
    return r;
  };
  for (;;) {
    const Vec3 x = fk.flange_position(q);
    const double error = (x - problem.goal_position_m).norm();
    if (error <= s.goal_tolerance_m) {
      return stop(PlanStatus::kReached, "reached the target " + detail::where_text(budget.iterations(), error));
    }
    if (detector.push(q, field.value(x))) {
      r.local_minima = 1;
      return stop(PlanStatus::kLocalMinimum,
                  "stopped in a local minimum " + detail::where_text(budget.iterations(), error) +
                      (detector.oscillating() ? " (oscillating: the fixed step cannot settle closer)"
                                              : " (the potential stopped decreasing)"));
    }
    if (!budget.spend()) {
      return stop(detail::budget_status(budget),
                  std::string(budget.time_spent() ? "ran out of time " : "ran out of iterations ") +
                      detail::where_text(budget.iterations(), error));
    }
    Joints next = q;
    if (s.descent.classical_jacobian) {
      const Joints tau = classical_joint_force(fk, field, q);  // Jacobian transpose
      next = limited_step(model.robot(), q, tau, step);
    } else {  // the paper: a Cartesian step of the flange along F, then IK (docs/planners.md)
      const Vec3 f = field.force(x);
      const double f_norm = f.norm();
      if (f_norm > 0.0) {
        const Vec3 x_next = x + (kCartesianStepPerRad_m * step / f_norm) * f;
        const std::vector<Joints> ik = solve_position(model.robot(), x_next, q);  // nearest q first
        if (ik.empty()) {
          return stop(PlanStatus::kBlocked, "blocked " + detail::where_text(budget.iterations(), error) +
                                                ": the next Cartesian point has no inverse-kinematics solution "
                                                "within the joint limits");
        }
        next = ik.front();
      }
    }
    if (next == q) {
      r.local_minima = 1;
      return stop(PlanStatus::kLocalMinimum, "stopped where the forces balance " +
                                                 detail::where_text(budget.iterations(), error) +
                                                 " (zero force, or every moving joint at a limit)");
    }
    const SegmentCheck check = check_segment(model, q, next, motion);
    if (!check.collision_free) {
      return stop(PlanStatus::kBlocked, "blocked " + detail::where_text(budget.iterations(), error) +
                                            ": the next step would bring " + model.describe(check.stop_pair) +
                                            " into contact (classical APF repels the end effector only)");
    }
    q = next;
    r.path.push_back(q);
  }
}

}  // namespace apfstar
