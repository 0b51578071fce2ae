// The collision model with the exact cell shapes (cuboids, cylinders, capsules, half-spaces,
// spheres) on thousands of seeded random cells around the IRB120:
// - its clearance is the minimum over every pair enumerated by brute force (the kernels are
//   tested alone in geometry/cell_distance*_test; this tests the pair loop: its indexing, its
//   bounding-sphere rejection and the per-shape lists);
// - its verdict is FCL's (fcl::collide on the same placed capsules and shapes);
// - the certified motion check never calls free a segment on which dense sampling, judged by
//   FCL, finds a link inside an obstacle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/collision/motion_check.hpp"
#include "apfstar/robot/robot.hpp"
#include "fcl_shapes.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using fcl_shapes::fcl_collide;
using fcl_shapes::fcl_object;
using test::scaled;

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vec3 point_in(std::mt19937_64& rng, double half_xy, double z_lo, double z_hi) {
  return {uniform(rng, -half_xy, half_xy), uniform(rng, -half_xy, half_xy), uniform(rng, z_lo, z_hi)};
}

/// A cell of 4 to 8 shapes of every kind within the arm's reach, and sometimes a floor or a
/// slanted wall. Sizes from 2 cm (a fence) to 30 cm (a table).
std::vector<Obstacle> random_cell(std::mt19937_64& rng) {
  std::vector<Obstacle> cell;
  const int n = std::uniform_int_distribution<int>(4, 8)(rng);
  for (int i = 0; i < n; ++i) {
    const Vec3 at = point_in(rng, 0.7, -0.2, 0.9);
    switch (i % 4) {
      case 0: {
        const Vec3 size(uniform(rng, 0.02, 0.3), uniform(rng, 0.02, 0.3), uniform(rng, 0.02, 0.3));
        const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
        cell.push_back({Cuboid::from_quaternion(at, size, q), "box"});
        break;
      }
      case 1:
        cell.push_back({Cylinder{at, at + 0.3 * point_in(rng, 1.0, -1.0, 1.0), uniform(rng, 0.01, 0.1)}, "post"});
        break;
      case 2:
        cell.push_back({Capsule{at, at + 0.3 * point_in(rng, 1.0, -1.0, 1.0), uniform(rng, 0.01, 0.08)}, "bar"});
        break;
      default:
        cell.push_back({Sphere{at, uniform(rng, 0.02, 0.12)}, "ball"});
        break;
    }
  }
  if (rng() % 3 == 0) cell.push_back({HalfSpace{Vec3(0, 0, uniform(rng, -0.2, 0.1)), Vec3::UnitZ()}, "floor"});
  if (rng() % 4 == 0) {
    const Vec3 normal = point_in(rng, 1.0, -0.3, 0.3).normalized();
    cell.push_back({HalfSpace{-uniform(rng, 0.4, 0.8) * normal, normal}, "wall"});
  }
  return cell;
}

/// The smallest distance over every link-obstacle and self pair, enumerated without the model's
/// pair loop.
double brute_clearance(const CollisionModel& model, const LinkGeometry& g) {
  double best = std::numeric_limits<double>::infinity();
  for (const int i : model.obstacle_capsules()) {
    for (const Obstacle& o : model.obstacles()) {
      best = std::min(best, capsule_obstacle_distance(g.capsules[i], o.shape).distance_m);
    }
  }
  for (const auto& p : model.self_pairs()) {
    best = std::min(best, capsule_capsule_distance_m(g.capsules[p[0]], g.capsules[p[1]]));
  }
  return best;
}

/// FCL: does any obstacle-checked capsule intersect any obstacle?
bool fcl_obstacle_contact(const CollisionModel& model, const LinkGeometry& g,
                          const std::vector<fcl_shapes::FclObject>& obstacles) {
  for (const int i : model.obstacle_capsules()) {
    const fcl_shapes::FclObject link = fcl_object(g.capsules[i]);
    for (const auto& o : obstacles) {
      if (fcl_collide(link, o)) return true;
    }
  }
  return false;
}

/// The smallest link-obstacle distance alone (what FCL's verdict speaks of).
double obstacle_clearance(const CollisionModel& model, const LinkGeometry& g) {
  double best = std::numeric_limits<double>::infinity();
  for (const int i : model.obstacle_capsules()) {
    for (int o = 0; o < static_cast<int>(model.obstacles().size()); ++o) {
      best = std::min(best, model.obstacle_distance(g.capsules[i], o).distance_m);
    }
  }
  return best;
}

