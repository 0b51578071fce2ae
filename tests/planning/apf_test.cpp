// Joint-limit projection, the classical APF (`apf`) and the modified APF alone (`apf-joint`).
#include "apfstar/planning/apf.hpp"

#include <gtest/gtest.h>

#include "apfstar/planning/path_metrics.hpp"
#include "apfstar/planning/planner.hpp"
#include "apfstar/registry/planners.hpp"
#include "planning/planning_fixtures.hpp"

namespace apfstar {
namespace {

constexpr double kStep = deg_to_rad(2.0);

Joints deg(double a, double b, double c, double d, double e, double f) {
  Joints q;
  q << a, b, c, d, e, f;
  return q * (kPi / 180.0);
}

PlannerSettings named(const char* name) {
  PlannerSettings s;
  s.name = name;
  return s;
}

// ---- limited_step --------------------------------------------------------------------------

TEST(LimitedStep, AFreeStepHasLengthLambdaAlongTheDirection) {
  const Robot robot = irb120();
  const Joints q = Joints::Zero();
  const Joints dir = deg(1, -2, 3, 0, 1, 5);
  const Joints next = limited_step(robot, q, dir, kStep);
  EXPECT_NEAR((next - q).norm(), kStep, 1e-15);
  EXPECT_NEAR((next - q).normalized().dot(dir.normalized()), 1.0, 1e-15);
}

TEST(LimitedStep, AJointAtItsLimitPushedOutwardIsDroppedAndTheRestRenormalised) {
  const Robot robot = irb120();
  Joints q = Joints::Zero();
  q[2] = robot.joints[2].max_rad;  // joint 3 at +70 deg
  const Joints dir = deg(1, 0, 10, 0, 0, 0);
  const Joints next = limited_step(robot, q, dir, kStep);
  EXPECT_EQ(next[2], robot.joints[2].max_rad);
  EXPECT_NEAR(next[0] - q[0], kStep, 1e-15);  // all of lambda goes to joint 1
}

TEST(LimitedStep, AStepCrossingALimitStopsOnIt) {
  const Robot robot = irb120();
  Joints q = Joints::Zero();
  q[4] = robot.joints[4].min_rad + deg_to_rad(0.5);
  const Joints next = limited_step(robot, q, deg(0, 0, 0, 0, -1, 0), kStep);
  EXPECT_EQ(next[4], robot.joints[4].min_rad);
  EXPECT_TRUE(robot.within_limits(next));
}

TEST(LimitedStep, ReturnsTheConfigurationItselfWhenEveryMovingJointIsPinned) {
  const Robot robot = irb120();
  Joints q = Joints::Zero();
  q[0] = robot.joints[0].min_rad;
  q[1] = robot.joints[1].max_rad;
  EXPECT_EQ(limited_step(robot, q, deg(-1, 1, 0, 0, 0, 0), kStep), q);
  EXPECT_EQ(limited_step(robot, q, Joints::Zero(), kStep), q);
}

// ---- classical APF -------------------------------------------------------------------------

TEST(ClassicalApf, InFreeSpaceItOscillatesNearTheTargetWithoutReachingItExactly) {
  // The fixed 2 deg step cannot settle on the target: the local-minimum rule stops it close by.
  const Joints start = deg(30, 10, 10, 0, 30, 0);
  const Joints goal = deg(-40, 30, -10, 20, 40, 10);
  const Problem p = test::make_problem(start, goal, {}, named("apf"));
  const PlanResult r = plan(p);
  const PathMetrics m = measure_path(*p.model, r.path, p.goal_position_m);
  EXPECT_EQ(r.status, PlanStatus::kLocalMinimum) << r.message;
  EXPECT_LT(m.target_error_m, 0.05);
  EXPECT_GT(m.target_error_m, 1e-6);
  EXPECT_NE(r.message.find("oscillating"), std::string::npos) << r.message;
  EXPECT_TRUE(m.collision_free);
  EXPECT_EQ(r.path.front(), start);
  EXPECT_EQ(r.iterations + 1, static_cast<std::int64_t>(r.path.size()));
}

TEST(ClassicalApf, ReportsReachedWhenTheGoalToleranceAllowsItsOwnError) {
  const Joints start = deg(30, 10, 10, 0, 30, 0);
  const Joints goal = deg(-40, 30, -10, 20, 40, 10);
  PlannerSettings s = named("apf");
  s.goal_tolerance_m = 0.05;
  const Problem p = test::make_problem(start, goal, {}, s);
  const PlanResult r = plan(p);
  EXPECT_EQ(r.status, PlanStatus::kReached) << r.message;
  EXPECT_LE(test::target_error(p, r), 0.05);
}

TEST(ClassicalApf, CannotReachATargetNextToAnObstacle) {
  // A sphere 0.06 m beyond the flange along its axis: at the target the repulsion is not zero,
  // so the equilibrium lies away from it (the paper's "unreachable target").
  const Joints start = deg(60, 0, 0, 0, 20, 0);
  const Joints goal = deg(0, 20, 10, 0, 30, 0);
  const Frame flange = ForwardKinematics(irb120()).flange(goal);
  const double r = 0.05;
  const Sphere s{flange.apply(Vec3(0, 0, 0.06 + r)), r};
  const Problem p = test::make_problem(start, goal, {s}, named("apf"));
  ASSERT_GT(p.model->clearance_m(goal), 0.0);
  const PlanResult res = plan(p);
  EXPECT_NE(res.status, PlanStatus::kReached) << res.message;
  EXPECT_GT(test::target_error(p, res), 0.05) << res.message;
  // The modified field's safe-distance factor removes the repulsion at the target.
  Problem q = p;
  q.settings.name = "apf-astar";
  const PlanResult hybrid = plan(q);
  EXPECT_EQ(hybrid.status, PlanStatus::kReached) << hybrid.message;
  EXPECT_LT(test::target_error(q, hybrid), 1e-6);
}

TEST(ClassicalApf, StopsBlockedNamingTheLinkWhenALinkWouldHitAnObstacleTheFlangeDoesNotFeel) {
  // Find the classical path in free space; put a sphere on the forearm at its middle, far
  // from every flange position of the path (so the end effector is never repelled).
  const Joints start = deg(80, -10, 20, 0, 30, 0);
  const Joints goal = deg(-80, 10, 0, 0, 30, 0);
  const Problem free = test::make_problem(start, goal, {}, named("apf"));
  const PlanResult r0 = plan(free);
  ASSERT_GT(r0.path.size(), 20u);
  LinkGeometry g;
  free.model->geometry(r0.path[r0.path.size() / 2], g);
  const Capsule& forearm = g.capsules[1];
  const Sphere s{forearm.a_m + 0.1 * (forearm.b_m - forearm.a_m), 0.03};
  const ForwardKinematics& fk = free.model->kinematics();
  for (const Joints& q : r0.path) ASSERT_GT((fk.flange_position(q) - s.center_m).norm() - s.radius_m, 0.15);
  const Problem p = test::make_problem(start, goal, {s}, named("apf"));
  ASSERT_GT(p.model->clearance_m(start), 0.0);
  const PlanResult r = plan(p);
  EXPECT_EQ(r.status, PlanStatus::kBlocked) << r.message;
  EXPECT_NE(r.message.find("obstacle 1"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("link '"), std::string::npos) << r.message;
  EXPECT_TRUE(check_path(*p.model, r.path).collision_free);  // the partial path is certified
}

TEST(ClassicalApf, StopsAtTheIterationCap) {
  PlannerSettings s = named("apf");
  s.budget.max_iterations = 5;
  const Problem p = test::make_problem(deg(30, 10, 10, 0, 30, 0), deg(-40, 30, -10, 20, 40, 10), {}, s);
  const PlanResult r = plan(p);
  EXPECT_EQ(r.status, PlanStatus::kIterationBudget);
  EXPECT_EQ(r.iterations, 5);
  EXPECT_EQ(r.path.size(), 6u);
}

TEST(ClassicalApf, TrappedByAnObstacleBetweenStartAndTarget) {
  // A sphere centred on the midpoint of the flange's start and target positions, the flange
  // heading straight at it: attraction and repulsion balance in front of it.
  const Joints start = deg(45, 0, 0, 0, 0, 0);
  const Joints goal = deg(-45, 0, 0, 0, 0, 0);
  const ForwardKinematics fk(irb120());
  const Vec3 mid = 0.5 * (fk.flange_position(start) + fk.flange_position(goal));
  const Problem p = test::make_problem(start, goal, {{mid, 0.1}}, named("apf"));
  ASSERT_GT(p.model->clearance_m(start), 0.0);
  ASSERT_GT(p.model->clearance_m(goal), 0.0);
  const PlanResult r = plan(p);
  EXPECT_TRUE(r.status == PlanStatus::kLocalMinimum || r.status == PlanStatus::kBlocked) << r.message;
  EXPECT_GT(test::target_error(p, r), 0.1) << r.message;
  Problem h = p;
  h.settings.name = "apf-astar";
  const PlanResult hybrid = plan(h);
  EXPECT_EQ(hybrid.status, PlanStatus::kReached) << hybrid.message;
  EXPECT_LT(test::target_error(h, hybrid), 1e-9);
}

// ---- modified APF alone --------------------------------------------------------------------

TEST(ModifiedApf, ReachesTheGoalConfigurationExactlyInFreeSpace) {
  const Problem p =
      test::make_problem(deg(30, 10, 10, 0, 30, 0), deg(-40, 30, -10, 20, 40, 10), {}, named("apf-joint"));
  const PlanResult r = plan(p);
  EXPECT_EQ(r.status, PlanStatus::kReached);
  EXPECT_EQ(r.path.back(), p.goal);
  EXPECT_EQ(r.path.size(), 2u);  // the straight-line finish is tried at the start
  EXPECT_EQ(r.iterations, 0);
}

TEST(ModifiedApf, StopsInALocalMinimumWhereTheFieldTrapsIt) {
  // A seeded random scene (one sphere across the straight joint motion) where the descent
  // settles 0.84 m from the target.
  Joints start, goal;
  start << -2.8739268423850333, 0.65711699895755737, -1.7773945055742268, 2.1194936977193097, -0.23658527878388846,
      4.9413460015997588;
  goal << 0.67867940362495416, 0.93619143828513529, -0.52964510010407384, 1.7204602982173154, -0.76799986205459336,
      -0.31484471493056532;
  const Sphere s{Vec3(0.17037629674652929, -0.19756174189748948, 0.42240155881967534), 0.14205627132624915};
  const Problem p = test::make_problem(start, goal, {s}, named("apf-joint"));
  ASSERT_FALSE(check_segment(*p.model, start, goal).collision_free);
  const PlanResult r = plan(p);
  EXPECT_EQ(r.status, PlanStatus::kLocalMinimum) << r.message;
  EXPECT_EQ(r.local_minima, 1);
  EXPECT_GT(test::target_error(p, r), 0.5);
  EXPECT_NE(r.message.find("stopped in a local minimum"), std::string::npos) << r.message;
  EXPECT_TRUE(check_path(*p.model, r.path).collision_free);
  // The hybrid escapes the same minimum.
  Problem h = p;
  h.settings.name = "apf-astar";
  const PlanResult e = plan(h);
  EXPECT_EQ(e.status, PlanStatus::kReached) << e.message;
  EXPECT_GE(e.local_minima, 1);
  EXPECT_LT(test::target_error(h, e), 1e-9);
}

TEST(ModifiedApf, EveryStepIsAtMostLambdaAndWithinTheLimits) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < test::scaled(30); ++k) {
    Problem p = test::random_scene(rng, {}, named("apf-joint"));
    const PlanResult r = plan(p);
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      if (i + 1 == r.path.size() && r.status == PlanStatus::kReached) break;  // the finish segment
      EXPECT_LE((r.path[i] - r.path[i - 1]).norm(), kStep * (1 + 1e-12));
      EXPECT_TRUE(p.model->robot().within_limits(r.path[i]));
    }
  }
}

}  // namespace
}  // namespace apfstar
