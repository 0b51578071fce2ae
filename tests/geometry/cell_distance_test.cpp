// Capsule to cuboid, cylinder, half-space and capsule (cell_distance.hpp) against independent
// references: the textbook point signed-distance functions minimised along the segment by
// dense sampling and golden section (geometry/cell_random.hpp), hand-computed cases region by
// region, and invariances.
//
// Tolerance: 1e-9 m on values of a ~1 m scene (the kernels are exact up to rounding, the
// reference converges to rounding; the worst disagreement is recorded, ~1e-15 m).
#include "apfstar/geometry/cell_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "geometry/cell_random.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using test::cuboid_sdf;
using test::cylinder_sdf;
using test::half_space_sdf;
using test::random_rotation;
using test::record;
using test::reference_distance;
using test::scaled;

constexpr double kTol = 1e-9;  // metres

/// What every answer must satisfy besides its value: the axis point on the axis, the second
/// point on the obstacle's surface, the axis point's sdf equal to distance + r, a unit normal
/// with on_first = on_second + (distance + r) normal. Returns an empty string or what failed.
template <class Sdf>
std::string check_witnesses(const Capsule& c, const Sdf& sdf, const CellDistance& got) {
  std::string failed;
  if (!(point_segment_distance(c.a_m, c.b_m, got.on_first_m) <= 1e-12)) failed += " on_first off the axis;";
  if (!(std::abs(sdf(got.on_second_m)) <= kTol)) failed += " on_second off the surface;";
  if (!(std::abs(sdf(got.on_first_m) - c.radius_m - got.distance_m) <= kTol)) failed += " sdf(on_first) != d + r;";
  if (!(std::abs(got.normal.norm() - 1.0) <= 1e-12)) failed += " normal not unit;";
  const Vec3 rebuilt = got.on_second_m + (got.distance_m + c.radius_m) * got.normal;
  if (!((rebuilt - got.on_first_m).norm() <= kTol)) failed += " on_first != on_second + (d + r) n;";
  return failed;
}

/// Runs n random cases of every kind through kernel and reference; returns the worst error.
template <class Case, class Kernel, class Sdf>
double compare_with_reference(std::uint64_t seed, int n, int kinds, const char* const* names, const Case& make,
                              const Kernel& kernel, const Sdf& sdf_of) {
  std::mt19937_64 rng(seed);
  int failures = 0;
  double worst = 0.0;
  int intersecting = 0;
  for (int i = 0; i < n; ++i) {
    const int kind = i % kinds;
    const auto cs = make(rng, kind);
    const auto sdf = [&](const Vec3& x) { return sdf_of(cs.shape, x); };
    const double ref = reference_distance(cs.capsule, sdf);
    const CellDistance got = kernel(cs.capsule, cs.shape);
    const double err = std::abs(got.distance_m - ref);
    worst = std::max(worst, err);
    intersecting += ref <= 0.0;
    // The verdict: apart exactly when the reference says so (beyond the tolerance either way).
    const bool verdict_ok = std::abs(ref) <= kTol || ((got.distance_m > 0.0) == (ref > 0.0));
    const std::string witnesses = check_witnesses(cs.capsule, sdf, got);
    if (!(err <= kTol) || !verdict_ok || !witnesses.empty()) {
      if (++failures <= 10) {
        ADD_FAILURE() << names[kind] << ": a=" << cs.capsule.a_m.transpose() << " b=" << cs.capsule.b_m.transpose()
                      << " r=" << cs.capsule.radius_m << "\n  ours " << got.distance_m << " reference " << ref
                      << witnesses;
      }
    }
  }
  EXPECT_EQ(failures, 0);
  // Both sides of the verdict are exercised.
  EXPECT_GT(intersecting, n / 20);
  EXPECT_LT(intersecting, n - n / 20);
  std::printf("  %d of %d cases intersecting\n", intersecting, n);
  return worst;
}

// ---- Capsule-cuboid.

