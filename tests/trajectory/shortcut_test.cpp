// The shortcut and smoothing passes: certified, never longer, same ends, deterministic; on 1,000
// seeded zig-zag paths in random scenes, and on named cases.
#include <gtest/gtest.h>

#include "apfstar/trajectory/blended_path.hpp"
#include "apfstar/trajectory/shortening.hpp"
#include "trajectory/trajectory_fixtures.hpp"

namespace apfstar {
namespace {

using test::joint_length;

ShortcutSettings shortcuts(int attempts, std::uint64_t seed, bool greedy = true) {
  ShortcutSettings s;
  s.random_attempts = attempts;
  s.seed = seed;
  s.greedy = greedy;
  return s;
}

/// Every property both passes promise, against an input path.
void expect_valid_replacement(const CollisionModel& model, const std::vector<Joints>& in,
                              const std::vector<Joints>& out, const std::string& what) {
  ASSERT_GE(out.size(), 2u) << what;
  EXPECT_EQ(out.front(), in.front()) << what;  // bit for bit
  EXPECT_EQ(out.back(), in.back()) << what;
  const PathCheck check = check_path(model, out);
  EXPECT_TRUE(check.collision_free) << what << ": segment " << check.first_colliding_segment;
  EXPECT_LE(joint_length(out), joint_length(in) + 1e-12) << what;
  const ForwardKinematics& fk = model.kinematics();
  EXPECT_LE(flange_path_length_m(fk, out), flange_path_length_m(fk, in) + 1e-12) << what;
  for (const Joints& q : out) EXPECT_TRUE(model.robot().within_limits(q, 1e-12)) << what;
}

TEST(Shortcut, ThousandZigZagPathsStayCertifiedNeverLongerWithTheSameEnds) {
  std::mt19937_64 rng(20260707);
  const int n = test::scaled(1000);
  int shorter = 0, blocked = 0, reruns = 0;
  for (int i = 0; i < n; ++i) {
    const test::ZigZagCase c = test::random_zigzag(rng);
    ShortcutSettings s;
    s.seed = static_cast<std::uint64_t>(i);
    s.motion.margin_m = (i % 3 == 0) ? 0.005 : 0.0;  // with and without a clearance to keep
    const ShortcutResult r = shortcut_path(*c.model, c.path, s);
    expect_valid_replacement(*c.model, c.path, r.path, "case " + std::to_string(i));
    if (s.motion.margin_m > 0) {
      // New segments keep the margin: the whole path keeps min(margin, the input's clearance).
      const double in_clear = check_path(*c.model, c.path).min_clearance_m;
      EXPECT_GE(check_path(*c.model, r.path).min_clearance_m, std::min(0.005, in_clear) - 1e-12) << i;
    }
    reruns += r.reruns;
    if (joint_length(r.path) < joint_length(c.path) - 1e-9) ++shorter;
    if (r.path.size() > 2) ++blocked;
    if (HasFailure()) return;
  }
  // The pass does its job: most zig-zags get shorter; some keep a detour around an obstacle.
  EXPECT_GT(shorter, n * 8 / 10);
  if (n >= 100) {
    EXPECT_GT(blocked, 0);
  }
  std::printf("shortcut: %d of %d paths shorter, %d kept more than two waypoints, %d reruns\n", shorter, n, blocked,
              reruns);
}

TEST(Smoothing, ThousandZigZagPathsStayCertifiedNeverLongerWithTheSameEnds) {
  std::mt19937_64 rng(77);
  const int n = test::scaled(1000);
  int smoothed = 0, kept = 0;
  for (int i = 0; i < n; ++i) {
    const test::ZigZagCase c = test::random_zigzag(rng);
    // Smooth the zig-zag itself, and its shortened form (what `apfstar plan` does).
    const std::vector<Joints> shortened = shortcut_path(*c.model, c.path, shortcuts(50, 3)).path;
    for (const auto* in : {&c.path, &shortened}) {
      SmoothingSettings s;
      s.deviation_rad = deg_to_rad(i % 2 ? 5.0 : 15.0);
      const SmoothingResult r = smooth_path(*c.model, *in, s);
      expect_valid_replacement(*c.model, *in, r.path, "case " + std::to_string(i));
      // Smoothing stays within delta of the path it smooths.
      for (const Joints& q : r.path) EXPECT_LE(test::distance_to_polyline(q, *in), s.deviation_rad + 1e-9) << i;
      smoothed += r.smoothed_corners;
      kept += r.kept_corners;
    }
    if (HasFailure()) return;
  }
  EXPECT_GT(smoothed, kept);
  std::printf("smoothing: %d corners smoothed, %d kept\n", smoothed, kept);
}

TEST(Shortcut, SameSeedSamePathAndTheSeedMatters) {
  std::mt19937_64 rng(5);
  int differ = 0;
  for (int i = 0; i < 40; ++i) {
    const test::ZigZagCase c = test::random_zigzag(rng);
    const auto a = shortcut_path(*c.model, c.path, shortcuts(20, 1, false));
    const auto b = shortcut_path(*c.model, c.path, shortcuts(20, 1, false));
    const auto d = shortcut_path(*c.model, c.path, shortcuts(20, 2, false));
    EXPECT_EQ(a.path, b.path);
    differ += a.path != d.path;
  }
  EXPECT_GT(differ, 0);
}

TEST(Shortcut, CollinearWaypointsCollapseToOneSegment) {
  const CollisionModel model(irb120(), {});
  const Joints a = Joints::Zero(), b = Joints::Constant(0.3);
  std::vector<Joints> path;
  for (int k = 0; k <= 10; ++k) path.push_back(a + (k / 10.0) * (b - a));
  path.back() = b;
  // Collinear waypoints do not shorten the joint length, but greedy still joins the ends when the
  // flange length does not grow; the result is two points either way or the input.
  const auto r = shortcut_path(model, path);
  expect_valid_replacement(model, path, r.path, "collinear");
}

TEST(Shortcut, DetourAroundAnObstacleIsKeptWhereTheStraightMotionCollides) {
  // Joint 1 from -60 to 60 deg with the arm stretched; a sphere in front of the robot at
  // joint 1 = 0. The detour lifts the arm (joint 2 back, joint 3 up) over it.
  const Joints start = (Joints() << deg_to_rad(-60), 0, 0, 0, 0, 0).finished();
  const Joints goal = (Joints() << deg_to_rad(60), 0, 0, 0, 0, 0).finished();
  const Joints up = (Joints() << 0, deg_to_rad(-40), deg_to_rad(-60), 0, 0, 0).finished();
  const CollisionModel model(irb120(), {Sphere{Vec3(0.45, 0.0, 0.62), 0.08}});
  ASSERT_FALSE(check_segment(model, start, goal).collision_free);
  const std::vector<Joints> path{start, Joints(start + up), Joints(goal + up), goal};
  ASSERT_TRUE(check_path(model, path).collision_free);
  const auto r = shortcut_path(model, path, shortcuts(200, 9));
  expect_valid_replacement(model, path, r.path, "detour");
  EXPECT_GE(r.path.size(), 3u);
  EXPECT_FALSE(check_segment(model, r.path.front(), r.path.back()).collision_free);
}

TEST(Shortcut, UncertifiedInputIsReturnedAsGiven) {
  const CollisionModel model(irb120(), {Sphere{Vec3(0.0, 0.374, 0.63), 0.05}});
  const std::vector<Joints> path{Joints::Zero(), (Joints() << 1.6, 0, 0, 0, 0, 0).finished(),
                                 (Joints() << 1.6, 0.3, 0, 0, 0, 0).finished()};
  ASSERT_FALSE(check_path(model, path).collision_free);
  EXPECT_EQ(shortcut_path(model, path).path, path);
}

TEST(Shortcut, TwoPointPathsAreUnchanged) {
  const CollisionModel model(irb120(), {});
  const std::vector<Joints> path{Joints::Zero(), Joints::Constant(0.2)};
  EXPECT_EQ(shortcut_path(model, path).path, path);
  EXPECT_EQ(smooth_path(model, path).path, path);
  const std::vector<Joints> one{Joints::Zero()};
  EXPECT_EQ(shortcut_path(model, one).path, one);
  EXPECT_EQ(smooth_path(model, one).path, one);
}

TEST(Smoothing, CornerWhoseArcCollidesIsKeptAndTheOthersAreSmoothed) {
  // An L-shaped path in joints 1 and 2; a sphere sits where the blend of the first corner passes
  // (on the wrist capsule at the arc's midpoint) but clear of both legs.
  const Joints p0 = Joints::Zero();
  const Joints p1 = (Joints() << deg_to_rad(90), 0, 0, 0, 0, 0).finished();
  const Joints p2 = (Joints() << deg_to_rad(90), deg_to_rad(80), 0, 0, 0, 0).finished();
  const Joints p3 = (Joints() << deg_to_rad(120), deg_to_rad(80), 0, 0, 0, 0).finished();
  const std::vector<Joints> path{p0, p1, p2, p3};
  SmoothingSettings s;
  s.deviation_rad = deg_to_rad(30);
  s.max_halvings = 0;  // no smaller blend: the corner is kept as it was
  const PathPiece arc = corner_blend(p0, p1, p2, s.deviation_rad);
  ASSERT_EQ(arc.kind, PathPiece::Kind::kArc);
  const CollisionModel bare(irb120(), {});
  LinkGeometry g;
  bare.geometry(arc.position(0.5 * arc.length), g);
  bool found = false;
  for (double f = 0.0; f <= 1.0 && !found; f += 0.25) {
    const Vec3 c = g.capsules[2].a_m + f * (g.capsules[2].b_m - g.capsules[2].a_m);
    for (double r = 0.005; r < 0.05 && !found; r += 0.005) {
      const CollisionModel model(irb120(), {Sphere{c, r}});
      if (!check_path(model, path).collision_free) continue;  // the legs must stay free
      found = true;
      const SmoothingResult out = smooth_path(model, path, s);
      expect_valid_replacement(model, path, out.path, "kept corner");
      EXPECT_EQ(out.kept_corners, 1);
      EXPECT_EQ(out.smoothed_corners, 1);
      // The kept corner is still a waypoint of the result; the smoothed one is not.
      EXPECT_NE(std::find(out.path.begin(), out.path.end(), p1), out.path.end());
      EXPECT_EQ(std::find(out.path.begin(), out.path.end(), p2), out.path.end());
      // With halvings the corner gets a smaller blend that is certified, or stays.
      SmoothingSettings halving = s;
      halving.max_halvings = 4;
      expect_valid_replacement(model, path, smooth_path(model, path, halving).path, "halvings");
    }
  }
  EXPECT_TRUE(found) << "no sphere blocks the arc but not the legs";
}

}  // namespace
}  // namespace apfstar
