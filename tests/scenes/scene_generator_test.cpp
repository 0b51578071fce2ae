// The scene generator: every kind's scenes satisfy the kind's definition
// (scene_generator.hpp), their files read back to exactly the same scene through the scenario
// parser and resolve_problem, and the output depends on (seed, kind, index) alone.
#include "apfstar/scenes/scene_generator.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/geometry/distance.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/kinematics/inverse.hpp"
#include "apfstar/planning/problem.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

const SceneRules kRules;

int scenes_per_kind() { return test::scaled(25); }

/// Every obstacle of a generated scene: the spheres, then the cell's shapes (the file's order).
std::vector<Obstacle> all_obstacles(const GeneratedScene& s) {
  std::vector<Obstacle> out = sphere_obstacles(s.obstacles);
  out.insert(out.end(), s.cell.begin(), s.cell.end());
  return out;
}

TEST(SceneKinds, NamesRoundTrip) {
  ASSERT_EQ(all_scene_kinds().size(), 6u);
  for (const SceneKind k : all_scene_kinds()) EXPECT_EQ(parse_scene_kind(to_string(k)), k);
  EXPECT_EQ(parse_scene_kind("near_goal"), std::nullopt);
  EXPECT_EQ(parse_scene_kind("all"), std::nullopt);
}

class EveryKind : public ::testing::TestWithParam<SceneKind> {};

TEST_P(EveryKind, StartAndGoalAreValidReachableAndApart) {
  const Robot robot = irb120();
  const CollisionModel bare(robot, {});
  for (int i = 0; i < scenes_per_kind(); ++i) {
    const GeneratedScene s = generate_scene(GetParam(), 11, i);
    SCOPED_TRACE(s.name);
    const CollisionModel model(robot, all_obstacles(s));
    EXPECT_TRUE(robot.within_limits(s.start));
    EXPECT_TRUE(robot.within_limits(s.goal));
    EXPECT_GE(model.clearance_m(s.start), kRules.endpoint_clearance_m);
    const double goal_floor =
        GetParam() == SceneKind::kNearGoal ? kRules.near_goal_clearance_m : kRules.endpoint_clearance_m;
    EXPECT_GE(model.clearance_m(s.goal), goal_floor);
    const Vec3 ps = bare.kinematics().flange_position(s.start);
    const Vec3 pg = bare.kinematics().flange_position(s.goal);
    EXPECT_GE((ps - pg).norm(), kRules.min_flange_travel_m);
    EXPECT_FALSE(solve_position(robot, pg, s.start).empty()) << "the goal position is reachable by IK";
    const Capsule column{robot.base_column.start_m, robot.base_column.end_m, robot.base_column.radius_m};
    for (const Sphere& o : s.obstacles) {
      EXPECT_GE(capsule_sphere_distance_m(column, o), kRules.base_gap_m);
      EXPECT_GT(o.radius_m, 0.0);
      EXPECT_GE(o.center_m.z(), 0.0);
    }
  }
}

TEST_P(EveryKind, FilesReadBackToTheSameProblem) {
  for (int i = 0; i < std::min(scenes_per_kind(), 8); ++i) {
    const GeneratedScene s = generate_scene(GetParam(), 5, i);
    SCOPED_TRACE(s.name);
    for (const bool json : {false, true}) {
      const std::string text = json ? scene_json(s) : scene_yaml(s);
      const Scenario sc = parse_scenario_text(text, s.name + (json ? ".json" : ".yaml"));
      EXPECT_EQ(sc.kind, to_string(GetParam()));
      ASSERT_EQ(sc.obstacles.size(), s.obstacles.size() + s.cell.size());
      for (std::size_t k = 0; k < s.obstacles.size(); ++k) {
        EXPECT_EQ(std::get<Sphere>(sc.obstacles[k].shape).center_m, s.obstacles[k].center_m);
        EXPECT_EQ(std::get<Sphere>(sc.obstacles[k].shape).radius_m, s.obstacles[k].radius_m);
      }
      for (std::size_t k = 0; k < s.cell.size(); ++k) {
        const Obstacle& read = sc.obstacles[s.obstacles.size() + k];
        EXPECT_EQ(read.name, s.cell[k].name);
        EXPECT_STREQ(shape_kind(read.shape), shape_kind(s.cell[k].shape));
      }
      if (!s.cell.empty()) {
        // The shapes read back are the generated ones (a cuboid's turn goes through a quaternion:
        // equal to rounding), judged by the clearance of seeded configurations.
        const CollisionModel generated(irb120(), all_obstacles(s)), read(irb120(), sc.obstacles);
        std::mt19937_64 rng(static_cast<std::uint64_t>(i));
        for (int c = 0; c < 200; ++c) {
          const Joints q = test::random_joints(irb120(), rng);
          ASSERT_NEAR(generated.clearance_m(q), read.clearance_m(q), 1e-12);
        }
      }
      const Problem p = resolve_problem(sc);
      EXPECT_EQ(p.start, s.start);
      EXPECT_EQ(p.goal, s.goal);
    }
  }
}

