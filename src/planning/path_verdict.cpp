#include "apfstar/planning/path_verdict.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "apfstar/core/error.hpp"

namespace apfstar {
namespace {

std::string number(double v, const char* format = "%.6g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

PathVerdict judge_path(const CollisionModel& model, const std::vector<Joints>& path,
                       const MotionCheckSettings& checks) {
  PathVerdict v;
  for (std::size_t k = 0; k < path.size() && v.waypoint_outside_limits < 0; ++k) {
    const int j = model.robot().first_joint_outside_limits(path[k], 1e-12);
    if (j >= 0) {
      v.waypoint_outside_limits = static_cast<int>(k);
      v.joint_outside_limits = j;
      v.outside_value_rad = path[k][j];
    }
  }
  if (!path.empty() && v.waypoint_outside_limits < 0) v.segments = check_path(model, path, checks);
  return v;
}

PathVerdict judge_path(const Problem& problem, const std::vector<Joints>& path, const MotionCheckSettings& checks) {
  const CollisionModel& model = *problem.model;
  PathVerdict v = judge_path(model, path, checks);
  if (path.empty()) return v;
  v.against_problem = true;
  v.goal_tolerance_m = problem.settings.goal_tolerance_m;
  v.start_deviation_rad = (path.front() - problem.start).cwiseAbs().maxCoeff();
  v.starts_at_start = v.start_deviation_rad <= kStartTolerance_rad;
  v.target_error_m = (model.kinematics().flange_position(path.back()) - problem.goal_position_m).norm();
  // The planners stop within the tolerance as they compute it; this absorbs the last bit of a
  // recomputation (1e-12 m), nothing a cell could measure.
  v.reaches_goal = v.target_error_m <= v.goal_tolerance_m * (1.0 + 1e-9) + 1e-12;
  return v;
}

std::optional<std::string> path_failure(const PathVerdict& v, const CollisionModel& model, PathUse use) {
  const Robot& robot = model.robot();
  if (v.waypoint_outside_limits >= 0) {
    const DhJoint& j = robot.joints[static_cast<std::size_t>(v.joint_outside_limits)];
    return "waypoint " + std::to_string(v.waypoint_outside_limits) + ": joint " +
           std::to_string(v.joint_outside_limits + 1) + " = " + number(rad_to_deg(v.outside_value_rad), "%g") +
           " deg is outside its limits [" + number(rad_to_deg(j.min_rad), "%g") + ", " +
           number(rad_to_deg(j.max_rad), "%g") + "] deg";
  }
  if (use == PathUse::kCheck) return std::nullopt;
  if (use == PathUse::kExport && !v.against_problem) {
    return "the path cannot be judged without the scenario's start and goal";
  }
  if (v.against_problem && !v.starts_at_start) {
    return "waypoint 0 is not the scenario's start (a joint differs by " + number(rad_to_deg(v.start_deviation_rad)) +
           " deg)";
  }
  if (use == PathUse::kExport && !v.reaches_goal) {
    return "the last waypoint is " + number(v.target_error_m) + " m from the goal, beyond the goal tolerance of " +
           number(v.goal_tolerance_m) + " m";
  }
  if (!v.segments.collision_free) {
    const int k = v.segments.first_colliding_segment;
    const SegmentCheck& s = v.segments.first_failure;
    return "segment " + std::to_string(k) + " (waypoints " + std::to_string(k) + " to " + std::to_string(k + 1) +
           ") is not collision-free: " +
           (s.budget_exhausted
                ? std::string("not certified within the check's budget")
                : model.describe(s.stop_pair) + " at " + number(100.0 * s.stop_t, "%.1f") + "% of its length");
  }
  return std::nullopt;
}

void require_path(const PathVerdict& v, const CollisionModel& model, const std::string& file, PathUse use) {
  const std::optional<std::string> failure = path_failure(v, model, use);
  if (!failure) return;
  // A read-back path: say what the failure likely means for the file.
  std::string hint;
  if (v.waypoint_outside_limits < 0 && v.against_problem && !v.starts_at_start) {
    hint = ": not the scenario it was planned in?";
  } else if (v.waypoint_outside_limits < 0 && v.starts_at_start && !v.reaches_goal && use == PathUse::kExport) {
    hint = ": nothing to export";
  }
  throw InputError(file + ": " + *failure + hint);
}

std::optional<std::string> certification_failure(const Problem& problem, const std::vector<Joints>& path) {
  if (path.empty()) return "the path is empty";
  MotionCheckSettings checks;
  checks.margin_m = problem.settings.clearance_margin_m;
  return path_failure(judge_path(problem, path, checks), *problem.model, PathUse::kExport);
}

}  // namespace apfstar
