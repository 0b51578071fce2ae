// The two method variants (issue 17): `variant` sets the departure switches, explicit switches
// override it; the paper's pieces (centre distances on the flange only, the unnormalised step,
// the Cartesian classical step) against independent references; and the trap scene, where
// classical APF is trapped and the hybrid escapes by A* in both variants.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "apfstar/core/error.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/kinematics/forward.hpp"
#include "apfstar/planning/apf.hpp"
#include "apfstar/planning/planner.hpp"
#include "apfstar/planning/potential.hpp"
#include "apfstar/registry/planners.hpp"
#include "planning/planning_fixtures.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

Joints deg(double a, double b, double c, double d, double e, double f) {
  Joints q;
  q << a, b, c, d, e, f;
  return q * (kPi / 180.0);
}

PlannerSettings paper_settings(const char* name) {
  PlannerSettings s;
  s.name = name;
  EXPECT_TRUE(apply_variant(s, kVariantPaper));
  return s;
}

TEST(Variant, PaperSetsEveryDepartureAndRobustRestoresTheDefaults) {
  PlannerSettings s;
  apply_planner_setting(s, "variant", "paper", "--set variant");
  EXPECT_EQ(s.variant, "paper");
  EXPECT_FALSE(s.field.surface_distances);
  EXPECT_FALSE(s.field.repel_links);
  EXPECT_FALSE(s.field.repel_self);
  EXPECT_FALSE(s.descent.normalised_step);
  EXPECT_FALSE(s.descent.classical_jacobian);
  EXPECT_FALSE(s.descent.straight_line_finish);
  EXPECT_TRUE(s.astar.full_neighbourhood);
  EXPECT_EQ(s.astar.weight, 1.0);
  EXPECT_EQ(s.escape.fallback_after_failed_escapes, 0);
  EXPECT_EQ(s.descent.step_deg, 2.0) << "not a departure: the paper's lambda in both";
  apply_planner_setting(s, "variant", "robust", "--set variant");
  const PlannerSettings defaults;
  EXPECT_EQ(s.variant, defaults.variant);
  EXPECT_EQ(s.field.surface_distances, defaults.field.surface_distances);
  EXPECT_EQ(s.field.repel_links, defaults.field.repel_links);
  EXPECT_EQ(s.field.repel_self, defaults.field.repel_self);
  EXPECT_EQ(s.descent.normalised_step, defaults.descent.normalised_step);
  EXPECT_EQ(s.descent.classical_jacobian, defaults.descent.classical_jacobian);
  EXPECT_EQ(s.descent.straight_line_finish, defaults.descent.straight_line_finish);
  EXPECT_EQ(s.astar.full_neighbourhood, defaults.astar.full_neighbourhood);
  EXPECT_EQ(s.astar.weight, defaults.astar.weight);
  EXPECT_EQ(s.escape.fallback_after_failed_escapes, defaults.escape.fallback_after_failed_escapes);
  EXPECT_THROW(apply_planner_setting(s, "variant", "faithful", "--set variant"), InputError);
}

TEST(Variant, ExplicitSwitchesOverrideItWhereverTheyStandInTheSection) {
  // The switch before the variant in the file still wins: the variant is applied first.
  const Scenario sc = parse_scenario_text(
      "start: {joints_deg: [0, 0, 0, 0, 0, 0]}\n"
      "goal: {joints_deg: [10, 0, 0, 0, 0, 0]}\n"
      "planner: {straight_line_finish: 1, astar_weight: 3, variant: paper}\n",
      "s.yaml");
  EXPECT_EQ(sc.planner.variant, "paper");
  EXPECT_TRUE(sc.planner.descent.straight_line_finish);
  EXPECT_EQ(sc.planner.astar.weight, 3.0);
  EXPECT_FALSE(sc.planner.field.surface_distances) << "the other switches: the paper's";
  // On the command line the order decides: a later --set overrides.
  PlannerSettings s = sc.planner;
  apply_planner_setting(s, "normalised_step", "1", "--set normalised_step");
  EXPECT_TRUE(s.descent.normalised_step);
  apply_planner_setting(s, "variant", "paper", "--set variant");
  EXPECT_FALSE(s.descent.normalised_step);
}