TEST_P(EveryKind, IsDeterministicPerSeedKindAndIndex) {
  const GeneratedScene a = generate_scene(GetParam(), 7, 3);
  const GeneratedScene b = generate_scene(GetParam(), 7, 3);
  EXPECT_EQ(scene_yaml(a), scene_yaml(b));
  EXPECT_NE(scene_yaml(a), scene_yaml(generate_scene(GetParam(), 8, 3)));
  EXPECT_NE(scene_yaml(a), scene_yaml(generate_scene(GetParam(), 7, 4)));
  // The same scene whether generated alone or within a whole set.
  const auto set = generate_scenes(all_scene_kinds(), 5, 7);
  bool found = false;
  for (const GeneratedScene& s : set) {
    if (s.kind == GetParam() && s.index == 3) {
      EXPECT_EQ(scene_yaml(s), scene_yaml(a));
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

INSTANTIATE_TEST_SUITE_P(Scenes, EveryKind, ::testing::ValuesIn(all_scene_kinds()),
                         [](const ::testing::TestParamInfo<SceneKind>& param) {
                           std::string n = to_string(param.param);
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

TEST(SceneDefinitions, OpenKeepsTheStraightMotionClear) {
  MotionCheckSettings margin;
  margin.margin_m = kRules.open_path_clearance_m;
  for (int i = 0; i < scenes_per_kind(); ++i) {
    const GeneratedScene s = generate_scene(SceneKind::kOpen, 21, i);
    const CollisionModel model(irb120(), s.obstacles);
    EXPECT_GE(s.obstacles.size(), 1u);
    EXPECT_LE(s.obstacles.size(), 3u);
    EXPECT_TRUE(check_segment(model, s.start, s.goal, margin).collision_free) << s.name;
  }
}

TEST(SceneDefinitions, TrapBlocksTheStraightMotion) {
  for (int i = 0; i < scenes_per_kind(); ++i) {
    const GeneratedScene s = generate_scene(SceneKind::kTrap, 21, i);
    const CollisionModel model(irb120(), s.obstacles);
    EXPECT_GE(s.obstacles.size(), 1u);
    EXPECT_LE(s.obstacles.size(), 2u);
    EXPECT_FALSE(check_segment(model, s.start, s.goal).collision_free) << s.name;
  }
}

TEST(SceneDefinitions, NearGoalHasAnObstacleWithinTheRepulsionRangeOfTheTarget) {
  const CollisionModel bare(irb120(), {});
  for (int i = 0; i < scenes_per_kind(); ++i) {
    const GeneratedScene s = generate_scene(SceneKind::kNearGoal, 21, i);
    const Vec3 target = bare.kinematics().flange_position(s.goal);
    double nearest = std::numeric_limits<double>::infinity();
    for (const Sphere& o : s.obstacles) nearest = std::min(nearest, (o.center_m - target).norm() - o.radius_m);
    EXPECT_GE(nearest, kRules.near_goal_min_m - 1e-12) << s.name;
    EXPECT_LE(nearest, kRules.near_goal_max_m + 1e-12) << s.name;
    EXPECT_LT(nearest, kRules.influence_m) << s.name;
  }
}

TEST(SceneDefinitions, NarrowHasAPassageOnTheWristsWay) {
  const CollisionModel bare(irb120(), {});
  for (int i = 0; i < scenes_per_kind(); ++i) {
    const GeneratedScene s = generate_scene(SceneKind::kNarrow, 21, i);
    SCOPED_TRACE(s.name);
    ASSERT_EQ(s.obstacles.size(), 2u);
    const Sphere& a = s.obstacles[0];
    const Sphere& b = s.obstacles[1];
    const Vec3 axis = (b.center_m - a.center_m).normalized();
    const double gap = (b.center_m - a.center_m).norm() - a.radius_m - b.radius_m;
    EXPECT_GE(gap, kRules.narrow_gap_min_m - 1e-12);
    EXPECT_LE(gap, kRules.narrow_gap_max_m + 1e-12);
    const Vec3 passage = a.center_m + axis * (a.radius_m + 0.5 * gap);
    // The wrist's midpoint passes through the passage's centre (sampled finely: within 1 cm).
    double closest = std::numeric_limits<double>::infinity();
    LinkGeometry g;
    for (int k = 0; k <= 2000; ++k) {
      bare.geometry(Joints(s.start + (k / 2000.0) * (s.goal - s.start)), g);
      closest = std::min(closest, (0.5 * (g.capsules[2].a_m + g.capsules[2].b_m) - passage).norm());
    }
    EXPECT_LT(closest, 0.01);
  }
}

TEST(SceneDefinitions, ClutterHasFiveToEightSpheres) {
  std::set<std::size_t> counts;
  for (int i = 0; i < scenes_per_kind(); ++i) {
    const GeneratedScene s = generate_scene(SceneKind::kClutter, 21, i);
    EXPECT_GE(s.obstacles.size(), static_cast<std::size_t>(kRules.clutter_min)) << s.name;
    EXPECT_LE(s.obstacles.size(), static_cast<std::size_t>(kRules.clutter_max)) << s.name;
    counts.insert(s.obstacles.size());
  }
  if (scenes_per_kind() >= 20) {
    EXPECT_GE(counts.size(), 3u) << "the count varies";
  }
}

TEST(SceneDefinitions, CellIsARobotCellThatItsThreeSegmentPathSolves) {
  const Robot robot = irb120();
  int parts = 0, two_fences = 0;
  for (int i = 0; i < scenes_per_kind(); ++i) {
    const GeneratedScene g = generate_scene(SceneKind::kCell, 13, i);
    SCOPED_TRACE(g.name);
    EXPECT_TRUE(g.obstacles.empty());
    std::map<std::string, int> kinds;
    for (const Obstacle& o : g.cell) kinds[shape_kind(o.shape)] += 1;
    EXPECT_EQ(kinds["plane"], 1);           // the floor
    EXPECT_GE(kinds["cuboid"], 1 + 1 + 1);  // the table top, a fixture, a fence
    EXPECT_LE(kinds["cuboid"], 1 + 3 + 2);
    EXPECT_EQ(kinds["cylinder"], 1);
    EXPECT_LE(kinds["mesh"], 1);
    parts += kinds["mesh"];
    for (const Obstacle& o : g.cell) two_fences += o.name == "fence side";
    // Through the file, as a planner gets it: the path up, around at home and down is free.
    const Scenario sc = parse_scenario_text(scene_yaml(g), g.name + ".yaml");
    const CollisionModel model(robot, sc.obstacles);
    Joints up_start = Joints::Zero(), up_goal = Joints::Zero();
    up_start[0] = g.start[0];
    up_goal[0] = g.goal[0];
    const Joints path[4] = {g.start, up_start, up_goal, g.goal};
    EXPECT_FALSE(check_segment(model, g.start, g.goal).collision_free) << "the straight motion is blocked";
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(check_segment(model, path[k], path[k + 1]).collision_free) << "segment " << k;
      // Dense sampling agrees (an independent look at the same segment).
      for (int j = 0; j <= 500; ++j) {
        const Joints q = path[k] + (j / 500.0) * (path[k + 1] - path[k]);
        ASSERT_GT(model.clearance_m(q), 0.0) << "segment " << k << " sample " << j;
      }
    }
  }
  if (scenes_per_kind() >= 20) {
    EXPECT_GT(parts, 0) << "some cells hold a mesh part";
    EXPECT_LT(parts, scenes_per_kind());
    EXPECT_GT(two_fences, 0);
  }
}

TEST(SceneSets, NamesAreUniqueAndPaddedToOneWidth) {
  const auto set = generate_scenes({SceneKind::kOpen, SceneKind::kTrap}, 3, 1);
  ASSERT_EQ(set.size(), 6u);
  EXPECT_EQ(set[0].name, "open-000");
  EXPECT_EQ(set[5].name, "trap-002");
  std::set<std::string> names;
  for (const auto& s : set) names.insert(s.name);
  EXPECT_EQ(names.size(), set.size());
}

}  // namespace
}  // namespace apfstar