TEST(CellModel, ClearanceIsTheBruteForceMinimumAndFclAgreesOnTheVerdict) {
  std::mt19937_64 rng(20261221);
  const Robot robot = irb120();
  const int cells = scaled(1000);
  int free = 0, colliding = 0, verdicts = 0;
  for (int c = 0; c < cells; ++c) {
    const CollisionModel model(robot, random_cell(rng), ToolCapsule{0.1, 0.02, 0.0});
    std::vector<fcl_shapes::FclObject> fcl_cell;
    for (const Obstacle& o : model.obstacles()) fcl_cell.push_back(fcl_object(o.shape));
    for (int k = 0; k < 5; ++k) {
      const Joints q = test::random_joints(robot, rng);
      LinkGeometry g;
      model.geometry(q, g);
      const double ours = model.clearance_m(q);
      ASSERT_NEAR(ours, brute_clearance(model, g), 1e-12) << "cell " << c << " q " << q.transpose();
      const ClosestPair pair = model.closest(q);
      ASSERT_NEAR(pair.distance_m, ours, 1e-12);
      (ours > 0.0 ? free : colliding)++;
      const double obstacles_only = obstacle_clearance(model, g);
      if (std::abs(obstacles_only) > 1e-9) {
        ++verdicts;
        ASSERT_EQ(fcl_obstacle_contact(model, g, fcl_cell), obstacles_only < 0.0)
            << "cell " << c << " q " << q.transpose() << " ours " << obstacles_only;
      }
    }
  }
  // Both outcomes occur often: the test judges real cases of each.
  EXPECT_GT(free, cells / 2);
  EXPECT_GT(colliding, cells / 2);
  EXPECT_GT(verdicts, 4 * cells);
}

TEST(CellModel, TheCertifiedCheckNeverCallsFreeASegmentThatDenseSamplingFindsInCollision) {
  std::mt19937_64 rng(7);
  const Robot robot = irb120();
  const int cells = scaled(2000);
  int certified = 0, refused = 0;
  for (int c = 0; c < cells; ++c) {
    const CollisionModel model(robot, random_cell(rng));
    // A free start, and an end up to 40 degrees away per joint.
    Joints a = test::random_joints(robot, rng);
    for (int tries = 0; tries < 50 && !(model.clearance_m(a) > 0.0); ++tries) a = test::random_joints(robot, rng);
    if (!(model.clearance_m(a) > 0.0)) continue;
    Joints b = a;
    for (int j = 0; j < kDof; ++j) b[j] += deg_to_rad(uniform(rng, -40.0, 40.0));
    b = b.cwiseMax(robot.lower_limits()).cwiseMin(robot.upper_limits());
    const SegmentCheck check = check_segment(model, a, b);
    if (!check.collision_free) {
      ++refused;
      continue;
    }
    ++certified;
    std::vector<fcl_shapes::FclObject> fcl_cell;
    for (const Obstacle& o : model.obstacles()) fcl_cell.push_back(fcl_object(o.shape));
    constexpr int kSamples = 200;
    for (int s = 0; s <= kSamples; ++s) {
      LinkGeometry g;
      model.geometry(a + (b - a) * (double(s) / kSamples), g);
      ASSERT_FALSE(fcl_obstacle_contact(model, g, fcl_cell)) << "cell " << c << " sample " << s;
    }
  }
  EXPECT_GT(certified, cells / 5);
  EXPECT_GT(refused, cells / 20);
}

TEST(CellModel, MessagesNameTheObstacle) {
  const CollisionModel model(
      irb120(), std::vector<Obstacle>{{Sphere{Vec3(2, 0, 0), 0.1}, ""},
                                      {Cuboid::from_quaternion(Vec3(0.374, 0, 0.63), Vec3(0.2, 0.2, 0.2)), "fixture"}});
  const ClosestPair p = model.closest(Joints::Zero());
  ASSERT_EQ(p.kind, ClosestPair::Kind::kObstacle);
  EXPECT_EQ(p.other, 1);
  EXPECT_LT(p.distance_m, 0.0);
  EXPECT_NE(model.describe(p).find("obstacle 2 ('fixture')"), std::string::npos) << model.describe(p);
}

}  // namespace
}  // namespace apfstar