TEST(Variant, ThePaperFieldIsEqs18To21OnTheFlangeWithCentreDistances) {
  // Independent reference: the printed formulas, evaluated from the flange position alone.
  const FieldSettings f = paper_settings("apf-joint").field;
  const ForwardKinematics fk(irb120());
  std::mt19937_64 rng(17);
  int near = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Joints q, goal;
    for (int j = 0; j < kDof; ++j) {
      q[j] = test::uniform(rng, -1.5, 1.5);
      goal[j] = test::uniform(rng, -1.5, 1.5);
    }
    const Vec3 x = fk.flange_position(q);
    const Vec3 xt = fk.flange_position(goal);
    // A sphere whose centre is 0.05-0.2 m from the flange: inside d_o = 0.15 m or not.
    Vec3 dir(test::uniform(rng, -1, 1), test::uniform(rng, -1, 1), test::uniform(rng, -1, 1));
    dir.normalize();
    const Sphere s{x + test::uniform(rng, 0.05, 0.2) * dir, 0.03};
    const CollisionModel model(irb120(), {s});
    const JointPotential u(model, goal, xt, f);
    const double dc = (x - s.center_m).norm();
    double expected = 0.5 * f.k_attractive * (x - xt).squaredNorm() + 0.5 * f.k_joint * (q - goal).squaredNorm();
    if (dc <= f.influence_m) {
      ++near;
      const double excess = 1.0 / dc - 1.0 / f.influence_m;
      expected += 0.5 * f.k_repulsive * excess * excess * (x - xt).squaredNorm();
    }
    EXPECT_NEAR(u.value(q), expected, 1e-9 * std::max(1.0, std::abs(expected))) << trial;
    // The gradient against central differences.
    Joints g;
    u.value_and_gradient(q, g);
    for (int j = 0; j < kDof; ++j) {
      const double h = 1e-6;
      Joints a = q, b = q;
      a[j] += h;
      b[j] -= h;
      const double fd = (u.value(a) - u.value(b)) / (2 * h);
      EXPECT_NEAR(g[j], fd, 1e-5 * std::max(1.0, std::abs(fd))) << trial << " joint " << j;
    }
  }
  EXPECT_GT(near, 40) << "the draw must put spheres inside d_o";
  EXPECT_LT(near, 190) << "and outside it";
}

TEST(Variant, EveryCombinationOfDistanceAndRepelledBodiesHasTheGradientOfItsValue) {
  // Central differences of value() against value_and_gradient(), for surface or centre distances
  // on every link or on the flange only, at seeded free configurations near a sphere.
  const ForwardKinematics fk(irb120());
  for (const bool surface : {true, false}) {
    for (const bool links : {true, false}) {
      FieldSettings f;
      f.surface_distances = surface;
      f.repel_links = links;
      std::mt19937_64 rng(surface * 2 + links);
      int checked = 0, repelled = 0;
      for (int trial = 0; trial < 400 && checked < 40; ++trial) {
        Joints q, goal;
        for (int j = 0; j < kDof; ++j) {
          q[j] = test::uniform(rng, -1.5, 1.5);
          goal[j] = test::uniform(rng, -1.5, 1.5);
        }
        FrameSet frames;
        fk.frames(q, frames);
        // Near a random frame origin from the elbow on (the forearm, wrist and flange).
        const Vec3 at = frames[static_cast<int>(test::uniform(rng, 3, kDof + 0.999))].origin_m;
        Vec3 dir(test::uniform(rng, -1, 1), test::uniform(rng, -1, 1), test::uniform(rng, -1, 1));
        const Sphere s{at + test::uniform(rng, 0.08, 0.2) * dir.normalized(), 0.03};
        const CollisionModel model(irb120(), {s});
        if (!(model.clearance_m(q) > 0.01)) continue;
        ++checked;
        const JointPotential u(model, goal, fk.flange_position(goal), f);
        Joints g;
        const double value = u.value_and_gradient(q, g);
        EXPECT_EQ(value, u.value(q));
        const double attraction =
            0.5 * f.k_attractive * (fk.flange_position(q) - fk.flange_position(goal)).squaredNorm() +
            0.5 * f.k_joint * (q - goal).squaredNorm();
        repelled += value > attraction * (1 + 1e-12);
        for (int j = 0; j < kDof; ++j) {
          const double h = 1e-6;
          Joints a = q, b = q;
          a[j] += h;
          b[j] -= h;
          const double fd = (u.value(a) - u.value(b)) / (2 * h);
          EXPECT_NEAR(g[j], fd, 1e-5 * std::max(1.0, std::abs(fd))) << surface << links << " trial " << trial;
        }
      }
      EXPECT_GE(checked, 30) << surface << links;
      EXPECT_GE(repelled, 5) << surface << links << ": the draw must put spheres in range";
    }
  }
}

