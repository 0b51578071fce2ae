// Tasks (pipeline/task.hpp, io/scenario_task.hpp): targets in sequence, each leg from the
// previous leg's end; the TCP; the branch choice. Every target is checked against a forward
// kinematics written here from the DH table, not the library's.
#include "apfstar/pipeline/task.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/io/scenario_task.hpp"
#include "apfstar/kinematics/ik_branch.hpp"
#include "apfstar/kinematics/inverse.hpp"
#include "apfstar/pipeline/linear_move.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

/// The TCP pose at q by the DH rule T = Rotz(q + offset) Transz(d) Transx(a) Rotx(alpha), then
/// the TCP: an implementation independent of ForwardKinematics.
Eigen::Isometry3d dh_tcp(const Robot& robot, const Joints& q, const Frame& tcp) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kDof; ++i) {
    const DhJoint& j = robot.joints[static_cast<std::size_t>(i)];
    t = t * Eigen::AngleAxisd(q[i] + j.offset_rad, Vec3::UnitZ()) * Eigen::Translation3d(0, 0, j.d_m) *
        Eigen::Translation3d(j.a_m, 0, 0) * Eigen::AngleAxisd(j.alpha_rad, Vec3::UnitX());
  }
  return t * tcp.isometry();
}

/// Each leg ends on its target within 1e-6 m and 1e-6 rad by dh_tcp, the legs join end to start,
/// and the joined path is the report's.
void expect_targets_met(const Scenario& s, const Task& task, const TaskResult& r) {
  ASSERT_EQ(r.legs.size(), task.targets.size());
  const std::vector<Joints>& path = r.whole.path;
  for (std::size_t k = 0; k < r.legs.size(); ++k) {
    const TaskLeg& leg = r.legs[k];
    SCOPED_TRACE(leg.label);
    EXPECT_EQ(leg.start_index, k == 0 ? 0 : r.legs[k - 1].end_index);
    ASSERT_LT(static_cast<std::size_t>(leg.end_index), path.size());
    EXPECT_EQ(path[static_cast<std::size_t>(leg.end_index)], leg.goal);
    const Eigen::Isometry3d at = dh_tcp(s.robot, path[static_cast<std::size_t>(leg.end_index)], task.tcp);
    const TargetSpec& spec = s.targets[k];
    if (spec.config.kind == ConfigSpec::Kind::kJoints) {
      const Eigen::Isometry3d want = dh_tcp(s.robot, spec.config.joints, task.tcp);
      EXPECT_LT((at.translation() - want.translation()).norm(), 1e-6);
      EXPECT_LT(Eigen::AngleAxisd(Mat3(at.linear().transpose() * want.linear())).angle(), 1e-6);
    } else {
      EXPECT_LT((at.translation() - spec.config.position_m).norm(), 1e-6);
      if (spec.config.orientation) {
        const Mat3 want = spec.config.orientation->toRotationMatrix();
        EXPECT_LT(Eigen::AngleAxisd(Mat3(at.linear().transpose() * want)).angle(), 1e-6);
      }
    }
    EXPECT_LT(leg.target_error_m, 1e-6);
    if (leg.orientation_error_rad) {
      EXPECT_LT(*leg.orientation_error_rad, 1e-6);
    }
    EXPECT_EQ(leg.status, "reached");
  }
  EXPECT_EQ(path.back(), r.legs.back().goal);
}

/// The approach (retreat) samples before (after) a target: the TCP on the straight line along the
/// tool's z axis there, at the target's orientation, by dh_tcp.
void expect_linear_moves(const Scenario& s, const Task& task, const TaskResult& r) {
  int lines = 0;
  for (std::size_t k = 0; k < r.legs.size(); ++k) {
    const TargetSpec& spec = s.targets[k];
    if (!spec.approach_m && !spec.retreat_m) continue;
    ++lines;
    const Eigen::Isometry3d at = dh_tcp(s.robot, r.legs[k].goal, task.tcp);
    const Vec3 z = at.linear().col(2);
    const auto on_line = [&](std::size_t i, double d) {
      const Eigen::Isometry3d x = dh_tcp(s.robot, r.whole.path[i], task.tcp);
      const Vec3 v = x.translation() - at.translation();
      EXPECT_LT((v - v.dot(z) * z).norm(), 1e-9) << "off the line at waypoint " << i;
      EXPECT_LE(v.dot(z), 1e-9) << "the line is behind the target, along -z";
      EXPECT_GE(v.dot(z), -d - 1e-9);
      EXPECT_LT(Eigen::AngleAxisd(Mat3(x.linear().transpose() * at.linear())).angle(), 1e-9);
    };
    const std::size_t end = static_cast<std::size_t>(r.legs[k].end_index);
    if (spec.approach_m) {
      const auto n = static_cast<std::size_t>(std::ceil(*spec.approach_m / kLinearStepM - 1e-9));
      for (std::size_t i = end - n; i <= end; ++i) on_line(i, *spec.approach_m);
      const Eigen::Isometry3d first = dh_tcp(s.robot, r.whole.path[end - n], task.tcp);
      EXPECT_NEAR((first.translation() - at.translation()).norm(), *spec.approach_m, 1e-9);
    }
    if (spec.retreat_m) {
      const auto n = static_cast<std::size_t>(std::ceil(*spec.retreat_m / kLinearStepM - 1e-9));
      for (std::size_t i = end; i <= end + n; ++i) on_line(i, *spec.retreat_m);
    }
  }
  EXPECT_GT(lines, 0);
}

