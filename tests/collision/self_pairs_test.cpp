// The self-collision pair list (collision/self_pairs.hpp): complete by geometry, its omissions
// shown by sweeping the joint limits, and judged by an independent dense-point test.
#include "apfstar/collision/self_pairs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <utility>

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/io/robot_file.hpp"
#include "apfstar/io/urdf_file.hpp"
#include "robot/urdf_fixtures.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using NamePair = std::pair<std::string, std::string>;

/// The model's self pairs by name, each pair in alphabetical order.
std::set<NamePair> pair_names(const CollisionModel& model) {
  std::set<NamePair> out;
  for (const auto& p : model.self_pairs()) {
    std::string a = model.capsules()[p[0]].link.name, b = model.capsules()[p[1]].link.name;
    if (b < a) std::swap(a, b);
    out.insert({a, b});
  }
  return out;
}

std::vector<RobotBody> bodies_of(const CollisionModel& model) {
  std::vector<RobotBody> out;
  for (const ModelCapsule& c : model.capsules()) out.push_back({c.link, c.moving});
  return out;
}

Capsule placed(const FrameSet& f, const LinkCapsule& c) {
  return {f[c.frame].apply(c.start_m), f[c.frame].apply(c.end_m), c.radius_m};
}

/// Independent of the closed form: the smallest distance between points spaced at most `step_m`
/// along the two axes, less the radii. It overestimates the true distance by at most step_m.
double dense_distance_m(const Capsule& a, const Capsule& b, double step_m) {
  const auto count = [&](const Capsule& c) { return 1 + static_cast<int>(std::ceil((c.b_m - c.a_m).norm() / step_m)); };
  const int na = count(a), nb = count(b);
  double best2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= na; ++i) {
    const Vec3 p = a.a_m + (double(i) / na) * (a.b_m - a.a_m);
    for (int k = 0; k <= nb; ++k) {
      best2 = std::min(best2, (p - (b.a_m + (double(k) / nb) * (b.b_m - b.a_m))).squaredNorm());
    }
  }
  return std::sqrt(best2) - a.radius_m - b.radius_m;
}

// The IRB120's bodies, by hand from Table 1 and the capsules (robot.cpp):
//  - joined: base column and upper arm share the shoulder (the upper arm starts on the column's
//    top end), upper arm and forearm the elbow, forearm and wrist the wrist centre;
//  - everything else can part and can meet: upper arm and wrist (the paper's one pair), the base
//    column against the forearm and the wrist (a goal inside the column, or the arm folded down).
TEST(SelfPairs, Irb120ChecksEveryPairOfBodiesThatCanMeet) {
  const CollisionModel model(irb120(), {});
  const std::set<NamePair> expected{{"upper_arm", "wrist"}, {"base", "forearm"}, {"base", "wrist"}};
  EXPECT_EQ(pair_names(model), expected);
}

// A tool of radius 0.02 m on the flange: the forearm's capsule ends 0.055 m around the wrist
// centre, 0.072 m from the flange, so forearm and tool overlap by at least 0.003 m in every
// configuration (joined); the tool is rigid with the wrist; it can meet the base and the upper arm.
// A slimmer tool (0.01 m) parts from the forearm when the wrist is straight, so that pair is
// checked.
TEST(SelfPairs, Irb120ToolIsCheckedAgainstTheBaseAndTheUpperArm) {
  const CollisionModel thick(irb120(), {}, ToolCapsule{0.1, 0.02, 0.0});
  std::set<NamePair> expected{
      {"upper_arm", "wrist"}, {"base", "forearm"}, {"base", "wrist"}, {"tool", "upper_arm"}, {"base", "tool"}};
  EXPECT_EQ(pair_names(thick), expected);
  const CollisionModel slim(irb120(), {}, ToolCapsule{0.1, 0.01, 0.0});
  expected.insert({"forearm", "tool"});
  EXPECT_EQ(pair_names(slim), expected);
}

TEST(SelfPairs, ShippedRobotFileAndUrdfGenerateTheBuiltInList) {
  const ToolCapsule tool{0.12, 0.015, 0.0};
  const CollisionModel built_in(irb120(), {}, tool);
  const CollisionModel file(load_robot_file(test::source_path("robots/irb120.yaml")), {}, tool);
  const CollisionModel urdf(load_robot_file(test::irb120_urdf_path()), {}, tool);
  EXPECT_EQ(pair_names(file), pair_names(built_in));
  EXPECT_EQ(pair_names(urdf), pair_names(built_in));
}

