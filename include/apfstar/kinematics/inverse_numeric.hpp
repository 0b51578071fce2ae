// A general numeric IK (damped least squares) for robots without a closed form.
#pragma once

#include <optional>

#include "apfstar/kinematics/forward.hpp"

namespace apfstar {

struct NumericIkSettings {
  int max_iterations = 200;
  double position_tolerance_m = 1e-10;
  double orientation_tolerance_rad = 1e-10;
  /// Initial lambda of (J J^T + lambda^2 I)^-1; adapted per iteration (Levenberg-Marquardt:
  /// /3 after a step that reduced the error, x4 after one that did not, within [1e-12, 100]).
  double damping = 1e-3;
  bool position_only = false;
  /// Position-only: gain of the null-space pull toward the seed configuration.
  double null_space_gain = 0.1;
  /// Per-iteration clamp of the task error (m, rad), so far targets are approached in steps.
  double max_error_step = 0.1;
};

/// Damped least squares from `seed`, clamped to the joint limits. Empty when it does not converge
/// within the tolerances.
///
/// Each iteration: e = (p* - p, log(R* R^T)) in the base frame (position rows only when
/// position_only), scaled down to norm max_error_step; dq = J^T (J J^T + lambda^2 I)^-1 e with
/// the geometric flange Jacobian, recomputed without the columns of joints on a limit that dq
/// would push through, and scaled to a norm of at most 0.3 rad; q = clamp(q + dq) is accepted
/// only when it reduces |e| (Levenberg-Marquardt, see `damping`). Converged when the error is
/// within the tolerances. Position-only: once on the target, steps of
/// null_space_gain * (I - J+ J)(seed - q) with the exact pseudo-inverse (skipped where J J^T is
/// near singular) move along the self-motion toward the seed, each followed by re-correction;
/// it returns when that step falls below 1e-9 rad, or at max_iterations the latest iterate that
/// was on the target. Near a singularity a seed may converge onto a neighbouring branch, or
/// (when that branch lies beyond a limit) fail.
[[nodiscard]] std::optional<Joints> solve_numeric(const Robot& robot, const Frame& target, const Joints& seed,
                                                  const NumericIkSettings& settings = {});

}  // namespace apfstar