TEST(Variant, TheUnnormalisedStepIsLambdaTimesTheGradientAndReachesTheTolerance) {
  const Problem p =
      test::make_problem(deg(30, 10, 10, 0, 30, 0), deg(-10, 20, 0, 10, 40, 10), {}, paper_settings("apf-joint"));
  const PlanResult r = plan(p);
  ASSERT_EQ(r.status, PlanStatus::kReached) << r.message;
  EXPECT_LE(test::target_error(p, r), p.settings.goal_tolerance_m);
  EXPECT_NE(r.path.back(), p.goal) << "no straight-line finish appends the goal configuration";
  ASSERT_GE(r.path.size(), 3u);
  const JointPotential u(*p.model, p.goal, p.goal_position_m, p.settings.field);
  Joints g;
  u.value_and_gradient(p.start, g);
  const Joints expected = p.start - deg_to_rad(p.settings.descent.step_deg) * g;
  EXPECT_LT((r.path[1] - expected).norm(), 1e-12);
  // Its length is not lambda: the step shrinks with the gradient.
  EXPECT_GT((r.path[1] - r.path[0]).norm(), 2 * (r.path[r.path.size() - 1] - r.path[r.path.size() - 2]).norm());
}

TEST(Variant, ThePaperClassicalApfStepsTheFlangeAlongTheForceThenSolvesIk) {
  // In free space the force points at the target: every waypoint's flange lies on the segment.
  PlannerSettings s = paper_settings("apf");
  s.goal_tolerance_m = 0.01;
  const Problem p = test::make_problem(deg(30, 10, 10, 0, 30, 0), deg(-10, 20, 0, 10, 40, 10), {}, s);
  const PlanResult r = plan(p);
  ASSERT_EQ(r.status, PlanStatus::kReached) << r.message;
  const ForwardKinematics fk(irb120());
  const Vec3 a = fk.flange_position(p.start), b = p.goal_position_m;
  const Vec3 u = (b - a).normalized();
  ASSERT_GT(r.path.size(), 10u);
  for (const Joints& q : r.path) {
    const Vec3 x = fk.flange_position(q);
    const Vec3 off = (x - a) - (x - a).dot(u) * u;
    EXPECT_LT(off.norm(), 1e-9);
  }
  // A fixed Cartesian step of 3.5 mm (lambda = 2 deg times 0.1 m per rad).
  const double step_m = (fk.flange_position(r.path[1]) - a).norm();
  EXPECT_NEAR(step_m, 0.1 * deg_to_rad(2.0), 1e-9);
}

TEST(Variant, TheTrapSceneTrapsClassicalApfAndTheHybridEscapesByAStarInBothVariants) {
  const Scenario sc = load_scenario(test::source_path("scenarios/paper-trap.yaml"));
  for (const char* variant : {kVariantRobust, kVariantPaper}) {
    Scenario s = sc;
    ASSERT_TRUE(apply_variant(s.planner, variant));
    s.planner.name = "apf";
    const Problem pa = resolve_problem(s);
    const PlanResult a = plan(pa);
    EXPECT_EQ(a.status, PlanStatus::kLocalMinimum) << variant << ": " << a.message;
    EXPECT_GE(a.local_minima, 1) << variant;
    EXPECT_GT(test::target_error(pa, a), 0.3) << variant << ": trapped far from the target, not oscillating at it";
    s.planner.name = "apf-astar";
    const Problem ph = resolve_problem(s);
    const PlanResult h = plan(ph);
    EXPECT_EQ(h.status, PlanStatus::kReached) << variant << ": " << h.message;
    EXPECT_GE(h.local_minima, 1) << variant;
    EXPECT_GE(h.astar_escapes, 1) << variant;
    EXPECT_LE(h.iterations, 500) << variant << ": within the paper's budget";
    EXPECT_LE(test::target_error(ph, h), ph.settings.goal_tolerance_m) << variant;
    EXPECT_TRUE(check_path(*ph.model, h.path).collision_free) << variant;
    EXPECT_EQ(test::dense_recheck(*ph.model, h.path), -1) << variant;
    // The A* escape ends the minimum and APF finishes: the path goes on after the escape.
    EXPECT_NE(h.message.find("by A* toward"), std::string::npos) << h.message;
  }
}

}  // namespace
}  // namespace apfstar
