// One harness every planner must pass: seeded random scenes, every path certified and densely
// re-checked, within the limits, from the start, to the goal on success; failures return
// certified partial paths; the same seed gives the same path; worlds with no way out end with a
// non-success status, on the time budget when iterations are unlimited.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "apfstar/planning/path_verdict.hpp"
#include "apfstar/planning/planner.hpp"
#include "apfstar/registry/planners.hpp"
#include "planning/planning_fixtures.hpp"

namespace apfstar {
namespace {

const std::vector<std::string> kPlanners = {"apf", "apf-joint", "astar", "apf-astar"};
/// Every planner plan() knows: ours and the OMPL baselines.
const std::vector<std::string> kAllPlanners = {"apf",         "apf-joint", "astar",    "apf-astar",
                                               "rrt-connect", "prm",       "rrt-star", "bit-star"};

/// Budgets enough to exercise escapes and searches, short for failures (A* expansions cost 12
/// segment checks each, APF steps one).
std::int64_t harness_iterations(const std::string& name) { return name == "astar" ? 1000 : 3000; }

PlannerSettings harness_settings(const std::string& name) {
  PlannerSettings s;
  s.name = name;
  s.budget.max_iterations = harness_iterations(name);
  s.budget.time_limit_s = 5.0;
  return s;
}

/// The cages below leave 0.5 mm around the arm: those tests are about having no way out, not
/// about margins, so they keep no clearance margin (the default is 5 mm since issue #14).
PlannerSettings cage_settings(const std::string& name) {
  PlannerSettings s = harness_settings(name);
  s.clearance_margin_m = 0.0;
  return s;
}

/// Everything a result must satisfy, whatever its status.
void expect_valid(const Problem& p, const PlanResult& r, const std::string& where) {
  SCOPED_TRACE(where + ": " + r.message);
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), p.start);
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(r.planner, p.settings.name);
  EXPECT_LE(r.iterations, p.settings.budget.max_iterations);
  EXPECT_GE(r.planning_time_s, 0.0);
  const Robot& robot = p.model->robot();
  for (const Joints& q : r.path) EXPECT_TRUE(robot.within_limits(q, 1e-12));
  const PathCheck c = check_path(*p.model, r.path);
  EXPECT_TRUE(c.collision_free) << "segment " << c.first_colliding_segment;
  if (r.success()) {
    EXPECT_EQ(certification_failure(p, r.path), std::nullopt);
    EXPECT_EQ(test::dense_recheck(*p.model, r.path), -1);
    if (p.settings.name == "apf") {
      EXPECT_LE(test::target_error(p, r), p.settings.goal_tolerance_m);
    } else {
      EXPECT_EQ(r.path.back(), p.goal);
      EXPECT_LT(test::target_error(p, r), 1e-9);
    }
  } else {
    EXPECT_NE(r.status, PlanStatus::kReached);
  }
}

TEST(PlannerHarness, EveryPlannerReturnsCertifiedPathsOnSeededRandomScenes) {
  const int scenes = test::scaled(1000);
  std::mt19937_64 rng(424242);
  std::map<std::string, int> successes;
  std::map<std::string, double> seconds;
  for (int i = 0; i < scenes; ++i) {
    const Problem base = test::random_scene(rng);
    for (const std::string& name : kPlanners) {
      Problem p = base;
      p.settings = harness_settings(name);
      const PlanResult r = plan(p);
      expect_valid(p, r, "scene " + std::to_string(i) + " " + name);
      if (r.success()) ++successes[name];
      seconds[name] += r.planning_time_s;
      if (i % 25 == 0) {  // the same seed and scene give the same path
        const PlanResult again = plan(p);
        EXPECT_EQ(again.path, r.path) << name << " scene " << i;
        EXPECT_EQ(again.status, r.status);
        EXPECT_EQ(again.iterations, r.iterations);
      }
    }
    if (HasFailure()) {
      ADD_FAILURE() << "first failing scene: " << i;
      break;
    }
  }
  for (const std::string& name : kPlanners) {
    std::printf("[ harness  ] %-10s reached %d of %d scenes (max_iterations %lld), %.2f s planning\n", name.c_str(),
                successes[name], scenes, static_cast<long long>(harness_iterations(name)), seconds[name]);
  }
  EXPECT_GT(successes["apf-astar"], successes["apf-joint"]);
}

