// Distance kernels against FCL 0.7 (an independent, widely used implementation).
//
// Which FCL code runs: fcl::distance with the default solver (GST_LIBCCD) dispatches
// sphere-capsule to fcl::detail::sphereCapsuleDistance and capsule-capsule to
// fcl::detail::capsuleCapsuleDistance (closestPtSegmentSegment): both closed-form, not GJK. So
// exact agreement (1e-9 m) is expected, with one documented exception for capsule-capsule:
// axes within 1e-5 rad of parallel, where FCL's own error reaches ~1e-8 m, characterised by
// FclCapsuleCapsuleIsInexactForNearlyParallelAxes below and bounded by fcl_error_bound().
//
// FCL's capsule is centred at its frame origin along the local z axis with lz = length; the
// transform is built from our segment: origin = midpoint, z axis = unit(b - a).
#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "apfstar/geometry/distance.hpp"
#include "fcl_shapes.hpp"
#include "geometry/geometry_random.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using fcl_shapes::capsule_transform;
using fcl_shapes::translation;
using test::log_uniform;
using test::nearly_parallel;
using test::random_unit;
using test::record;
using test::scaled;
using test::uniform_box;

constexpr double kTol = 1e-9;  // metres
constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Bound on FCL 0.7's capsule-capsule distance error for axes of length <= l_max at an angle
/// whose sine is sin_angle; the derivation is in FclCapsuleCapsuleIsInexactForNearlyParallelAxes.
/// Two regimes: up to ~L sin (determinant pure rounding, sin < ~2e-8) and ~L eps / sin (an
/// inaccurate determinant, above). Measured on 4,000 random nearly parallel pairs: at most
/// 0.9 L sin and 1.6 L eps / sin; the factors 2 and 4 here are margin. The peak, at
/// sin = sqrt(2 eps) ~ 2e-8, is 4e-8 L.
double fcl_error_bound(double l_max, double sin_angle) {
  return l_max * std::min(2.0 * sin_angle, 4.0 * kEps / sin_angle);
}

/// Axes closer to parallel than this (sin of the angle) are where FCL is not 1e-9-exact.
/// At and above it fcl_error_bound is <= 1.8e-10 m for our <= 2 m axes (measured worst over
/// the random pairs: 1.6e-11 m), so 1e-9 holds.
constexpr double kNearlyParallelSin = 1e-5;

// ---------------------------------------------------------------------------------------------
// FCL adaptors.

/// Frame with origin at the segment's midpoint and z axis along it. The rotation is built as an
/// orthonormal basis around z = unit(b - a) (not Quaterniond::FromTwoVectors, whose z image
/// loses accuracy when b - a is nearly opposite to +z), so FCL's capsule axis is ours to
/// rounding.

struct FclAnswer {
  double distance;
  Vec3 p1, p2;  // nearest points, world frame
};

FclAnswer fcl_capsule_sphere(const Capsule& c, const Sphere& s) {
  const fcl::Capsuled cap(c.radius_m, (c.b_m - c.a_m).norm());
  const fcl::Sphered sph(s.radius_m);
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  fcl::DistanceResultd result;
  const double d = fcl::distance(&cap, capsule_transform(c), &sph, translation(s.center_m), request, result);
  return {d, result.nearest_points[0], result.nearest_points[1]};
}

FclAnswer fcl_capsule_capsule(const Capsule& c1, const Capsule& c2) {
  const fcl::Capsuled cap1(c1.radius_m, (c1.b_m - c1.a_m).norm());
  const fcl::Capsuled cap2(c2.radius_m, (c2.b_m - c2.a_m).norm());
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  fcl::DistanceResultd result;
  const double d = fcl::distance(&cap1, capsule_transform(c1), &cap2, capsule_transform(c2), request, result);
  return {d, result.nearest_points[0], result.nearest_points[1]};
}

// ---------------------------------------------------------------------------------------------
// Random configurations.

/// A random axis segment: lengths 1 mm .. 2 m, some zero-length.
void random_axis(std::mt19937_64& rng, const Vec3& origin, Vec3& a, Vec3& b) {
  a = origin + uniform_box(rng, 0.5);
  const double len = std::bernoulli_distribution(0.05)(rng) ? 0.0 : log_uniform(rng, -3.0, 0.3);
  b = a + len * random_unit(rng);
}