// Why the pairs left out may be left out, shown over the joint limits: a joined pair is in
// contact in every configuration (checking it would refuse them all), a rigid pair's distance
// never changes.
TEST(SelfPairs, OmittedPairsAreJoinedOrRigidOverTheWholeJointRange) {
  for (const Robot& robot : {irb120(), load_robot_file(test::irb120_urdf_path()),
                             parse_urdf_text(test::general_chain_urdf(test::general_chain()), "general.urdf")}) {
    const CollisionModel model(robot, {}, ToolCapsule{0.1, 0.02, 0.0});
    const std::vector<BodyPair> pairs = classify_body_pairs(robot, model.kinematics(), bodies_of(model));
    const FrameSet home = model.kinematics().frames(Joints::Zero());
    int joined = 0;
    std::mt19937_64 rng(17);
    for (int n = 0; n < test::scaled(100000); ++n) {
      const Joints q = test::random_joints(robot, rng);
      const FrameSet f = model.kinematics().frames(q);
      for (const BodyPair& p : pairs) {
        const LinkCapsule& a = model.capsules()[p.first].link;
        const LinkCapsule& b = model.capsules()[p.second].link;
        const double d = capsule_capsule_distance_m(placed(f, a), placed(f, b));
        if (p.kind == BodyPairKind::kJoined) {
          ASSERT_LE(d, 0.0) << robot.name << ": " << a.name << " and " << b.name << " part at sample " << n;
        } else if (p.kind == BodyPairKind::kRigid) {
          ASSERT_NEAR(d, capsule_capsule_distance_m(placed(home, a), placed(home, b)), 1e-9)
              << a.name << " and " << b.name;
        }
      }
      if (n == 0) {
        for (const BodyPair& p : pairs) joined += p.kind == BodyPairKind::kJoined ? 1 : 0;
      }
    }
    EXPECT_GE(joined, 3) << robot.name;  // at least the joints between consecutive bodies
  }
}

// The sweep: 100,000 random configurations; wherever our check calls the robot free, no
// two bodies the check visits are closer than the dense-point test's resolution allows, and no
// body lies inside another that is not joined to it.
TEST(SelfPairs, NoConfigurationCalledFreeWhileABodyIsInsideAnother) {
  const Robot robot = irb120();
  const CollisionModel model(robot, {}, ToolCapsule{0.1, 0.01, 0.0});
  const std::vector<BodyPair> pairs = classify_body_pairs(robot, model.kinematics(), bodies_of(model));
  constexpr double kStep = 0.002;
  std::mt19937_64 rng(23);
  int free = 0, colliding = 0;
  for (int n = 0; n < test::scaled(100000); ++n) {
    const Joints q = test::random_joints(robot, rng);
    const FrameSet f = model.kinematics().frames(q);
    double dense = std::numeric_limits<double>::infinity();
    for (const BodyPair& p : pairs) {
      if (p.kind != BodyPairKind::kChecked) continue;
      dense = std::min(dense, dense_distance_m(placed(f, model.capsules()[p.first].link),
                                               placed(f, model.capsules()[p.second].link), kStep));
    }
    const bool called_free = model.clearance_m(q) > 0.0;
    if (called_free) {
      ASSERT_GT(dense, -1e-12) << "sample " << n;
      ++free;
    } else {
      ASSERT_LT(dense, kStep) << "sample " << n;  // and the dense test agrees it touches
      ++colliding;
    }
  }
  // Both outcomes well represented, or the sweep proves little.
  EXPECT_GT(free, test::scaled(100000) / 10);
  EXPECT_GT(colliding, test::scaled(100000) / 100);
}

TEST(SelfPairs, GoalInsideTheBaseColumnCollidesWithTheBase) {
  const CollisionModel model(irb120(), {});
  // Arm folded down (shoulder forward, elbow bent back, wrist bent): the wrist reaches into the
  // column, which the old single-pair model called free.
  std::mt19937_64 rng(3);
  int base_hits = 0;
  for (int n = 0; n < test::scaled(20000); ++n) {
    const ClosestPair p = model.closest(test::random_joints(irb120(), rng));
    if (p.distance_m > 0 || p.kind != ClosestPair::Kind::kSelf) continue;
    const std::string a = model.capsules()[p.capsule].link.name, b = model.capsules()[p.other].link.name;
    base_hits += a == "base" || b == "base" ? 1 : 0;
  }
  EXPECT_GT(base_hits, 0);
}

TEST(SelfPairs, AGivenListIsKeptAsGiven) {
  Robot r = irb120();
  r.self_pairs_given = true;
  r.self_collision_pairs = {{0, 2}};
  const CollisionModel model(r, {});
  EXPECT_EQ(pair_names(model), (std::set<NamePair>{{"upper_arm", "wrist"}}));
}

}  // namespace
}  // namespace apfstar
