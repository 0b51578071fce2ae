#include "apfstar/pipeline/task.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/kinematics/ik_branch.hpp"
#include "apfstar/kinematics/tcp.hpp"
#include "apfstar/trajectory/shortening.hpp"

namespace apfstar {
namespace {

bool is_excluded(const std::vector<std::vector<int>>& excluded, std::size_t k, int c) {
  return k < excluded.size() && std::find(excluded[k].begin(), excluded[k].end(), c) != excluded[k].end();
}

/// The cost rule's price of the straight leg a -> b.
double leg_cost(const Task& task, const Joints& a, const Joints& b) {
  MotionCheckSettings motion;
  motion.margin_m = task.settings.clearance_margin_m;
  const bool free = check_segment(*task.model, a, b, motion).collision_free;
  return (b - a).norm() + (free ? 0.0 : kBlockedLegPenaltyRad);
}

/// Appends `leg` (which starts at path.back() when path is not empty) to `path`.
void append(std::vector<Joints>& path, const std::vector<Joints>& leg) {
  const std::size_t from = path.empty() ? 0 : 1;
  for (std::size_t i = from; i < leg.size(); ++i) path.push_back(leg[i]);
}

/// The legs' costs between consecutive targets' candidates, computed once per task: memo[k][p][c]
/// from candidate p of target k - 1 to candidate c of target k (NaN: not yet computed).
using CostMemo = std::vector<std::vector<std::vector<double>>>;

double memo_cost(const Task& task, CostMemo& memo, std::size_t k, std::size_t p, std::size_t c) {
  if (memo.empty()) {
    memo.resize(task.targets.size());
    for (std::size_t t = 1; t < task.targets.size(); ++t) {
      memo[t].assign(task.targets[t - 1].candidates.size(),
                     std::vector<double>(task.targets[t].candidates.size(), std::numeric_limits<double>::quiet_NaN()));
    }
  }
  double& v = memo[k][p][c];
  if (std::isnan(v)) v = leg_cost(task, task.targets[k - 1].exit(p), task.targets[k].entry(c));
  return v;
}

std::vector<int> choose(const Task& task, const Joints& from, std::size_t first,
                        const std::vector<std::vector<int>>& excluded, CostMemo& memo) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t n = task.targets.size() - first;
  std::vector<int> choice(n, -1);
  if (n == 0) return choice;
  // cost[k][c]: the cheapest way from `from` to candidate c of target first + k; back[k][c] the
  // candidate of the target before on that way.
  std::vector<std::vector<double>> cost(n);
  std::vector<std::vector<int>> back(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::vector<Joints>& cands = task.targets[first + k].candidates;
    cost[k].assign(cands.size(), kInf);
    back[k].assign(cands.size(), -1);
    for (std::size_t c = 0; c < cands.size(); ++c) {
      if (is_excluded(excluded, k, static_cast<int>(c))) continue;
      if (k == 0) {
        cost[k][c] = leg_cost(task, from, task.targets[first].entry(c));
        continue;
      }
      const std::vector<Joints>& prev = task.targets[first + k - 1].candidates;
      for (std::size_t p = 0; p < prev.size(); ++p) {
        if (cost[k - 1][p] == kInf) continue;
        const double v = cost[k - 1][p] + memo_cost(task, memo, first + k, p, c);
        if (v < cost[k][c]) {
          cost[k][c] = v;
          back[k][c] = static_cast<int>(p);
        }
      }
    }
  }
  int best = -1;
  for (std::size_t c = 0; c < cost[n - 1].size(); ++c) {
    if (cost[n - 1][c] < kInf && (best < 0 || cost[n - 1][c] < cost[n - 1][static_cast<std::size_t>(best)])) {
      best = static_cast<int>(c);
    }
  }
  for (std::size_t k = n; k-- > 0 && best >= 0;) {
    choice[k] = best;
    best = back[k][static_cast<std::size_t>(best)];
  }
  return choice;
}

}  // namespace

std::vector<int> choose_branches(const Task& task, const Joints& from, std::size_t first,
                                 const std::vector<std::vector<int>>& excluded) {
  CostMemo memo;
  return choose(task, from, first, excluded, memo);
}