/// sin of the angle between two axes; 1 if either is a point.
double sin_angle(const Capsule& c1, const Capsule& c2) {
  const Vec3 d1 = c1.b_m - c1.a_m;
  const Vec3 d2 = c2.b_m - c2.a_m;
  const double l1l2 = d1.norm() * d2.norm();
  return l1l2 > 0.0 ? d1.cross(d2).norm() / l1l2 : 1.0;
}

/// Two axes. Kinds: 0-1 general, 2 parallel, 3 collinear and disjoint, 4 nearly parallel
/// (1e-12 .. 1e-1 rad), 5 crossing and 6 nearly parallel crossing (both lifted apart along the
/// common normal by 1e-12 .. 1e-2 m), 7 shared end point lifted apart; 5 % zero-length axes.
/// nearly_parallel_only draws kinds 2, 3, 4 and 6 only, with angles below 1e-5 rad.
void random_axis_pair(std::mt19937_64& rng, Capsule& c1, Capsule& c2, bool nearly_parallel_only = false) {
  static constexpr int kParallelKinds[] = {2, 3, 4, 6};
  const int kind = nearly_parallel_only ? kParallelKinds[std::uniform_int_distribution<int>(0, 3)(rng)]
                                        : std::uniform_int_distribution<int>(0, 7)(rng);
  const double max_angle_exp = nearly_parallel_only ? -5.0 : -1.0;
  const Vec3 origin = uniform_box(rng, 2.0);
  random_axis(rng, origin, c1.a_m, c1.b_m);
  random_axis(rng, origin, c2.a_m, c2.b_m);
  if (nearly_parallel_only && c1.a_m == c1.b_m) c1.b_m = c1.a_m + 0.5 * random_unit(rng);
  const Vec3 d1 = c1.b_m - c1.a_m;
  const double len1 = d1.norm();
  if (len1 == 0.0 || kind <= 1) return;
  const Vec3 u1 = d1 / len1;
  const double len2 = log_uniform(rng, -3.0, 0.3);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const Vec3 lift = log_uniform(rng, -12.0, -2.0) * random_unit(rng).cross(u1).normalized();
  Vec3 u2 = std::bernoulli_distribution(0.5)(rng) ? u1 : Vec3(-u1);
  switch (kind) {
    case 2:  // parallel
      c2.a_m = c1.a_m + uniform_box(rng, 0.5 * len1 + 0.1);
      break;
    case 3:  // collinear, disjoint (a gap of 1e-12 .. 1e-2 m beyond end b), slightly lifted
      c2.a_m = c1.b_m + log_uniform(rng, -12.0, -2.0) * u1 + lift;
      break;
    case 4:  // nearly parallel
      u2 = nearly_parallel(rng, u1, -12.0, max_angle_exp);
      c2.a_m = c1.a_m + uniform_box(rng, 0.5 * len1 + 0.1);
      break;
    case 5:
    case 6: {  // crossing, and nearly parallel crossing; lifted off along the common normal
      u2 = kind == 6 ? nearly_parallel(rng, u1, -12.0, std::min(-2.0, max_angle_exp)) : random_unit(rng);
      const Vec3 x = c1.a_m + u01(rng) * d1;
      const Vec3 n = u1.cross(u2).normalized();
      c2.a_m = x - u01(rng) * len2 * u2 + log_uniform(rng, -12.0, -2.0) * n;
      break;
    }
    default:  // shared end point, lifted apart
      c2.a_m = c1.b_m + lift;
      u2 = random_unit(rng);
      break;
  }
  c2.b_m = c2.a_m + len2 * u2;
}

/// Fraction of the axis distance the two radii take together: separated shapes, with gaps
/// from ~1e-9 relative (nearly touching) to the whole axis distance, and at least 1e-12 m.
double radii_share(std::mt19937_64& rng, double axis_distance) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double share =
      std::bernoulli_distribution(0.2)(rng) ? 1.0 - log_uniform(rng, -9.0, -1.0) : u01(rng) * (1.0 - 1e-9);
  return std::min(share, 1.0 - 1e-12 / axis_distance);
}

// ---------------------------------------------------------------------------------------------

