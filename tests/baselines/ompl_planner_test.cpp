// The OMPL baselines: every planner plans a scene whose straight motion collides and returns a
// certified path from the start exactly to the goal; seeds make rrt-connect repeatable in one
// process; bad endpoints and spent budgets give their statuses; the lastValid bisection.
#include "apfstar/baselines/ompl_planner.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/planning/path_metrics.hpp"

namespace apfstar {
namespace {

Joints deg(double a, double b, double c, double d, double e, double f) {
  Joints q;
  q << a, b, c, d, e, f;
  return q * (kPi / 180.0);
}

/// Joint 1 swings 120 deg; a sphere sits on the flange's way at the middle of the swing.
Problem blocked_swing(const std::string& planner) {
  const Robot robot = irb120();
  const Joints start = deg(60, 30, 0, 0, 30, 0);
  const Joints goal = deg(-60, 30, 0, 0, 30, 0);
  const CollisionModel bare(robot, {});
  const Vec3 middle = bare.kinematics().flange_position(deg(0, 30, 0, 0, 30, 0));
  Problem p =
      make_problem(std::make_shared<CollisionModel>(robot, std::vector<Sphere>{Sphere{middle, 0.08}}), start, goal);
  p.settings.name = planner;
  p.settings.budget.time_limit_s = 5.0;
  p.settings.ompl.first_solution = true;
  p.settings.seed = 3;
  return p;
}

TEST(OmplPlanner, TheSceneNeedsPlanning) {
  const Problem p = blocked_swing("rrt-connect");
  EXPECT_GT(p.model->clearance_m(p.start), 0.02);
  EXPECT_GT(p.model->clearance_m(p.goal), 0.02);
  EXPECT_FALSE(check_segment(*p.model, p.start, p.goal).collision_free);
}

class EveryOmplPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryOmplPlanner, ReturnsACertifiedPathFromStartExactlyToGoal) {
  for (const std::int64_t simplify : {0, 1}) {
    Problem p = blocked_swing(GetParam());
    p.settings.ompl.simplify = simplify;
    const PlanResult r = plan_ompl(p);
    ASSERT_EQ(r.status, PlanStatus::kReached) << GetParam() << ": " << r.message;
    EXPECT_EQ(r.planner, GetParam());
    ASSERT_GE(r.path.size(), 3u) << "the straight motion collides, so the path must bend";
    EXPECT_EQ(r.path.front(), p.start);
    EXPECT_EQ(r.path.back(), p.goal);
    const PathMetrics m = measure_path(*p.model, r.path, p.goal_position_m);
    EXPECT_TRUE(m.collision_free);
    EXPECT_TRUE(m.within_limits);
    EXPECT_LT(m.target_error_m, 1e-12);
    EXPECT_GT(r.iterations, 0);
    EXPECT_GT(r.planning_time_s, 0.0);  // reported; how long is the machine's business
  }
}

INSTANTIATE_TEST_SUITE_P(Baselines, EveryOmplPlanner, ::testing::Values("rrt-connect", "prm", "rrt-star", "bit-star"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string n = param.param;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

TEST(OmplPlanner, NamesAreKnown) {
  for (const char* n : {"rrt-connect", "prm", "rrt-star", "bit-star"}) EXPECT_TRUE(is_ompl_planner(n)) << n;
  EXPECT_FALSE(is_ompl_planner("apf-astar"));
  EXPECT_FALSE(is_ompl_planner("rrt"));
}

TEST(OmplPlanner, TheSameSeedGivesTheSamePathInOneProcess) {
  Problem p = blocked_swing("rrt-connect");
  const PlanResult a = plan_ompl(p);
  const PlanResult b = plan_ompl(p);
  p.settings.seed = 4;
  const PlanResult c = plan_ompl(p);
  p.settings.seed = 3;
  const PlanResult d = plan_ompl(p);
  ASSERT_TRUE(a.success() && b.success() && c.success() && d.success());
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.path, d.path) << "another seed in between must not change seed 3's path";
  EXPECT_NE(a.path, c.path);
}

TEST(OmplPlanner, StartInCollisionIsBlocked) {
  Problem p = blocked_swing("rrt-connect");
  p.model = std::make_shared<CollisionModel>(
      irb120(), std::vector<Sphere>{Sphere{p.model->kinematics().flange_position(p.start), 0.05}});
  const PlanResult r = plan_ompl(p);
  EXPECT_EQ(r.status, PlanStatus::kBlocked);
  ASSERT_EQ(r.path.size(), 1u);
  EXPECT_EQ(r.path.front(), p.start);
  EXPECT_NE(r.message.find("start configuration is in collision"), std::string::npos) << r.message;
}

TEST(OmplPlanner, GoalInCollisionOrOutsideTheLimitsIsNoPath) {
  Problem p = blocked_swing("rrt-connect");
  p.model = std::make_shared<CollisionModel>(
      irb120(), std::vector<Sphere>{Sphere{p.model->kinematics().flange_position(p.goal), 0.05}});
  PlanResult r = plan_ompl(p);
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_NE(r.message.find("goal configuration is in collision"), std::string::npos) << r.message;

  p = blocked_swing("rrt-connect");
  p.goal[2] = deg_to_rad(80);  // joint 3 is limited to [-110, 70] deg
  r = plan_ompl(p);
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_NE(r.message.find("joint 3 outside its limits"), std::string::npos) << r.message;
}

TEST(OmplPlanner, ASpentBudgetIsTimeBudgetWithACertifiedPartialPath) {
  Problem p = blocked_swing("rrt-connect");
  p.settings.budget.time_limit_s = 1e-6;
  const PlanResult r = plan_ompl(p);
  EXPECT_EQ(r.status, PlanStatus::kTimeBudget) << r.message;
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), p.start);
  EXPECT_TRUE(check_path(*p.model, r.path).collision_free);
}

TEST(OmplPlanner, UnknownNameIsNoPath) {
  Problem p = blocked_swing("rrt");
  const PlanResult r = plan_ompl(p);
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_NE(r.message.find("unknown OMPL planner 'rrt'"), std::string::npos);
}

TEST(OmplPlanner, TheMarginIsKeptOnEverySegment) {
  Problem p = blocked_swing("rrt-connect");
  p.settings.clearance_margin_m = 0.02;
  const PlanResult r = plan_ompl(p);
  ASSERT_TRUE(r.success()) << r.message;
  MotionCheckSettings with_margin;
  with_margin.margin_m = 0.02;
  EXPECT_TRUE(check_path(*p.model, r.path, with_margin).collision_free);
}

TEST(OmplLastValid, IsOneForAFreeSegmentAndJustBeforeTheContactOtherwise) {
  const Problem p = blocked_swing("rrt-connect");
  const MotionCheckSettings s;
  const Joints free_end = deg(40, 30, 0, 0, 30, 0);
  EXPECT_EQ(ompl_detail::last_valid_fraction(*p.model, p.start, free_end, s), 1.0);

  const double t = ompl_detail::last_valid_fraction(*p.model, p.start, p.goal, s);
  const SegmentCheck full = check_segment(*p.model, p.start, p.goal, s);
  ASSERT_FALSE(full.collision_free);
  EXPECT_GT(t, 0.0);
  EXPECT_LE(t, full.stop_t);
  EXPECT_GT(t, 0.97 * full.stop_t) << "the bisection should end close to the contact";
  const Joints last = p.start + t * (p.goal - p.start);
  EXPECT_TRUE(check_segment(*p.model, p.start, last, s).collision_free);
}

}  // namespace
}  // namespace apfstar
