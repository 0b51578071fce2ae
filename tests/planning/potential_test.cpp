// The potential fields (Eqs. 7-21): values and analytic gradients against central finite
// differences, on seeded random configurations with obstacles placed within the influence range.
#include "apfstar/planning/potential.hpp"

#include <gtest/gtest.h>

#include <random>

#include "apfstar/geometry/distance.hpp"
#include "apfstar/planning/apf.hpp"
#include "planning/planning_fixtures.hpp"

namespace apfstar {
namespace {

constexpr double kFdStep = 1e-6;

Joints finite_difference(const JointPotential& u, const Joints& q) {
  Joints g;
  for (int i = 0; i < kDof; ++i) {
    Joints a = q, b = q;
    a[i] += kFdStep;
    b[i] -= kFdStep;
    g[i] = (u.value(a) - u.value(b)) / (2 * kFdStep);
  }
  return g;
}

/// A random configuration with 1-4 spheres at surface distances in [lo, hi] from random points
/// of random link capsules (so their repulsion is active), none in contact.
struct NearScene {
  std::shared_ptr<CollisionModel> model;
  Joints q;
  Joints goal;
};

/// A random free configuration with 1-4 obstacles, each made by place(rng, capsule, point, dir, k)
/// near a random point of a random link capsule (k counts the obstacles).
template <class Place>
NearScene near_scene_with(std::mt19937_64& rng, double lo, const Place& place) {
  const Robot robot = irb120();
  const CollisionModel bare(robot, {});
  for (;;) {
    const Joints q = test::random_joints(robot, rng);
    const Joints goal = test::random_joints(robot, rng);
    if (!(bare.clearance_m(q) > lo)) continue;
    LinkGeometry g;
    bare.geometry(q, g);
    std::vector<Obstacle> cell;
    const int n = std::uniform_int_distribution<int>(1, 4)(rng);
    for (int k = 0; k < n; ++k) {
      const Capsule& c = g.capsules[std::uniform_int_distribution<int>(0, 2)(rng)];
      const Vec3 p = c.a_m + test::uniform(rng, 0.0, 1.0) * (c.b_m - c.a_m);
      Vec3 dir(test::uniform(rng, -1, 1), test::uniform(rng, -1, 1), test::uniform(rng, -1, 1));
      dir.normalize();
      cell.push_back(place(rng, c, p, dir, k));
    }
    auto model = std::make_shared<CollisionModel>(robot, cell);
    if (!(model->clearance_m(q) > lo * 0.5)) continue;
    return {model, q, goal};
  }
}

NearScene near_scene(std::mt19937_64& rng, double lo, double hi) {
  return near_scene_with(rng, lo, [&](std::mt19937_64& r, const Capsule& c, const Vec3& p, const Vec3& dir, int) {
    Obstacle o;
    const double radius = test::uniform(r, 0.03, 0.15);
    o.shape = Sphere{p + dir * (c.radius_m + radius + test::uniform(r, lo, hi)), radius};
    return o;
  });
}

TEST(JointPotential, GradientMatchesCentralFiniteDifferencesNearObstacles) {
  std::mt19937_64 rng(20240601);
  const int cases = test::scaled(400);
  int active = 0;
  for (int k = 0; k < cases; ++k) {
    const NearScene s = near_scene(rng, 0.01, 0.14);
    FieldSettings p;
    p.repel_self = k % 2 == 0;
    const Vec3 target = s.model->kinematics().flange_position(s.goal);
    const JointPotential u(*s.model, s.goal, target, p);
    Joints g;
    const double value = u.value_and_gradient(s.q, g);
    EXPECT_NEAR(value, u.value(s.q), 1e-12 * std::abs(value));
    const Joints fd = finite_difference(u, s.q);
    const double err = (fd - g).norm() / std::max(g.norm(), 1e-9);
    EXPECT_LT(err, 1e-6) << "case " << k << " q = " << s.q.transpose() << "\n analytic " << g.transpose()
                         << "\n numeric  " << fd.transpose();
    // Count the cases where the repulsion really contributes.
    const JointPotential attractive_only(*s.model, s.goal, target, [&] {
      FieldSettings a = p;
      a.k_repulsive = 0.0;
      return a;
    }());
    if (value > attractive_only.value(s.q) * (1 + 1e-9)) ++active;
  }
  EXPECT_GT(active, cases * 9 / 10);  // the scenes really exercise the repulsive gradient
}

/// Like near_scene, with a cuboid, a cylinder, a capsule or a half-space in place of each sphere
/// (the repulsion's gradient through the cell kernels' closest points and normals).
NearScene near_cell_scene(std::mt19937_64& rng, double lo, double hi) {
  return near_scene_with(rng, lo, [&](std::mt19937_64& r, const Capsule& c, const Vec3& p, const Vec3& dir, int k) {
    const double gap = c.radius_m + test::uniform(r, lo, hi);
    const double h = test::uniform(r, 0.03, 0.15);
    Obstacle o;
    switch (k % 4) {
      case 0:  // a box whose nearest face faces the link
        o.shape = Cuboid::from_quaternion(p + dir * (gap + h), Vec3(2 * h, 2 * h, 2 * h),
                                          Eigen::Quaterniond::FromTwoVectors(Vec3::UnitX(), dir));
        break;
      case 1: {  // a cylinder across dir
        const Vec3 across = dir.cross(Vec3::UnitZ()).normalized();
        const Vec3 centre = p + dir * (gap + h);
        o.shape = Cylinder{centre - 0.2 * across, centre + 0.2 * across, h};
        break;
      }
      case 2: {
        const Vec3 across = dir.cross(Vec3::UnitY()).normalized();
        const Vec3 centre = p + dir * (gap + h);
        o.shape = Capsule{centre - 0.1 * across, centre + 0.1 * across, h};
        break;
      }
      default:
        o.shape = HalfSpace{p + dir * gap, -dir};
        break;
    }
    return o;
  });
}

TEST(JointPotential, GradientMatchesCentralFiniteDifferencesNearCellShapes) {
  std::mt19937_64 rng(20261221);
  const int cases = test::scaled(400);
  int active = 0;
  for (int k = 0; k < cases; ++k) {
    const NearScene s = near_cell_scene(rng, 0.01, 0.14);
    FieldSettings p;
    const Vec3 target = s.model->kinematics().flange_position(s.goal);
    const JointPotential u(*s.model, s.goal, target, p);
    Joints g;
    const double value = u.value_and_gradient(s.q, g);
    const Joints fd = finite_difference(u, s.q);
    EXPECT_LT((fd - g).norm() / std::max(g.norm(), 1e-9), 1e-5)
        << "case " << k << "\n analytic " << g.transpose() << "\n numeric  " << fd.transpose();
    FieldSettings a = p;
    a.k_repulsive = 0.0;
    if (value > JointPotential(*s.model, s.goal, target, a).value(s.q) * (1 + 1e-9)) ++active;
  }
  EXPECT_GT(active, cases * 9 / 10);
}

TEST(JointPotential, GradientMatchesFiniteDifferencesForOtherSafeDistancePowers) {
  std::mt19937_64 rng(7);
  for (const double n : {0.0, 1.0, 3.0}) {
    for (int k = 0; k < test::scaled(50); ++k) {
      const NearScene s = near_scene(rng, 0.02, 0.14);
      FieldSettings p;
      p.safe_distance_power = n;
      const JointPotential u(*s.model, s.goal, s.model->kinematics().flange_position(s.goal), p);
      Joints g;
      u.value_and_gradient(s.q, g);
      const Joints fd = finite_difference(u, s.q);
      EXPECT_LT((fd - g).norm() / std::max(g.norm(), 1e-9), 1e-6) << "n = " << n << " case " << k;
    }
  }
}

TEST(JointPotential, IsTheAttractiveFieldOfEq18AwayFromObstacles) {
  // No sphere within d_o of any link: U = 1/2 k_a |X - X_t|^2 + 1/2 k_j |q - q_t|^2.
  const Robot robot = irb120();
  const CollisionModel model(robot, {{Vec3(5, 5, 5), 0.1}});
  const Joints goal = Joints::Zero();
  const Vec3 target = model.kinematics().flange_position(goal);
  FieldSettings p;
  p.repel_self = false;
  const JointPotential u(model, goal, target, p);
  Joints q;
  q << 0.3, -0.2, 0.1, 0.5, -0.4, 1.0;
  const Vec3 x = model.kinematics().flange_position(q);
  EXPECT_NEAR(u.value(q), 0.5 * 20 * (x - target).squaredNorm() + 0.5 * 20 * q.squaredNorm(), 1e-12);
  EXPECT_EQ(u.value(goal), 0.0);
  Joints g;
  u.value_and_gradient(goal, g);
  EXPECT_EQ(g.norm(), 0.0);
}

TEST(JointPotential, RepulsionIsMeasuredFromTheSurfacesAndVanishesBeyondTheInfluenceRange) {
  // A sphere at surface distance d from the forearm capsule: the pair term is
  // 1/2 k_r (1/d - 1/d_o)^2 |X - X_t|^2 for d <= d_o and nothing beyond.
  const Robot robot = irb120();
  const Joints q = Joints::Zero();
  const CollisionModel bare(robot, {});
  LinkGeometry g;
  bare.geometry(q, g);
  const Capsule& forearm = g.capsules[1];
  const Vec3 mid = 0.5 * (forearm.a_m + forearm.b_m);
  const Vec3 up(0, 0, 1);  // the forearm is horizontal at home: straight up is perpendicular
  Joints goal;
  goal << 0.5, 0.3, 0.2, 0.1, 0.2, 0.3;
  for (const double d : {0.05, 0.10, 0.149, 0.151, 0.3}) {
    const double r = 0.05;
    const Sphere s{mid + up * (forearm.radius_m + r + d), r};
    const CollisionModel model(robot, {s});
    ASSERT_NEAR(capsule_sphere_distance_m(g.capsules[1], s), d, 1e-12);
    const Vec3 target = model.kinematics().flange_position(goal);
    FieldSettings p;
    p.repel_self = false;
    const JointPotential with(model, goal, target, p);
    const JointPotential without(bare, goal, target, p);
    // Eq. (20) written out: every link capsule within d_o of the sphere adds its term.
    const double rho = (g.frames[kDof].origin_m - target).squaredNorm();
    double expected = 0.0;
    for (const int c : model.obstacle_capsules()) {
      const double dc = capsule_sphere_distance_m(g.capsules[c], s);
      if (dc <= 0.15) expected += 0.5 * 25 * std::pow(1 / dc - 1 / 0.15, 2) * rho;
    }
    EXPECT_NEAR(with.value(q) - without.value(q), expected, 1e-9 * std::max(1.0, expected)) << d;
    if (d > 0.15) {
      EXPECT_GE(capsule_sphere_distance_m(g.capsules[0], s), 0.0);  // not vacuous: the forearm's term is gone
    } else {
      EXPECT_GT(expected, 0.0);
    }
  }
}

TEST(JointPotential, SelfCollisionPairsRepelOnlyWhenEnabled) {
  // Fold the arm so the wrist comes near the upper arm: the self pair is within d_o.
  const Robot robot = irb120();
  const CollisionModel model(robot, {});
  // Search a fold of joints 3 and 5 that brings the wrist within d_o of the upper arm.
  Joints q = Joints::Zero();
  bool found = false;
  for (double q3 = -110; q3 <= 70 && !found; q3 += 2) {
    for (double q5 = -120; q5 <= 120 && !found; q5 += 2) {
      q[2] = deg_to_rad(q3);
      q[4] = deg_to_rad(q5);
      const ClosestPair c = model.closest(q);
      found = c.kind == ClosestPair::Kind::kSelf && c.distance_m > 0.02 && c.distance_m < 0.12;
    }
  }
  ASSERT_TRUE(found);
  const ClosestPair pair = model.closest(q);
  ASSERT_EQ(pair.kind, ClosestPair::Kind::kSelf);
  ASSERT_GT(pair.distance_m, 0.0);
  ASSERT_LT(pair.distance_m, 0.15);
  const Joints goal = Joints::Zero();
  const Vec3 target = model.kinematics().flange_position(goal);
  FieldSettings on, off;
  off.repel_self = false;
  const JointPotential u_on(model, goal, target, on), u_off(model, goal, target, off);
  EXPECT_GT(u_on.value(q), u_off.value(q));
  Joints g;
  u_on.value_and_gradient(q, g);
  const Joints fd = finite_difference(u_on, q);
  EXPECT_LT((fd - g).norm() / g.norm(), 1e-6);
}

TEST(CartesianPotential, ForceIsMinusTheGradientOfEqs7To9) {
  std::mt19937_64 rng(99);
  FieldSettings p;
  for (int k = 0; k < test::scaled(500); ++k) {
    const Vec3 x(test::uniform(rng, -0.6, 0.6), test::uniform(rng, -0.6, 0.6), test::uniform(rng, 0, 0.9));
    const Vec3 target(test::uniform(rng, -0.6, 0.6), test::uniform(rng, -0.6, 0.6), test::uniform(rng, 0, 0.9));
    std::vector<Sphere> spheres;
    for (int i = 0; i < 3; ++i) {
      Vec3 dir(test::uniform(rng, -1, 1), test::uniform(rng, -1, 1), test::uniform(rng, -1, 1));
      dir.normalize();
      const double r = test::uniform(rng, 0.05, 0.15);
      spheres.push_back({x + dir * (r + test::uniform(rng, 0.01, 0.2)), r});
    }
    const CartesianPotential u(sphere_obstacles(spheres), target, p);
    const Vec3 f = u.force(x);
    Vec3 fd;
    for (int i = 0; i < 3; ++i) {
      Vec3 a = x, b = x;
      a[i] += kFdStep;
      b[i] -= kFdStep;
      fd[i] = -(u.value(a) - u.value(b)) / (2 * kFdStep);
    }
    EXPECT_LT((fd - f).norm() / std::max(f.norm(), 1e-9), 1e-6) << "case " << k;
  }
}

TEST(CartesianPotential, JacobianTransposeForceIsMinusTheJointGradientOfTheCartesianPotential) {
  // tau = J^T F equals -d/dq U(X(q)): the classical step descends the Cartesian potential.
  std::mt19937_64 rng(5);
  const Robot robot = irb120();
  const ForwardKinematics fk(robot);
  FieldSettings p;
  for (int k = 0; k < test::scaled(300); ++k) {
    const Joints q = test::random_joints(robot, rng);
    const Vec3 x = fk.flange_position(q);
    Vec3 dir(test::uniform(rng, -1, 1), test::uniform(rng, -1, 1), test::uniform(rng, -1, 1));
    dir.normalize();
    const std::vector<Sphere> spheres = {{x + dir * (0.1 + test::uniform(rng, 0.01, 0.14)), 0.1}};
    const CartesianPotential u(sphere_obstacles(spheres), fk.flange_position(test::random_joints(robot, rng)), p);
    const Joints tau = classical_joint_force(fk, u, q);
    Joints fd;
    for (int i = 0; i < kDof; ++i) {
      Joints a = q, b = q;
      a[i] += kFdStep;
      b[i] -= kFdStep;
      fd[i] = -(u.value(fk.flange_position(a)) - u.value(fk.flange_position(b))) / (2 * kFdStep);
    }
    EXPECT_LT((fd - tau).norm() / std::max(tau.norm(), 1e-9), 1e-6) << "case " << k;
  }
}

TEST(CartesianPotential, RepulsionUsesTheSurfaceDistance) {
  FieldSettings p;
  const Sphere s{Vec3(0, 0, 0), 0.1};
  const Vec3 target(10, 0, 0);
  const CartesianPotential u(sphere_obstacles({s}), target, p);
  const CartesianPotential attract({}, target, p);
  for (const double d : {0.02, 0.1, 0.15, 0.2}) {
    const Vec3 x(0.1 + d, 0, 0);
    const double rep = u.value(x) - attract.value(x);
    const double expected = d <= 0.15 ? 0.5 * 25 * std::pow(1 / d - 1 / 0.15, 2) : 0.0;
    EXPECT_NEAR(rep, expected, 1e-9 * std::max(1.0, expected)) << d;
  }
}

}  // namespace
}  // namespace apfstar