TEST(CapsuleSphereDistanceVsFcl, AgreesOnRandomSeparatedPairs) {
  std::mt19937_64 rng(314159);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int n = scaled(100000);
  int failures = 0;
  int tested = 0;
  double worst = 0.0;
  while (tested < n) {
    Capsule cap;
    random_axis(rng, uniform_box(rng, 2.0), cap.a_m, cap.b_m);
    const Vec3 axis = cap.b_m - cap.a_m;
    Vec3 centre;
    switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
      case 0:  // anywhere near
        centre = cap.a_m + uniform_box(rng, 1.0);
        break;
      case 1:  // beyond either end, on or near the axis line
        centre = cap.a_m + std::uniform_real_distribution<double>(-1.0, 2.0)(rng) * axis +
                 log_uniform(rng, -9.0, -1.0) * random_unit(rng);
        break;
      case 2:  // close to the barrel
        centre = cap.a_m + u01(rng) * axis + log_uniform(rng, -6.0, -1.0) * random_unit(rng);
        break;
      default:  // close to an end point
        centre = (u01(rng) < 0.5 ? cap.a_m : cap.b_m) + log_uniform(rng, -6.0, 0.0) * random_unit(rng);
        break;
    }
    const double axis_distance = point_segment_distance(cap.a_m, cap.b_m, centre);
    if (!(axis_distance > 2e-12)) continue;  // (centre on the axis: cannot be separated)
    ++tested;
    const double share = radii_share(rng, axis_distance);
    const double split = u01(rng);
    cap.radius_m = share * split * axis_distance;
    const Sphere sph{centre, share * (1.0 - split) * axis_distance};

    const SurfaceDistance ours = capsule_sphere_distance(cap, sph);
    const FclAnswer fcl = fcl_capsule_sphere(cap, sph);
    const double err = std::abs(ours.distance_m - fcl.distance);
    worst = std::max(worst, err);
    // FCL's nearest points are on the surfaces: ours are the axis point and the centre.
    const Vec3 dir = (ours.on_second_m - ours.on_first_m).normalized();
    const Vec3 p1 = ours.on_first_m + cap.radius_m * dir;
    const Vec3 p2 = ours.on_second_m - sph.radius_m * dir;
    const bool points_agree = (p1 - fcl.p1).norm() <= kTol && (p2 - fcl.p2).norm() <= kTol;
    if (!(err <= kTol) || !(fcl.distance > 0.0) || !points_agree ||
        !(std::abs(capsule_sphere_distance_m(cap, sph) - ours.distance_m) <= 1e-14)) {
      if (++failures <= 10) {
        ADD_FAILURE() << "capsule a=" << cap.a_m.transpose() << " b=" << cap.b_m.transpose() << " r=" << cap.radius_m
                      << " sphere c=" << centre.transpose() << " r=" << sph.radius_m << "\n  ours " << ours.distance_m
                      << " fcl " << fcl.distance << " points agree " << points_agree;
      }
    }
  }
  EXPECT_EQ(failures, 0);
  record("worst_error_m", worst);
}

