#include "apfstar/io/scenario_task.hpp"

#include <sstream>

#include "apfstar/core/error.hpp"
#include "apfstar/kinematics/ik_branch.hpp"
#include "apfstar/kinematics/inverse.hpp"
#include "apfstar/kinematics/tcp.hpp"

namespace apfstar {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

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
    targets.push_back({scenario.goal, "", scenario.goal_branch, -1});
  }
  const ForwardKinematics& fk = model->kinematics();
  Joints reference = task.start;
  for (const TargetSpec& t : targets) {
    TaskTarget target;
    target.name = t.name;
    target.label = t.label();
    target.candidates = usable(*model, t.config, solutions(robot, task.tcp, t.config, reference), t.goal_branch);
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