TEST(PlannerHarness, AWorldWithNoWayOutEndsWithoutSuccessWithinTheBudget) {
  Joints q;
  q << 0.3, 0.2, -0.3, 0.5, 0.6, 0.0;
  const Problem cage = test::boxed_in(q, cage_settings("apf-astar"));
  const CollisionModel& model = *cage.model;
  ASSERT_GT(model.clearance_m(q), 0.0);
  // Every single-joint step of lambda from the start collides, except joint 6 (which turns the
  // wrist capsule about its own axis) and small turns of joint 4.
  for (int j = 0; j < 5; ++j) {
    for (const double sign : {-1.0, 1.0}) {
      Joints n = q;
      n[j] += sign * deg_to_rad(2.0);
      if (j != 3) {
        EXPECT_FALSE(check_segment(model, q, n).collision_free) << "joint " << j + 1;
      }
    }
  }
  // A valid goal far outside the cage.
  std::mt19937_64 rng(8);
  Joints outside;
  int tries = 0;
  do {
    outside = test::random_joints(model.robot(), rng);
    ASSERT_LT(++tries, 100000);
  } while (!(model.clearance_m(outside) > 0.01) || std::abs(outside[0] - q[0]) < deg_to_rad(60));
  for (const std::string& name : kPlanners) {
    PlannerSettings s = cage_settings(name);
    s.budget.max_iterations = 2000;
    Problem p = cage;
    p.settings = s;
    p.goal = outside;
    p.goal_position_m = model.kinematics().flange_position(outside);
    const PlanResult r = plan(p);
    expect_valid(p, r, name + " caged");
    EXPECT_FALSE(r.success()) << name << ": " << r.message;
    EXPECT_LE(r.iterations, s.budget.max_iterations);
    // The same cage with the goal inside it, a few degrees of joint 6 away: reached.
    Problem inside = p;
    inside.goal = q;
    inside.goal[5] += deg_to_rad(3);
    inside.goal_position_m = model.kinematics().flange_position(inside.goal);
    const PlanResult ri = plan(inside);
    expect_valid(inside, ri, name + " inside");
    EXPECT_TRUE(ri.success()) << name << ": " << ri.message;
  }
}

