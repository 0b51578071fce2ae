// Gradient stepping in joint space: the classical APF's step (Eqs. 11-14 through the Jacobian
// transpose), the modified APF's descent (Eqs. 18-21), the joint-limit projection both use, and
// the straight-line finish.
#pragma once

#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/planning/budget.hpp"
#include "apfstar/planning/local_minimum.hpp"
#include "apfstar/planning/potential.hpp"
#include "apfstar/planning/problem.hpp"

namespace apfstar {

/// q + step_rad * d / |d|, kept within the joint limits by projecting the step onto the box of
/// limits: components that push a joint already at a limit outward are removed and the rest is
/// renormalised to step_rad (repeated until no such component is left); then a component that
/// would cross a limit stops on it. Returns q itself when no component is left (every joint that
/// the direction moves is pinned at a limit).
[[nodiscard]] Joints limited_step(const Robot& robot, const Joints& q, const Joints& direction, double step_rad);

/// Classical APF in joint space: tau = J_ee(q)^T F(X(q)), the Cartesian force of Eqs. (11)-(14)
/// on the flange mapped to joint space by the Jacobian transpose (the joint "torques" of the
/// virtual force, the standard Khatib mapping; no inverse kinematics, no pseudo-inverse). Since
/// F = -grad_X U, tau = -grad_q U(X(q)) exactly: the step descends the Cartesian potential.
[[nodiscard]] Joints classical_joint_force(const ForwardKinematics& fk, const CartesianPotential& field,
                                           const Joints& q);

/// The straight-line finish rule (docs/planners.md): a certified segment to the goal is tried at
/// the start, every `every` iterations, and at every iteration once within `radius_rad` (max
/// norm) of the goal.
struct GoalConnectRule {
  std::int64_t every = 10;
  double radius_rad = deg_to_rad(10.0);
  [[nodiscard]] bool due(std::int64_t since_last_try, const Joints& q, const Joints& goal) const {
    return (every > 0 && since_last_try >= every) || (q - goal).cwiseAbs().maxCoeff() <= radius_rad;
  }
};

[[nodiscard]] GoalConnectRule goal_connect_rule(const PlannerSettings& settings);
[[nodiscard]] LocalMinimumRule local_minimum_rule(const PlannerSettings& settings);
[[nodiscard]] MotionCheckSettings motion_settings(const PlannerSettings& settings);

/// Why a modified-APF descent stopped.
struct DescentStop {
  enum class Kind {
    kGoal,          ///< the goal configuration was appended through a certified segment (with the
                    ///< straight-line finish off: the flange came within goal_tolerance_m of the goal)
    kLocalMinimum,  ///< the local-minimum rule fired (or the gradient vanished)
    kBlocked,       ///< even the smallest step along -grad U collides
    kBudget,        ///< iterations or time spent
  };
  Kind kind = Kind::kBudget;
  ClosestPair blocking;  ///< the pair in contact for kBlocked
};

/// The modified APF (Eqs. 18-21) from a configuration: q_{i+1} = q_i - lambda grad U / |grad U|
/// (lambda = step_deg; descending, see potential.hpp; with normalised_step off the paper's
/// q_i - lambda grad U), limited_step for the joint limits, every
/// step certified by check_segment. A step that collides is retried at half length down to mu
/// (astar_step_deg); if that collides too the descent is blocked.
class ModifiedApf {
 public:
  /// Keeps a reference to `problem`, which must outlive it.
  explicit ModifiedApf(const Problem& problem);

  /// Descends from path.back(), appending every step to `path`, until one of DescentStop.
  DescentStop descend(std::vector<Joints>& path, PlanBudget& budget) const;
  /// Appends the goal if the straight segment from path.back() to it is certified.
  bool try_goal(std::vector<Joints>& path) const;

  [[nodiscard]] const JointPotential& potential() const { return potential_; }

 private:
  const Problem* problem_;
  JointPotential potential_;
  GoalConnectRule connect_;
  LocalMinimumRule rule_;
  MotionCheckSettings motion_;
  double step_rad_;
  double min_step_rad_;
  bool normalised_;  ///< DescentSettings::normalised_step
  bool finish_;      ///< DescentSettings::straight_line_finish
};

}  // namespace apfstar
