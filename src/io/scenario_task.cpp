#include "apfstar/io/scenario_task.hpp"

#include <algorithm>
#include <sstream>

#include "apfstar/core/error.hpp"
#include "apfstar/core/number_text.hpp"
#include "apfstar/kinematics/ik_branch.hpp"
#include "apfstar/kinematics/inverse.hpp"
#include "apfstar/kinematics/tcp.hpp"
#include "apfstar/pipeline/linear_move.hpp"

namespace apfstar {
namespace {

std::string fmt(double v) { return number_text(v, 4); }

/// Every IK solution of a spec (of the TCP), closest to `reference` first.
std::vector<Joints> solutions(const Robot& robot, const Frame& tcp, const ConfigSpec& spec, const Joints& reference) {
  if (spec.kind == ConfigSpec::Kind::kJoints) return {spec.joints};
  if (spec.orientation) {
    const Frame target{spec.orientation->toRotationMatrix(), spec.position_m};
    std::vector<Joints> sols = solve_tcp_pose(robot, tcp, target, reference);
    if (sols.empty()) {
      const Frame flange = flange_pose_for_tcp(target, tcp);
      throw InputError(spec.where + ": " + describe_unreachable_pose(robot, flange, reference) +
                       (tcp.origin_m.norm() > 0 ? " (the flange's pose for this TCP pose)" : ""));
    }
    return sols;
  }
  std::vector<Joints> sols = solve_tcp_position(robot, tcp, spec.position_m, reference);
  if (sols.empty()) throw InputError(spec.where + ": " + describe_unreachable(robot, spec.position_m));
  return sols;
}

/// The solutions within the limits and collision-free (with `branch`, on that branch only).
std::vector<Joints> usable(const CollisionModel& model, const ConfigSpec& spec, std::vector<Joints> sols,
                           std::optional<int> branch) {
  const Robot& robot = model.robot();
  if (branch) {
    std::vector<Joints> on;
    std::string seen;
    for (const Joints& q : sols) {
      const int b = ik_branch(robot, q);
      if (b == *branch) on.push_back(q);
      if (seen.find(std::to_string(b)) == std::string::npos) seen += (seen.empty() ? "" : ", ") + std::to_string(b);
    }
    if (on.empty()) {
      throw InputError(spec.where + ": no IK solution on goal_branch " + std::to_string(*branch) +
                       " (the branches that reach it: " + seen + ")");
    }
    sols = std::move(on);
  }
  std::vector<Joints> ok;
  for (const Joints& q : sols) {
    if (robot.within_limits(q, 1e-12) && model.clearance_m(q) > 0.0) ok.push_back(q);
  }
  if (!ok.empty()) return ok;
  const Joints& q = sols.front();
  const int out = robot.first_joint_outside_limits(q, 1e-12);
  if (out >= 0) {
    const DhJoint& j = robot.joints[static_cast<std::size_t>(out)];
    throw InputError(spec.where + ": joint " + std::to_string(out + 1) + " = " + fmt(rad_to_deg(q[out])) +
                     " deg is outside its limits [" + fmt(rad_to_deg(j.min_rad)) + ", " + fmt(rad_to_deg(j.max_rad)) +
                     "] deg");
  }
  const ClosestPair p = model.closest(q);
  const std::string more =
      sols.size() > 1 ? " (and in every other IK solution, " + std::to_string(sols.size() - 1) + " more)" : "";
  throw InputError(spec.where + ": the configuration is in collision: " + model.describe(p) +
                   (p.distance_m < 0 ? " overlap by " + fmt(-p.distance_m) + " m" : " touch") + more);
}

/// The approach and retreat of every candidate (pipeline/linear_move.hpp), along the tool's z
/// axis at the target: the candidates whose lines fail are dropped; when none is left, the first
/// one's reason is the error.
void linear_moves(const CollisionModel& model, const Task& task, const TargetSpec& t, TaskTarget& target) {
  std::vector<Joints> kept;
  std::string first_error;
  const double margin = task.settings.clearance_margin_m;
  for (const Joints& q : target.candidates) {
    const Vec3 z = tcp_pose(model.kinematics(), task.tcp, q).rotation.col(2);
    LinearMove in, out;
    if (t.approach_m) {
      in = linear_move(model, task.tcp, q, -*t.approach_m * z, margin);  // from the target back
      if (in.error.empty()) std::reverse(in.path.begin(), in.path.end());
    }
    if (t.retreat_m && in.error.empty()) out = linear_move(model, task.tcp, q, -*t.retreat_m * z, margin);
    const std::string& error = !in.error.empty() ? in.error : out.error;
    if (!error.empty()) {
      if (first_error.empty())
        first_error = std::string(in.error.empty() ? "the retreat: " : "the approach (from the target back): ") + error;
      continue;
    }
    kept.push_back(q);
    if (t.approach_m) target.approach.push_back(std::move(in.path));
    if (t.retreat_m) target.retreat.push_back(std::move(out.path));
  }
  if (kept.empty()) {
    const std::string more = target.candidates.size() > 1 ? " (and for every other IK solution, " +
                                                                std::to_string(target.candidates.size() - 1) + " more)"
                                                          : "";
    throw InputError(t.config.where + ": " + first_error + more);
  }
  target.candidates = std::move(kept);
}

}  // namespace

bool is_task(const Scenario& scenario) {
  // A pose goal is one too: its every IK branch is a candidate, chosen by the task's rule.
  return !scenario.targets.empty() || scenario.tcp.has_value() || scenario.goal.orientation.has_value() ||
         scenario.goal_branch.has_value();
}

Task resolve_task(const Scenario& scenario) {
  Task task;
  auto model = std::make_shared<CollisionModel>(scenario.robot, scenario.obstacles, scenario.tool);
  const Robot& robot = model->robot();
  task.tcp = scenario.tcp.value_or(Frame{});
  task.settings = scenario.planner;
  task.start = usable(*model, scenario.start, solutions(robot, task.tcp, scenario.start, Joints::Zero()), {}).front();
  std::vector<TargetSpec> targets = scenario.targets;
  if (targets.empty()) {  // a single goal, planned as a task of one target
    TargetSpec goal;
    goal.config = scenario.goal;
    goal.goal_branch = scenario.goal_branch;
    goal.index = -1;
    targets.push_back(goal);
  }
  const ForwardKinematics& fk = model->kinematics();
  Joints reference = task.start;
  for (const TargetSpec& t : targets) {
    TaskTarget target;
    target.name = t.name;
    target.label = t.label();
    target.candidates = usable(*model, t.config, solutions(robot, task.tcp, t.config, reference), t.goal_branch);
    if (t.approach_m || t.retreat_m) linear_moves(*model, task, t, target);
    reference = target.candidates.front();
    if (t.config.kind == ConfigSpec::Kind::kJoints) {
      target.tcp_target = tcp_pose(fk, task.tcp, t.config.joints);
      target.has_orientation = true;
    } else {
      target.tcp_target.origin_m = t.config.position_m;
      if (t.config.orientation) {
        target.tcp_target.rotation = t.config.orientation->toRotationMatrix();
        target.has_orientation = true;
      }
    }
    task.targets.push_back(std::move(target));
  }
  task.model = std::move(model);
  return task;
}

}  // namespace apfstar
