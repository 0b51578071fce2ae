// A path read back from a file (a report's path, a path.csv) judged against the problem it claims
// to solve: the one judgement that `check --path`, `view` and `export` share, so that no command
// shows or sends a path another command would refuse.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/collision/motion_check.hpp"
#include "apfstar/planning/problem.hpp"

namespace apfstar {

struct PathVerdict {
  /// The first waypoint outside the joint limits, and its joint (0-based); -1 when none.
  int waypoint_outside_limits = -1;
  int joint_outside_limits = -1;
  double outside_value_rad = 0.0;  ///< that joint's value
  /// path.front() is problem.start (every joint within kStartTolerance_rad).
  bool starts_at_start = false;
  double start_deviation_rad = 0.0;  ///< the largest joint difference from the start
  /// The flange at path.back() is within the problem's goal tolerance of the goal (Eq. 24).
  bool reaches_goal = false;
  double target_error_m = 0.0;
  /// Every segment certified (motion_check.hpp); only computed when the path is within limits.
  PathCheck segments;
  /// False when judged without a problem (a scenario whose start or goal does not resolve): then
  /// only the limits and the segments were judged.
  bool against_problem = false;
  double goal_tolerance_m = 0.0;

  /// A path a successful `plan` could have returned.
  [[nodiscard]] bool planned_success() const {
    return waypoint_outside_limits < 0 && starts_at_start && reaches_goal && segments.collision_free;
  }
};

/// Joint values read back from 17-digit text are exact; this only absorbs hand-edited files.
inline constexpr double kStartTolerance_rad = 1e-9;

/// Judges `path` (at least one waypoint) against the problem; `checks` certify the segments (a
/// read-back path: margin 0, touching is the limit; a planner's success: its clearance margin).
[[nodiscard]] PathVerdict judge_path(const Problem& problem, const std::vector<Joints>& path,
                                     const MotionCheckSettings& checks = {});
/// Limits and segments only, for a scene whose start or goal does not resolve.
[[nodiscard]] PathVerdict judge_path(const CollisionModel& model, const std::vector<Joints>& path,
                                     const MotionCheckSettings& checks = {});

/// What a command requires of a path it read.
enum class PathUse {
  kCheck,   ///< within the limits (a collision is the answer `check` gives, exit 1)
  kView,    ///< within the limits, from the start, every segment certified (the goal is shown)
  kExport,  ///< all of it: within the limits, from the start, to the goal, every segment certified
};

/// The first failure that `use` does not allow, in words ("waypoint K: joint J = X deg is outside
/// its limits [A, B] deg", "waypoint 0 is not the scenario's start (a joint differs by X deg)",
/// "the last waypoint is X m from the goal, beyond the goal tolerance of Y m", "segment K
/// (waypoints K to K+1) is not collision-free: PAIR at T% of its length"), or nothing.
[[nodiscard]] std::optional<std::string> path_failure(const PathVerdict& verdict, const CollisionModel& model,
                                                      PathUse use);

/// The one re-certification of a planner's success, for `apfstar bench`, the OMPL baselines and the
/// tests: a path from the start, within the limits, every segment certified with the problem's
/// clearance_margin_m, to the goal. Why not in words (path_failure, or "the path is empty").
[[nodiscard]] std::optional<std::string> certification_failure(const Problem& problem, const std::vector<Joints>& path);

/// Raises InputError "FILE: " + path_failure(...) for the first failure that `use` does not allow
/// (start and goal only when judged against a problem; kExport requires that), with a hint for a
/// file: ": not the scenario it was planned in?" after a wrong start, ": nothing to export" after
/// a missed goal.
void require_path(const PathVerdict& verdict, const CollisionModel& model, const std::string& file, PathUse use);

}  // namespace apfstar