/// Runs n random separated capsule pairs of one class through ours and FCL; tolerance(c1, c2)
/// is the allowed disagreement. Returns the worst disagreement.
template <class Tolerance>
double compare_capsule_pairs_with_fcl(std::uint64_t seed, int n, bool nearly_parallel, const Tolerance& tolerance) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int failures = 0;
  int other_class = 0;
  double worst = 0.0;
  for (int i = 0; i < n;) {
    Capsule c1;
    Capsule c2;
    random_axis_pair(rng, c1, c2, nearly_parallel);
    if ((sin_angle(c1, c2) < kNearlyParallelSin) != nearly_parallel) {
      ++other_class;
      continue;
    }
    const double axis_distance = segment_segment_closest(c1.a_m, c1.b_m, c2.a_m, c2.b_m).distance_m;
    if (!(axis_distance > 2e-12)) continue;  // (touching axes: cannot be separated)
    ++i;
    const double share = radii_share(rng, axis_distance);
    const double split = u01(rng);
    c1.radius_m = share * split * axis_distance;
    c2.radius_m = share * (1.0 - split) * axis_distance;

    const SurfaceDistance ours = capsule_capsule_distance(c1, c2);
    const FclAnswer fcl = fcl_capsule_capsule(c1, c2);
    const double err = std::abs(ours.distance_m - fcl.distance);
    const double tol = tolerance(c1, c2);
    worst = std::max(worst, err);
    // FCL's witness points: |p1 - p2| is the distance, each on its own capsule's surface.
    const bool witnesses_consistent = std::abs((fcl.p1 - fcl.p2).norm() - fcl.distance) <= kTol &&
                                      std::abs(point_segment_distance(c1.a_m, c1.b_m, fcl.p1) - c1.radius_m) <= tol &&
                                      std::abs(point_segment_distance(c2.a_m, c2.b_m, fcl.p2) - c2.radius_m) <= tol;
    if (!(err <= tol) || !(fcl.distance > 0.0) || !witnesses_consistent ||
        !(std::abs(capsule_capsule_distance_m(c1, c2) - ours.distance_m) <= 1e-14)) {
      if (++failures <= 10) {
        ADD_FAILURE() << "c1 a=" << c1.a_m.transpose() << " b=" << c1.b_m.transpose() << " r=" << c1.radius_m
                      << " | c2 a=" << c2.a_m.transpose() << " b=" << c2.b_m.transpose() << " r=" << c2.radius_m
                      << "\n  ours " << ours.distance_m << " fcl " << fcl.distance << " sin(angle) "
                      << sin_angle(c1, c2) << " tolerance " << tol << " witnesses consistent " << witnesses_consistent;
      }
    }
  }
  EXPECT_EQ(failures, 0);
  std::printf("  (%d pairs of the other class skipped)\n", other_class);
  return worst;
}

TEST(CapsuleCapsuleDistanceVsFcl, AgreesWithin1e9OnRandomSeparatedPairs) {
  // Every class of configuration except axes within 1e-5 rad of parallel (the next test; see
  // FclCapsuleCapsuleIsInexactForNearlyParallelAxes for why). Crossing axes lifted apart by as
  // little as 1e-12 m, nearly parallel axes down to 1e-5 rad, zero-length axes and nearly
  // touching surfaces are all in.
  const double worst = compare_capsule_pairs_with_fcl(271828, scaled(100000), false,
                                                      [](const Capsule&, const Capsule&) { return kTol; });
  record("worst_error_m", worst);
}

TEST(CapsuleCapsuleDistanceVsFcl, AgreesWithinFclsOwnErrorBoundOnNearlyParallelAxes) {
  // Axes within 1e-5 rad of parallel (exactly parallel, collinear, nearly parallel, nearly
  // parallel and crossing). The tolerance is 1e-9 + fcl_error_bound: 1e-9 for exactly parallel
  // axes (where FCL is exact again), at most ~1e-7 m near 2e-8 rad. This still catches any
  // real disagreement; our own accuracy on these classes is checked against brute force at
  // 1e-9 in distance_test.
  const double worst =
      compare_capsule_pairs_with_fcl(161803, scaled(100000), true, [](const Capsule& c1, const Capsule& c2) {
        const double lmax = std::max((c1.b_m - c1.a_m).norm(), (c2.b_m - c2.a_m).norm());
        return kTol + fcl_error_bound(lmax, sin_angle(c1, c2));
      });
  record("worst_error_m", worst);
}