TaskResult run_task(const Task& task, const PipelineOptions& options) {
  const CollisionModel& model = *task.model;
  const ForwardKinematics& fk = model.kinematics();
  TaskResult out;
  PipelineResult& whole = out.whole;
  PipelineOptions leg_options = options;
  leg_options.time = false;  // the trajectory runs along the whole task, below
  Joints current = task.start;
  std::vector<Joints> raw_path, path;
  bool all_shortened = true;
  CostMemo memo;
  for (std::size_t k = 0; k < task.targets.size(); ++k) {
    const TaskTarget& target = task.targets[k];
    std::vector<std::vector<int>> excluded(1);
    std::optional<PipelineResult> leg_result;
    std::size_t chosen = 0;
    TaskLeg leg;
    leg.name = target.name;
    leg.label = target.label;
    leg.attempts = 0;
    while (leg.attempts < kMaxBranchAttempts) {
      const int c = choose(task, current, k, excluded, memo).front();
      if (c < 0) break;  // every solution tried
      ++leg.attempts;
      chosen = static_cast<std::size_t>(c);
      leg_result = run_pipeline(make_problem(task.model, current, target.entry(chosen), task.settings), leg_options);
      leg.goal = target.candidates[chosen];
      leg.planning_time_s += leg_result->planner.planning_time_s;
      whole.planner.iterations += leg_result->planner.iterations;
      whole.planner.local_minima += leg_result->planner.local_minima;
      whole.planner.planning_time_s += leg_result->planner.planning_time_s;
      if (leg_result->success()) break;
      excluded[0].push_back(c);
    }
    if (!leg_result) {  // cannot happen: a resolved target has a candidate
      out.message = "leg " + std::to_string(k) + " to " + target.label + ": no IK solution to plan to";
      break;
    }
    const PipelineResult& r = *leg_result;
    leg.status = to_string(r.planner.status);
    leg.branch = ik_branch(model.robot(), leg.goal);
    whole.planner.planner = r.planner.planner;
    whole.planner.status = r.planner.status;
    leg.start_index = out.legs.empty() ? 0 : out.legs.back().end_index;  // the retreat belongs to this leg
    append(raw_path, r.planner.path);
    append(path, r.path);
    const bool ok = r.success();
    if (ok && !target.approach.empty()) {  // the linear approach, certified when the task was made
      leg.approach_index = static_cast<int>(path.size()) - 1;
      append(raw_path, target.approach[chosen]);
      append(path, target.approach[chosen]);
    }
    leg.end_index = static_cast<int>(path.size()) - 1;
    leg.path_length_m = tcp_path_length_m(
        fk, task.tcp, std::vector<Joints>(path.begin() + leg.start_index, path.begin() + leg.end_index + 1));
    const Frame reached = tcp_pose(fk, task.tcp, path.back());
    leg.target_error_m = (reached.origin_m - target.tcp_target.origin_m).norm();
    if (target.has_orientation) {
      leg.orientation_error_rad = rotation_angle_rad(reached.rotation, target.tcp_target.rotation);
    }
    all_shortened = all_shortened && r.shortening.applied;
    ShorteningOutcome& sh = whole.shortening;
    sh.random_shortcuts += r.shortening.random_shortcuts;
    sh.greedy_shortcuts += r.shortening.greedy_shortcuts;
    sh.smoothed_corners += r.shortening.smoothed_corners;
    sh.kept_corners += r.shortening.kept_corners;
    sh.shortcut_attempts = r.shortening.shortcut_attempts;
    sh.seed = r.shortening.seed;
    sh.smoothing_deviation_deg = r.shortening.smoothing_deviation_deg;
    sh.clearance_kept_m =
        k == 0 ? r.shortening.clearance_kept_m : std::min(sh.clearance_kept_m, r.shortening.clearance_kept_m);
    whole.times.planning_s += r.times.planning_s;
    whole.times.measuring_s += r.times.measuring_s;
    whole.times.shortening_s += r.times.shortening_s;
    out.legs.push_back(leg);
    current = path.back();
    if (ok && !target.retreat.empty()) {  // the next leg's first centimetres: the linear retreat
      append(raw_path, target.retreat[chosen]);
      append(path, target.retreat[chosen]);
      current = path.back();
      out.legs.back().retreat_index = static_cast<int>(path.size()) - 1;
    }
    if (!ok) {
      out.message = "leg " + std::to_string(k) + " to " + target.label + " failed (" + leg.status + ", " +
                    std::to_string(leg.attempts) + " IK solution(s) tried): " + r.planner.message;
      sh.reason = r.shortening.reason;
      break;
    }
  }
  out.success = out.legs.size() == task.targets.size() && out.message.empty();
  if (out.success) {
    out.message = "reached all " + std::to_string(task.targets.size()) + " targets";
  }
  whole.planner.message = out.message;
  whole.planner.path = raw_path.empty() ? std::vector<Joints>{task.start} : raw_path;
  whole.path = path.empty() ? std::vector<Joints>{task.start} : path;
  out.problem = make_problem(task.model, task.start, whole.path.back(), task.settings);
  if (!out.legs.empty()) out.problem.goal = out.legs.back().goal;
  out.problem.goal_position_m = fk.flange_position(out.problem.goal);
  whole.raw = measure_path(model, whole.planner.path, out.problem.goal_position_m);
  whole.metrics = measure_path(model, whole.path, out.problem.goal_position_m);
  whole.shortening.applied = all_shortened && out.success;
  if (!whole.shortening.applied && whole.shortening.reason.empty()) {
    whole.shortening.reason = options.shorten ? "a leg was not shortened" : "--raw: the planner's path as found";
  }
  const PlannerSettings& s = task.settings;
  whole.timing = timing_settings(s, clearance_to_keep_m(whole.raw.min_clearance_m, s.shortening, s.clearance_margin_m));
  whole.limits = joint_limits(model.robot(), whole.timing.speed_scale);
  if (options.time && out.success && whole.success()) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Joints> stops;  // the motion stops at every target
    for (const TaskLeg& leg : out.legs) stops.push_back(whole.path[static_cast<std::size_t>(leg.end_index)]);
    whole.trajectory = plan_trajectory(model, whole.path, whole.timing, stops);
    whole.times.trajectory_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return out;
}

}  // namespace apfstar