TEST(PlannerHarness, AStartInCollisionIsReportedAndNothingIsPlanned) {
  const Joints q = Joints::Zero();
  const ForwardKinematics fk(irb120());
  for (const std::string& name : kPlanners) {
    Problem p = test::make_problem(q, Joints::Constant(0.3), {{fk.flange_position(q), 0.05}}, harness_settings(name));
    const PlanResult r = plan(p);
    EXPECT_EQ(r.status, PlanStatus::kBlocked) << name;
    EXPECT_EQ(r.path.size(), 1u);
    EXPECT_NE(r.message.find("start configuration is in collision"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("obstacle 1"), std::string::npos) << r.message;
  }
}

/// With unlimited iterations, a hard world (the cage with the goal outside: no way out) and a
/// 20 ms budget, every planner that searches (A*, apf-astar, the OMPL baselines) stops on its
/// time budget, and the pure descents (apf, apf-joint), whose first step collides, stop blocked
/// at once; every result valid and non-successful. The budget is far shorter than A*'s search of
/// the whole cage (about 5000 expansions of 12 segment checks, then kNoPath), so every searcher
/// is still searching when it is spent, however fast the machine. How soon after the budget a
/// planner stops depends on the machine's load and is not asserted: bench/time_budget_bench.cpp
/// measures it, and PlanBudget's tests pin the iteration at which the budget trips on a fake clock.
TEST(PlannerHarness, EveryPlannerStopsOnItsTimeBudgetInAWorldWithNoWayOut) {
  Joints q;
  q << 0.3, 0.2, -0.3, 0.5, 0.6, 0.0;
  const Problem cage = test::boxed_in(q, cage_settings("apf-astar"));
  std::mt19937_64 rng(8);
  const Joints outside = test::goal_outside_cage(cage, q, rng);
  for (const std::string& name : kAllPlanners) {
    Problem p = cage;
    p.settings = cage_settings(name);
    p.settings.budget.max_iterations = 1'000'000'000;
    p.settings.astar.max_expansions = 1'000'000'000;
    p.settings.budget.time_limit_s = 0.02;
    p.goal = outside;
    p.goal_position_m = cage.model->kinematics().flange_position(outside);
    const PlanResult r = plan(p);
    std::printf("[ budget   ] %-11s %s after %lld iterations\n", name.c_str(), to_string(r.status),
                static_cast<long long>(r.iterations));
    const bool descent = name == "apf" || name == "apf-joint";
    EXPECT_EQ(r.status, descent ? PlanStatus::kBlocked : PlanStatus::kTimeBudget) << name << ": " << r.message;
    EXPECT_FALSE(r.success()) << name << ": " << r.message;
    ASSERT_FALSE(r.path.empty()) << name;
    EXPECT_EQ(r.path.front(), p.start) << name;
    EXPECT_TRUE(check_path(*p.model, r.path).collision_free) << name;
    EXPECT_FALSE(r.message.empty()) << name;
  }
}

/// Worlds where nothing can be planned end at once with the right status, for every planner:
/// the start in collision (blocked) and the goal in collision (no path; classical APF, which
/// aims at the goal's position, ends without success).
TEST(PlannerHarness, EveryPlannerRefusesAStartOrGoalInCollision) {
  const ForwardKinematics fk(irb120());
  const Joints home = Joints::Zero();
  const Joints other = Joints::Constant(0.3);
  for (const std::string& name : kAllPlanners) {
    PlannerSettings s = harness_settings(name);
    const PlanResult start = plan(test::make_problem(home, other, {{fk.flange_position(home), 0.05}}, s));
    EXPECT_EQ(start.status, PlanStatus::kBlocked) << name << ": " << start.message;
    EXPECT_NE(start.message.find("start configuration is in collision"), std::string::npos) << start.message;
    const Problem p = test::make_problem(home, other, {{fk.flange_position(other), 0.05}}, s);
    const PlanResult goal = plan(p);
    EXPECT_FALSE(goal.success()) << name << ": " << goal.message;
    EXPECT_TRUE(check_path(*p.model, goal.path).collision_free) << name;
    if (name == "apf") continue;  // classical APF aims at the goal position, not at a configuration
    EXPECT_EQ(goal.status, PlanStatus::kNoPath) << name << ": " << goal.message;
    EXPECT_NE(goal.message.find("goal configuration is in collision"), std::string::npos) << goal.message;
    EXPECT_EQ(goal.path.size(), 1u) << name;
  }
}

TEST(PlannerHarness, PlanDispatchesOnTheSettingsName) {
  const Problem base = test::make_problem(Joints::Zero(), Joints::Constant(0.2), {});
  for (const std::string& name : kPlanners) {
    Problem p = base;
    p.settings.name = name;
    EXPECT_EQ(plan(p).planner, name);
  }
  Problem p = base;
  EXPECT_EQ(plan(p).planner, "apf-astar");  // the default
  p.settings.name = "no-such-planner";
  const PlanResult r = plan(p);
  EXPECT_FALSE(r.success());
  EXPECT_NE(r.message.find("unknown planner"), std::string::npos);
}

}  // namespace
}  // namespace apfstar