TEST(CapsuleCuboidDistance, MatchesTheReferenceOnRandomCasesOfEveryRegion) {
  const double worst = compare_with_reference(
      20240701, scaled(40000), test::kCuboidKinds, test::kCuboidKindNames, test::random_cuboid_case,
      [](const Capsule& c, const Cuboid& b) { return capsule_cuboid_distance(c, b); }, cuboid_sdf);
  record("worst_error_m", worst);
}

// The unit box [-1, 1]^3, axis-aligned; radius 0.1.
const Cuboid kUnitBox{Vec3::Zero(), Vec3::Ones(), Mat3::Identity()};
constexpr double kR = 0.1;

TEST(CapsuleCuboidDistance, HandComputedRegions) {
  struct Named {
    const char* region;
    Vec3 a, b;
    double expected;  // signed distance of the axis (before the radius)
  };
  const Named cases[] = {
      {"beside a face", {2, -0.5, 0}, {2, 0.5, 0.3}, 1.0},
      {"beside an edge, axis parallel to it", {2, 2, -0.5}, {2, 2, 0.5}, std::sqrt(2.0)},
      {"past an edge, closest point inside both", {3, 0, 0}, {0, 3, 0}, std::sqrt(0.5)},
      {"beyond a vertex", {2, 2, 2}, {3, 3, 3}, std::sqrt(3.0)},
      {"across a vertex region, skew", {-3, 2, 2}, {3, 2, 2}, std::sqrt(2.0)},
      {"parallel to a face", {-0.5, 1.25, 0}, {0.5, 1.25, 0}, 0.25},
      {"parallel to a face, longer than it", {-5, 1.25, 0.3}, {5, 1.25, 0.3}, 0.25},
      {"touching a face", {0, 1, 0}, {0, 2, 0}, 0.0},
      {"crossing through the centre", {-3, 0, 0}, {3, 0, 0}, -1.0},
      {"crossing off-centre", {-3, 0.5, 0.2}, {3, 0.5, 0.2}, -0.5},
      {"inside, deepest where two faces tie", {-0.2, 0, 0}, {0.2, 0.1, 0}, -0.96},
      {"a point inside", {0.3, -0.7, 0.1}, {0.3, -0.7, 0.1}, -0.3},
      {"a point outside", {1.3, -0.7, 1.4}, {1.3, -0.7, 1.4}, 0.5},
  };
  for (const Named& n : cases) {
    const Capsule c{n.a, n.b, kR};
    const CellDistance d = capsule_cuboid_distance(c, kUnitBox);
    EXPECT_NEAR(d.distance_m, n.expected - kR, 1e-15) << n.region;
    EXPECT_EQ(check_witnesses(
                  c, [](const Vec3& x) { return cuboid_sdf(kUnitBox, x); }, d),
              "")
        << n.region;
  }
  // The witnesses of two of them, by hand.
  const CellDistance face = capsule_cuboid_distance({{2, -0.5, 0}, {2, 0.5, 0.3}, kR}, kUnitBox);
  EXPECT_TRUE(face.normal.isApprox(Vec3::UnitX()));
  EXPECT_NEAR(face.on_second_m.x(), 1.0, 1e-15);
  const CellDistance edge = capsule_cuboid_distance({{3, 0, 0}, {0, 3, 0}, kR}, kUnitBox);
  EXPECT_TRUE(edge.on_first_m.isApprox(Vec3(1.5, 1.5, 0)));
  EXPECT_TRUE(edge.on_second_m.isApprox(Vec3(1, 1, 0)));
  EXPECT_TRUE(edge.normal.isApprox(Vec3(1, 1, 0).normalized()));
  // Inside, the normal points out through the nearest face.
  const CellDistance inside = capsule_cuboid_distance({{0.3, -0.7, 0.1}, {0.3, -0.7, 0.1}, kR}, kUnitBox);
  EXPECT_TRUE(inside.normal.isApprox(-Vec3::UnitY()));
}