TEST(Task, ThePickAndPlaceExampleMeetsEveryTargetOfItsTcp) {
  const Scenario s = load_scenario(test::source_path("scenarios/task-pick-and-place.yaml"));
  ASSERT_GE(s.targets.size(), 6u);
  ASSERT_TRUE(s.tcp);
  const Task task = resolve_task(s);
  const TaskResult r = run_task(task);
  const CollisionModel& model = *task.model;
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(r.whole.success());
  EXPECT_TRUE(r.whole.metrics.collision_free);
  EXPECT_TRUE(check_path(*task.model, r.whole.path).collision_free);
  EXPECT_TRUE(r.whole.trajectory.has_value());
  expect_targets_met(s, task, r);
  expect_linear_moves(s, task, r);
  // The trajectory stops at every target: at the sample nearest each target (1 kHz), the joints
  // are at rest (a cruise through it would be near 1 rad/s).
  const auto speed_at_targets = [&](const Trajectory& trajectory) {
    const std::vector<TrajectoryState> samples = trajectory.sample(1000.0);
    std::vector<double> speeds;
    for (const TaskLeg& leg : r.legs) {
      const Joints& q = r.whole.path[static_cast<std::size_t>(leg.end_index)];
      std::size_t best = 0;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        if ((samples[i].position_rad - q).norm() < (samples[best].position_rad - q).norm()) best = i;
      }
      speeds.push_back(samples[best].velocity_rad_s.norm());
    }
    return speeds;
  };
  for (const double v : speed_at_targets(r.whole.trajectory->trajectory)) EXPECT_LT(v, 2e-2);
  // Without the stops some target is passed at speed: the check above can fail.
  const std::vector<double> free = speed_at_targets(plan_trajectory(model, r.whole.path, r.whole.timing).trajectory);
  EXPECT_GT(*std::max_element(free.begin(), free.end()), 0.1);
}

/// A pose over the robot whose nearest solution (shoulder front) and its wrist flip are blocked at
/// the elbow: only the shoulder-back branch reaches it collision-free, and the task plans to it.
TEST(Task, OnlyANonDefaultBranchReachesTheTargetAndTheTaskFindsIt) {
  const Robot robot = irb120();
  const Joints front = Joints(30, -20, -30, 60, 60, 0) * (kPi / 180.0);
  const Frame pose = ForwardKinematics(robot).flange(front);
  const std::vector<Joints> sols = solve_pose(robot, pose, Joints::Zero());
  ASSERT_GE(sols.size(), 4u);
  ASSERT_LT((sols.front() - front).norm(), 1e-9) << "the fixed rule (closest to home) picks the front branch";
  const Vec3 elbow = ForwardKinematics(robot).frames(front)[3].origin_m;
  const Eigen::Quaterniond q(pose.rotation);
  std::ostringstream text;
  text.precision(17);
  text << "start: {joints_deg: [0, 0, 0, 0, 0, 0]}\n"
       << "obstacles:\n  - {name: block, center: [" << elbow.x() << ", " << elbow.y() << ", " << elbow.z()
       << "], radius: 0.03}\n"
       << "targets:\n  - {name: over, position: [" << pose.origin_m.x() << ", " << pose.origin_m.y() << ", "
       << pose.origin_m.z() << "], orientation: [" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z()
       << "]}\n";
  const Scenario s = parse_scenario_text(text.str(), "branch.yaml");
  const Task task = resolve_task(s);
  const CollisionModel& model = *task.model;
  EXPECT_LT(model.clearance_m(front), 0.0) << "the default branch is blocked";
  int free_front = 0;
  for (const Joints& c : sols) free_front += ik_branch(robot, c) < 4 && model.clearance_m(c) > 0.0 ? 1 : 0;
  EXPECT_EQ(free_front, 0) << "every shoulder-front solution collides";
  const TaskResult r = run_task(task);
  ASSERT_TRUE(r.success) << r.message;
  ASSERT_EQ(r.legs.size(), 1u);
  EXPECT_GE(r.legs[0].branch, 4) << "shoulder back";
  expect_targets_met(s, task, r);

  // goal_branch pins a branch: the flipped wrist of the back shoulder (5), not the cheapest (4).
  const std::string pinned = text.str().substr(0, text.str().size() - 2) + ", goal_branch: 5}\n";
  const Scenario sp = parse_scenario_text(pinned, "pinned.yaml");
  const Task tp = resolve_task(sp);
  for (const Joints& c : tp.targets[0].candidates) EXPECT_EQ(ik_branch(robot, c), 5);
  const TaskResult rp = run_task(tp);
  ASSERT_TRUE(rp.success) << rp.message;
  EXPECT_EQ(rp.legs[0].branch, 5);
  expect_targets_met(sp, tp, rp);
}

