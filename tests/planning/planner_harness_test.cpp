// One harness every planner must pass: seeded random scenes, every path certified and densely
// re-checked, within the limits, from the start, to the goal on success; failures return
// certified partial paths; the same seed gives the same path; worlds with no way out end with a
// non-success status within the budget.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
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
    std::printf("[ harness  ] %-10s reached %d of %d scenes (max_iterations %lld), %.2f s planning\n",
                name.c_str(), successes[name], scenes, static_cast<long long>(harness_iterations(name)),
                seconds[name]);
  }
  EXPECT_GT(successes["apf-astar"], successes["apf-joint"]);
}

/// The arm at `q` with its forearm and wrist inside a cage of small spheres 0.5 mm from them, in
/// many directions around each, so that nearly every step of 0.5 deg or more collides (the
/// upper arm is left out: every configuration passes its shoulder end, so caging it would leave
/// no valid goal anywhere).
Problem boxed_in(const Joints& q, const PlannerSettings& settings) {
  const Robot robot = irb120();
  const CollisionModel bare(robot, {});
  LinkGeometry g;
  bare.geometry(q, g);
  std::vector<Sphere> cage;
  const double r = 0.02;
  for (const int c : {1, 2}) {
    const Capsule& cap = g.capsules[c];
    const Vec3 axis = (cap.b_m - cap.a_m).normalized();
    Vec3 side = axis.unitOrthogonal();
    for (int k = 0; k <= 4; ++k) {
      const Vec3 p = cap.a_m + (k / 4.0) * (cap.b_m - cap.a_m);
      for (int a = 0; a < 8; ++a) {
        const Vec3 dir = Eigen::AngleAxisd(a * kPi / 4, axis) * side;
        cage.push_back({p + dir * (cap.radius_m + r + 0.0005), r});
      }
    }
    cage.push_back({cap.a_m - axis * (cap.radius_m + r + 0.0005), r});
    cage.push_back({cap.b_m + axis * (cap.radius_m + r + 0.0005), r});
  }
  // Keep the spheres clear of every capsule (those near a joint touch the next link too).
  std::erase_if(cage, [&](const Sphere& s) { return !(CollisionModel(robot, {s}).clearance_m(q) > 0.0002); });
  Problem p;
  p.model = std::make_shared<CollisionModel>(robot, cage);
  p.start = q;
  p.goal = q;
  p.goal[0] += deg_to_rad(90);
  p.goal_position_m = p.model->kinematics().flange_position(p.goal);
  p.settings = settings;
  return p;
}

TEST(PlannerHarness, AWorldWithNoWayOutEndsWithoutSuccessWithinTheBudget) {
  Joints q;
  q << 0.3, 0.2, -0.3, 0.5, 0.6, 0.0;
  const Problem cage = boxed_in(q, cage_settings("apf-astar"));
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

/// The constant of the time bound: 50 ms, times APFSTAR_TIME_SLACK (default 1; 20 when the
/// case scale is below 1, as in the sanitizer build, whose collision checks are 10-50 times
/// slower: OMPL's prm measured 0.6 s there for a 0.2 s budget).
double time_slack_s() {
  if (const char* f = std::getenv("APFSTAR_TIME_SLACK")) return 0.05 * std::atof(f);
  const char* scale = std::getenv("APFSTAR_TEST_SCALE");
  return 0.05 * (scale && std::atof(scale) < 1.0 ? 20.0 : 1.0);
}

/// A correctness bound, not a speed test: with unlimited iterations, a hard world (the cage with
/// the goal outside: no way out) and 0.2 s, every planner returns within 1.1 x 0.2 s plus a
/// constant, with a valid, non-successful result; the OMPL baselines too.
TEST(PlannerHarness, EveryPlannerHonoursItsTimeBudgetInAWorldWithNoWayOut) {
  Joints q;
  q << 0.3, 0.2, -0.3, 0.5, 0.6, 0.0;
  const Problem cage = boxed_in(q, cage_settings("apf-astar"));
  std::mt19937_64 rng(8);
  Joints outside;
  do {
    outside = test::random_joints(cage.model->robot(), rng);
  } while (!(cage.model->clearance_m(outside) > 0.01) || std::abs(outside[0] - q[0]) < deg_to_rad(60));
  const double budget_s = 0.2;
  const double bound_s = 1.1 * budget_s + time_slack_s();
  for (const std::string& name : kAllPlanners) {
    Problem p = cage;
    p.settings = cage_settings(name);
    p.settings.budget.max_iterations = 1'000'000'000;
    p.settings.astar.max_expansions = 1'000'000'000;
    p.settings.budget.time_limit_s = budget_s;
    p.goal = outside;
    p.goal_position_m = cage.model->kinematics().flange_position(outside);
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = plan(p);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ budget   ] %-11s %.3f s wall for a %.1f s budget (bound %.3f s): %s\n", name.c_str(), wall_s,
                budget_s, bound_s, to_string(r.status));
    EXPECT_LE(wall_s, bound_s) << name << ": " << r.message;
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