TEST(CapsuleCuboidDistance, OrientedBoxByHand) {
  // A box turned 45 degrees about z: its vertex at (sqrt(2) * 1, 0, .) faces +x.
  const Cuboid b = Cuboid::from_quaternion(Vec3(1, 2, 3), Vec3(2, 2, 2),
                                           Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 4, Vec3::UnitZ())));
  const Capsule c{Vec3(1 + 2.0, 2, 3 - 0.5), Vec3(1 + 2.0, 2, 3 + 0.5), 0.0};  // parallel to the vertical edge
  EXPECT_NEAR(capsule_cuboid_distance(c, b).distance_m, 2.0 - std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(capsule_cuboid_distance({Vec3(1, 2, 3), Vec3(9, 2, 3), 0.0}, b).distance_m, -1.0, 1e-15);
}

TEST(CapsuleCuboidDistance, InvariantUnderRigidMotionsAndEndSwaps) {
  std::mt19937_64 rng(99);
  int failures = 0;
  for (int i = 0; i < scaled(5000); ++i) {
    const auto cs = test::random_cuboid_case(rng, i % test::kCuboidKinds);
    const CellDistance d0 = capsule_cuboid_distance(cs.capsule, cs.shape);
    const Mat3 q = random_rotation(rng);
    const Vec3 shift = test::uniform_box(rng, 3.0);
    const auto move = [&](const Vec3& x) -> Vec3 { return q * x + shift; };
    const Capsule moved{move(cs.capsule.a_m), move(cs.capsule.b_m), cs.capsule.radius_m};
    const Cuboid box{move(cs.shape.center_m), cs.shape.half_size_m, q * cs.shape.rotation};
    const CellDistance d1 = capsule_cuboid_distance(moved, box);
    const CellDistance swapped =
        capsule_cuboid_distance({cs.capsule.b_m, cs.capsule.a_m, cs.capsule.radius_m}, cs.shape);
    // Where the minimiser is unique the witnesses move with the scene.
    const bool ok =
        std::abs(d1.distance_m - d0.distance_m) <= 1e-12 && std::abs(swapped.distance_m - d0.distance_m) <= 1e-12;
    if (!ok && ++failures <= 5) {
      ADD_FAILURE() << "d " << d0.distance_m << " moved " << d1.distance_m << " swapped " << swapped.distance_m;
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(CapsuleCuboidDistance, AFlatFacedLargeBoxIsTheHalfSpace) {
  // Near its top face, a 1 km box whose top face is a plane is that half-space, both apart and
  // intersecting (inside, sdf is the depth below the nearest face: the top one here). 1e-11:
  // the box frame's coordinates are ~1000 m, so each rounds to ~1e-13 m.
  std::mt19937_64 rng(7);
  for (int i = 0; i < scaled(2000); ++i) {
    const Mat3 q = random_rotation(rng);
    const Vec3 p = test::uniform_box(rng, 1.0);
    const HalfSpace hs{p, q.col(2)};
    const Cuboid box{p - 1000.0 * q.col(2), Vec3::Constant(1000.0), q};
    const Capsule c{p + test::uniform_box(rng, 0.5), p + test::uniform_box(rng, 0.5), 0.02};
    EXPECT_NEAR(capsule_cuboid_distance(c, box).distance_m, capsule_half_space_distance(c, hs).distance_m, 1e-11);
  }
}

// ---- Capsule-cylinder.

TEST(CapsuleCylinderDistance, MatchesTheReferenceOnRandomCasesOfEveryRegion) {
  const double worst = compare_with_reference(
      20240702, scaled(40000), test::kCylinderKinds, test::kCylinderKindNames, test::random_cylinder_case,
      [](const Capsule& c, const Cylinder& cyl) { return capsule_cylinder_distance(c, cyl); }, cylinder_sdf);
  record("worst_error_m", worst);
}

// The cylinder along z from -1 to 1, radius 0.5.
const Cylinder kCyl{{0, 0, -1}, {0, 0, 1}, 0.5};

TEST(CapsuleCylinderDistance, HandComputedRegions) {
  struct Named {
    const char* region;
    Vec3 a, b;
    double expected;
  };
  const Named cases[] = {
      {"beside the side", {1, -1, 0}, {1, 1, 0}, 0.5},
      {"parallel to the axis, beside the side", {1, 0, -0.5}, {1, 0, 0.5}, 0.5},
      {"parallel to the axis, past a cap", {0.2, 0, 1.5}, {0.2, 0, 3}, 0.5},
      {"above a cap", {-0.2, 0, 2}, {0.2, 0, 3}, 1.0},
      {"parallel to a cap, above it", {-2, 0.1, 1.3}, {2, 0.1, 1.3}, 0.3},
      {"beyond a rim, radially", {1, 0, 2}, {2, 0, 2}, std::sqrt(1.25)},
      {"beyond a rim, skew (the rim piece)", {1, -1, 2}, {1, 1, 2}, std::sqrt(1.25)},
      {"beyond the lower rim, skew", {-1, 1, -2}, {-1, -1, -2}, std::sqrt(1.25)},
      {"touching the side", {0.5, 0, 0}, {1.5, 0, 0}, 0.0},
      {"crossing through the centre", {-2, 0, 0}, {2, 0, 0}, -0.5},
      {"along the axis, through", {0, 0, -3}, {0, 0, 3}, -0.5},
      {"inside, parallel to the axis", {0.4, 0, 0}, {0.4, 0, 0.9}, -0.1},
      {"inside near a cap", {0, 0, 0.8}, {0, 0, 0.95}, -0.2},
      {"crossing a cap obliquely, deepest where side and cap tie", {-0.3, 0, 1.2}, {0.3, 0, 0.6}, -0.3},
      {"a point inside", {0.1, 0.1, -0.9}, {0.1, 0.1, -0.9}, -0.1},
  };
  for (const Named& n : cases) {
    const Capsule c{n.a, n.b, kR};
    const CellDistance d = capsule_cylinder_distance(c, kCyl);
    EXPECT_NEAR(d.distance_m, n.expected - kR, 1e-15) << n.region;
    EXPECT_EQ(check_witnesses(
                  c, [](const Vec3& x) { return cylinder_sdf(kCyl, x); }, d),
              "")
        << n.region;
  }
  const CellDistance rim = capsule_cylinder_distance({{1, -1, 2}, {1, 1, 2}, kR}, kCyl);
  EXPECT_TRUE(rim.on_first_m.isApprox(Vec3(1, 0, 2)));
  EXPECT_TRUE(rim.on_second_m.isApprox(Vec3(0.5, 0, 1)));
  const CellDistance cap = capsule_cylinder_distance({{-0.2, 0, 2}, {0.2, 0, 3}, kR}, kCyl);
  EXPECT_TRUE(cap.normal.isApprox(Vec3::UnitZ()));
}

TEST(CapsuleCylinderDistance, InvariantUnderRigidMotionsAndEndSwaps) {
  std::mt19937_64 rng(98);
  int failures = 0;
  for (int i = 0; i < scaled(5000); ++i) {
    const auto cs = test::random_cylinder_case(rng, i % test::kCylinderKinds);
    const CellDistance d0 = capsule_cylinder_distance(cs.capsule, cs.shape);
    const Mat3 q = random_rotation(rng);
    const Vec3 shift = test::uniform_box(rng, 3.0);
    const auto move = [&](const Vec3& x) -> Vec3 { return q * x + shift; };
    const CellDistance d1 = capsule_cylinder_distance({move(cs.capsule.a_m), move(cs.capsule.b_m), cs.capsule.radius_m},
                                                      {move(cs.shape.from_m), move(cs.shape.to_m), cs.shape.radius_m});
    const CellDistance swapped =
        capsule_cylinder_distance({cs.capsule.b_m, cs.capsule.a_m, cs.capsule.radius_m}, cs.shape);
    const CellDistance flipped =
        capsule_cylinder_distance(cs.capsule, {cs.shape.to_m, cs.shape.from_m, cs.shape.radius_m});
    const bool ok = std::abs(d1.distance_m - d0.distance_m) <= 1e-12 &&
                    std::abs(swapped.distance_m - d0.distance_m) <= 1e-12 &&
                    std::abs(flipped.distance_m - d0.distance_m) <= 1e-12;
    if (!ok && ++failures <= 5) {
      ADD_FAILURE() << "d " << d0.distance_m << " moved " << d1.distance_m << " swapped " << swapped.distance_m
                    << " flipped " << flipped.distance_m;
    }
  }
  EXPECT_EQ(failures, 0);
}

// ---- Capsule-half-space and capsule-capsule.

TEST(CapsuleHalfSpaceDistance, MatchesTheReferenceOnRandomCases) {
  static constexpr const char* kNames[] = {"general", "parallel to the plane", "crossing", "zero-length axis"};
  const double worst = compare_with_reference(
      20240703, scaled(20000), 4, kNames, test::random_half_space_case,
      [](const Capsule& c, const HalfSpace& h) { return capsule_half_space_distance(c, h); }, half_space_sdf);
  record("worst_error_m", worst);
}

TEST(CapsuleHalfSpaceDistance, AFloorByHand) {
  const HalfSpace floor{Vec3::Zero(), Vec3::UnitZ()};
  const CellDistance above = capsule_half_space_distance({{0, 0, 0.5}, {1, 0, 0.2}, 0.1}, floor);
  EXPECT_NEAR(above.distance_m, 0.1, 1e-15);
  EXPECT_TRUE(above.on_first_m.isApprox(Vec3(1, 0, 0.2)));
  EXPECT_TRUE(above.on_second_m.isApprox(Vec3(1, 0, 0)));
  EXPECT_NEAR(capsule_half_space_distance({{0, 0, 0.5}, {1, 0, -0.3}, 0.1}, floor).distance_m, -0.4, 1e-15);
  EXPECT_NEAR(capsule_half_space_distance({{0, 0, 0.1}, {1, 0, 0.1}, 0.1}, floor).distance_m, 0.0, 1e-15);
}

TEST(CapsuleCapsuleCellDistance, IsCapsuleCapsuleDistanceWithSurfacePointsAndNormal) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < scaled(5000); ++i) {
    const Capsule c1{test::uniform_box(rng, 1.0), test::uniform_box(rng, 1.0), 0.05};
    const Capsule c2{test::uniform_box(rng, 1.0), test::uniform_box(rng, 1.0), 0.1};
    const CellDistance d = capsule_capsule_cell_distance(c1, c2);
    const auto sdf = [&](const Vec3& x) { return point_segment_distance(c2.a_m, c2.b_m, x) - c2.radius_m; };
    EXPECT_NEAR(d.distance_m, capsule_capsule_distance_m(c1, c2), 1e-15);
    EXPECT_NEAR(d.distance_m, reference_distance(c1, sdf), kTol);
    EXPECT_EQ(check_witnesses(c1, sdf, d), "");
  }
  // Crossing axes: the normal is across both, and the witnesses still satisfy the invariant.
  const Capsule x{{-1, 0, 0}, {1, 0, 0}, 0.1};
  const Capsule y{{0, -1, 0}, {0, 1, 0}, 0.1};
  const CellDistance d = capsule_capsule_cell_distance(x, y);
  EXPECT_NEAR(d.distance_m, -0.2, 1e-15);
  EXPECT_NEAR(std::abs(d.normal.z()), 1.0, 1e-15);
  EXPECT_TRUE((d.on_second_m + (d.distance_m + x.radius_m) * d.normal).isApprox(d.on_first_m));
}

}  // namespace
}  // namespace apfstar