/// The cost rule's choice is the cheapest of all combinations (brute force, seeded random tasks).
TEST(Task, ChooseBranchesIsTheCheapestCombination) {
  const Robot robot = irb120();
  std::mt19937_64 rng(1818);
  for (int trial = 0; trial < test::scaled(6); ++trial) {
    Task task;
    std::vector<Obstacle> obstacles = {{Sphere{Vec3(0.35, 0.1, 0.35), 0.08}, "a"},
                                       {Sphere{Vec3(0.0, -0.35, 0.45), 0.06}, "b"}};
    task.model = std::make_shared<CollisionModel>(robot, obstacles);
    task.start = Joints::Zero();
    for (int t = 0; t < 3; ++t) {
      TaskTarget target;
      while (target.candidates.size() < 3) {
        const Joints q = test::random_joints(robot, rng);
        if (task.model->clearance_m(q) > 0) target.candidates.push_back(q);
      }
      task.targets.push_back(target);
    }
    const auto cost = [&](const Joints& a, const Joints& b) {
      MotionCheckSettings m;
      m.margin_m = task.settings.clearance_margin_m;
      return (b - a).norm() + (check_segment(*task.model, a, b, m).collision_free ? 0.0 : kBlockedLegPenaltyRad);
    };
    double best = 1e300;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        for (int c = 0; c < 3; ++c) {
          const double v = cost(task.start, task.targets[0].candidates[a]) +
                           cost(task.targets[0].candidates[a], task.targets[1].candidates[b]) +
                           cost(task.targets[1].candidates[b], task.targets[2].candidates[c]);
          best = std::min(best, v);
        }
      }
    }
    const std::vector<int> ch = choose_branches(task, task.start, 0, {});
    ASSERT_EQ(ch.size(), 3u);
    const auto at = [&](int t) { return task.targets[t].candidates[static_cast<std::size_t>(ch[t])]; };
    const double chosen = cost(task.start, at(0)) + cost(at(0), at(1)) + cost(at(1), at(2));
    EXPECT_NEAR(chosen, best, 1e-9);
    // An excluded candidate is never chosen.
    const std::vector<int> ex = choose_branches(task, task.start, 0, {{ch[0]}});
    EXPECT_NE(ex[0], ch[0]);
  }
}

/// A leg whose chosen solution cannot be planned to is retried on the next solution; a leg that
/// fails on every one stops the task there, the legs so far kept, the message naming the leg.
TEST(Task, AFailedLegIsRetriedOnAnotherSolutionElseStopsTheTask) {
  const Robot robot = irb120();
  Task task;
  task.model = std::make_shared<CollisionModel>(robot, std::vector<Obstacle>{});
  const Joints a = Joints(20, 10, 0, 0, 30, 0) * (kPi / 180.0);
  const Joints b1 = Joints(-20, 10, 0, 0, 30, 0) * (kPi / 180.0);
  const Joints b2 = Joints(-25, 10, 0, 0, 30, 0) * (kPi / 180.0);
  const Joints c = Joints(0, 20, 10, 0, 30, 0) * (kPi / 180.0);
  task.targets = {{"a", "target 0 ('a')", {a}, {}, false, {}, {}},
                  {"b", "target 1 ('b')", {b1, b2}, {}, false, {}, {}},
                  {"c", "target 2 ('c')", {c}, {}, false, {}, {}}};
  for (auto& t : task.targets) t.tcp_target.origin_m = task.model->kinematics().flange_position(t.candidates[0]);
  task.targets[1].tcp_target.origin_m = task.model->kinematics().flange_position(b2);
  PipelineOptions o;
  o.time = false;
  // A planner that cannot reach b1 nor c: a straight line otherwise.
  o.planner = [&](const Problem& p) {
    PlanResult r;
    r.planner = "test";
    r.path = {p.start};
    if (p.goal == b1 || p.goal == c) {
      r.status = PlanStatus::kNoPath;
      r.message = "blocked by the test";
      return r;
    }
    r.path.push_back(p.goal);
    r.status = PlanStatus::kReached;
    return r;
  };
  const TaskResult r = run_task(task, o);
  EXPECT_FALSE(r.success);
  ASSERT_EQ(r.legs.size(), 3u);
  EXPECT_EQ(r.legs[0].status, "reached");
  EXPECT_EQ(r.legs[1].status, "reached");
  EXPECT_EQ(r.legs[1].goal, b2) << "the second solution, after the first failed";
  EXPECT_EQ(r.legs[1].attempts, 2);
  EXPECT_EQ(r.legs[2].status, "no_path");
  EXPECT_NE(r.message.find("leg 2 to target 2 ('c')"), std::string::npos) << r.message;
  EXPECT_EQ(r.whole.path.back(), b2) << "the legs reached so far are kept";
  EXPECT_FALSE(r.whole.trajectory.has_value());
}

}  // namespace
}  // namespace apfstar
