// A task: targets in sequence, each leg planned by the pipeline (pipeline.hpp) from the previous
// leg's end, one result for the whole (docs/file-formats.md, "Targets: a task"). No file
// formats: io/scenario_task.hpp makes a Task of a scenario's `targets`.
//
//   run_task(task)
//     1. choose: one IK solution per target (TaskTarget::candidates), all targets together, by
//        the cost rule of choose_branches
//     2. plan:   the next leg to its chosen solution with run_pipeline; when the leg fails, its
//                solution is dropped and step 1 is redone from the leg's start (at most
//                kMaxBranchAttempts solutions per leg), else the task stops there
//     3. join:   the legs' paths into one (with each target's linear approach and retreat,
//                linear_move.hpp), measured; the trajectory along the whole path, stopping at
//                every target
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "apfstar/pipeline/pipeline.hpp"

namespace apfstar {

/// One target, resolved: its IK solutions within the limits and collision-free.
struct TaskTarget {
  std::string name;   ///< may be empty
  std::string label;  ///< "target 2 ('pick')"
  /// The configurations that meet the target, preferred first (a joints target has one).
  std::vector<Joints> candidates;
  /// The TCP pose the target asks for; its rotation counts only when has_orientation.
  Frame tcp_target;
  bool has_orientation = false;
  /// Per candidate, the linear approach's joint path ending on it ([entry, ..., candidate]) and
  /// the retreat's starting on it ([candidate, ..., exit]) (pipeline/linear_move.hpp); empty
  /// without an approach (a retreat).
  std::vector<std::vector<Joints>> approach, retreat;

  /// Where a leg to candidate c is planned to: the approach's first sample, else the candidate.
  [[nodiscard]] const Joints& entry(std::size_t c) const {
    return approach.empty() ? candidates[c] : approach[c].front();
  }
  /// Where the leg after candidate c starts its planning: the retreat's last sample, else c.
  [[nodiscard]] const Joints& exit(std::size_t c) const { return retreat.empty() ? candidates[c] : retreat[c].back(); }
};

struct Task {
  std::shared_ptr<const CollisionModel> model;
  Joints start = Joints::Zero();
  std::vector<TaskTarget> targets;
  Frame tcp;  ///< the TCP in the flange frame (identity: the flange)
  PlannerSettings settings;
};

/// The most solutions a leg tries before the task stops there.
inline constexpr int kMaxBranchAttempts = 3;
/// The cost rule's penalty (rad) for a leg whose straight joint segment is not certified free.
inline constexpr double kBlockedLegPenaltyRad = kPi;

/// The branch choice from `from` for targets first.. (the candidate index of each, -1 for a
/// target whose candidates are all excluded). The cost of a choice is the sum over its legs of
/// |q_b - q_a| (Euclidean, rad; from the exit of a target to the entry of the next, the linear
/// moves being fixed by the candidates) plus kBlockedLegPenaltyRad for each leg whose straight segment
/// is not certified collision-free (check_segment with the settings' clearance margin); the
/// cheapest is found exactly by dynamic programming over the targets (ties: the earlier
/// candidate). `excluded[k]` lists the candidates of target first + k not to use.
[[nodiscard]] std::vector<int> choose_branches(const Task& task, const Joints& from, std::size_t first,
                                               const std::vector<std::vector<int>>& excluded);

struct TaskLeg {
  std::string name;
  std::string label;
  int start_index = 0;         ///< into TaskResult::whole.path (the target before's index, with its retreat after it)
  int end_index = 0;           ///< the target's waypoint (its approach just before it)
  double path_length_m = 0.0;  ///< of the TCP along path[start_index..end_index]
  double planning_time_s = 0.0;
  double target_error_m = 0.0;                  ///< |TCP at the leg's end - the target's position|
  std::optional<double> orientation_error_rad;  ///< for targets with an orientation (poses, joints)
  std::string status;                           ///< the leg's PlanStatus (to_string)
  Joints goal = Joints::Zero();                 ///< the solution planned to
  int branch = -1;                              ///< its IK branch (kinematics/ik_branch.hpp)
  int attempts = 1;                             ///< solutions tried
  int approach_index = -1;  ///< where the linear approach starts in the path (-1: none); it ends at end_index
  int retreat_index = -1;   ///< where the target's linear retreat ends (-1: none); it starts at end_index
};

struct TaskResult {
  std::vector<TaskLeg> legs;  ///< the legs planned, the failed one last
  /// The whole task as one problem (start, the last leg's goal) and one pipeline result: the
  /// joined paths, measured; what the report, the exports and the viewer read.
  Problem problem;
  PipelineResult whole;
  bool success = false;
  std::string message;  ///< names the leg that failed
};

/// Plans the task (see the top of this file). Deterministic for a seed (a time budget aside).
[[nodiscard]] TaskResult run_task(const Task& task, const PipelineOptions& options = {});

}  // namespace apfstar