TEST(CapsuleCapsuleDistanceVsFcl, FclCapsuleCapsuleIsInexactForNearlyParallelAxes) {
  // Why FCL deviates: fcl::detail::closestPtSegmentSegment forms the determinant a e - b^2 by
  // subtraction (a = |d1|^2, e = |d2|^2, b = d1.d2). Its true value is a e sin^2(angle) while
  // its rounding error is ~eps a e, so the line parameter s carries a relative error
  // ~eps / sin^2(angle). Two regimes follow:
  // - sin(angle) above ~2e-8: s is slightly off; where the optimum is interior (axes crossing
  //   over each other) the distance error is ~L eps / sin(angle): 2e-10 m for L = 1 m at 1e-6
  //   rad, and below 1e-9 m for any sin(angle) >= 1e-5 with L <= 2 m;
  // - sin(angle) below ~2e-8 (sin^2 < ~4 eps): the determinant is pure rounding, yet above FCL's
  //   parallel threshold (eps^(7/8))^2 ~ 4e-28, so s is arbitrary in [0, 1] and the distance
  //   moves by up to L sin(angle) along the axis (measured: up to 0.9 L sin(angle); 1.2e-8 m at
  //   worst over the random pairs).
  // Exactly parallel axes are exact again (any s is optimal). We compute the determinant as
  // |d1 x d2|^2 (Lagrange's identity), with no cancellation, and stay exact throughout.
  //
  // Two families with exact answers, unit axis 1 = [0,1] on x:
  // (a) rails: axis 2 starts at (0.5, w, 0) and diverges at angle theta in the xy plane:
  //     the axis distance is exactly w (at axis 2's start); radii 1e-3 m;
  // (b) crossing: axis 2 lies in the plane z = h and crosses over axis 1 at x = 0.5: exactly h;
  //     radii h / 4.
  constexpr double r = 1e-3;
  double fcl_worst = 0.0;
  for (double theta : {1e-4, 1e-5, 1e-6, 1e-7, 3e-8, 1e-8, 5e-9, 3e-9, 1e-9, 1e-10, 1e-12}) {
    const double tn = std::tan(theta);
    for (double w : {0.01, 0.05, 0.1, 0.2, 0.3}) {
      const Capsule c1{{0, 0, 0}, {1, 0, 0}, r};
      const Capsule c2{{0.5, w, 0}, {1.5, w + tn, 0}, r};
      EXPECT_NEAR(capsule_capsule_distance_m(c1, c2), w - 2 * r, 1e-15) << theta << " " << w;
      const double fcl_err = std::abs(fcl_capsule_capsule(c1, c2).distance - (w - 2 * r));
      EXPECT_LE(fcl_err, 1e-15 + fcl_error_bound(1.0, theta)) << "rails " << theta << " " << w;
      fcl_worst = std::max(fcl_worst, fcl_err);
    }
    for (double h : {1e-3, 1e-5, 1e-7}) {
      const Capsule c1{{0, 0, 0}, {1, 0, 0}, 0.25 * h};
      const Capsule c2{{0, -0.5 * tn, h}, {1, 0.5 * tn, h}, 0.25 * h};
      EXPECT_NEAR(capsule_capsule_distance_m(c1, c2), 0.5 * h, 1e-15) << theta << " " << h;
      const double fcl_err = std::abs(fcl_capsule_capsule(c1, c2).distance - 0.5 * h);
      EXPECT_LE(fcl_err, 1e-15 + fcl_error_bound(1.0, theta)) << "crossing " << theta << " " << h;
      // At and above the class boundary of the 1e-9 test, FCL is within 1e-9 here too.
      if (theta >= kNearlyParallelSin) {
        EXPECT_LE(fcl_err, kTol) << theta << " " << h;
      }
      fcl_worst = std::max(fcl_worst, fcl_err);
    }
  }
  // FCL does exceed 1e-9 m on these: the reason the previous test's tolerance follows
  // fcl_error_bound. (If a future FCL fixes this, this expectation fails: then tighten it.)
  EXPECT_GT(fcl_worst, kTol);
  record("fcl_worst_error_m", fcl_worst);
}

TEST(CapsuleSphereDistanceVsFcl, AgreesOnNamedRegionsOfTheCapsule) {
  const Capsule cap{{0.2, -0.1, 0.4}, {0.9, 0.3, 1.1}, 0.05};
  const Vec3 axis = cap.b_m - cap.a_m;
  const Vec3 side = axis.cross(Vec3::UnitZ()).normalized();
  const Sphere beyond_a{cap.a_m - 0.3 * axis + 0.1 * side, 0.02};
  const Sphere barrel{cap.a_m + 0.4 * axis + 0.2 * side, 0.02};
  const Sphere beyond_b{cap.b_m + 0.3 * axis - 0.1 * side, 0.02};
  for (const Sphere& s : {beyond_a, barrel, beyond_b}) {
    EXPECT_NEAR(capsule_sphere_distance_m(cap, s), fcl_capsule_sphere(cap, s).distance, 1e-12);
  }
  EXPECT_LE((capsule_sphere_distance(cap, beyond_a).on_first_m - cap.a_m).norm(), 1e-15);
  EXPECT_LE((capsule_sphere_distance(cap, beyond_b).on_first_m - cap.b_m).norm(), 1e-15);
  EXPECT_GT(capsule_sphere_distance(cap, barrel).on_first_m.x(), cap.a_m.x());
}

}  // namespace
}  // namespace apfstar
