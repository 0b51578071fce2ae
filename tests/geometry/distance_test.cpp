// Distance kernels against an independent reference: brute-force minimisation of the
// parametrised distance |a0 + s (a1 - a0) - b0 - t (b1 - b0)| by a dense grid plus nested
// golden-section search (the distance is convex in (s, t), so the nested search is exact up to
// its bracket width), and against closed-form answers on named degenerate configurations.
#include "apfstar/geometry/distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "geometry/geometry_random.hpp"
#include "golden_section.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using test::log_uniform;
using test::nearly_parallel;
using test::random_unit;
using test::record;
using test::scaled;
using test::uniform_box;

constexpr double kTol = 1e-9;  // metres: the required agreement with the reference

// ---------------------------------------------------------------------------------------------
// Independent reference. Plain scalar arithmetic, no code shared with the library.

/// |p(s) - q(t)| for p(s) = a0 + s da, q(t) = b0 + t db.
struct PairDistance {
  double a0[3], da[3], b0[3], db[3];

  PairDistance(const Vec3& a0v, const Vec3& a1v, const Vec3& b0v, const Vec3& b1v) {
    for (int i = 0; i < 3; ++i) {
      a0[i] = a0v[i];
      da[i] = a1v[i] - a0v[i];
      b0[i] = b0v[i];
      db[i] = b1v[i] - b0v[i];
    }
  }
  double operator()(double s, double t) const {
    const double x = (a0[0] + s * da[0]) - (b0[0] + t * db[0]);
    const double y = (a0[1] + s * da[1]) - (b0[1] + t * db[1]);
    const double z = (a0[2] + s * da[2]) - (b0[2] + t * db[2]);
    return std::sqrt(x * x + y * y + z * z);
  }
};

/// Minimum of a convex function on [0, 1]: golden-section search (bracket shrinks by 0.618 per
/// step; 64 steps give 4e-14) plus both ends; returns the smallest value evaluated.
template <class F>
double golden_min(const F& f, double* argmin = nullptr) {
  return test::golden_section_min(f, 0.0, 1.0, 64, argmin);
}

/// Brute-force segment-segment distance: a 33 x 33 grid over (s, t) (an upper bound and a
/// sanity net), then nested golden-section search: min over s of (min over t). Both levels are
/// convex (partial minimisation of a convex function is convex).
double brute_segment_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  const PairDistance d(a0, a1, b0, b1);
  double best = std::numeric_limits<double>::infinity();
  constexpr int kGrid = 32;
  for (int i = 0; i <= kGrid; ++i) {
    for (int j = 0; j <= kGrid; ++j) {
      best = std::min(best, d(i / double(kGrid), j / double(kGrid)));
    }
  }
  const double nested = golden_min([&](double s) { return golden_min([&](double t) { return d(s, t); }); });
  return std::min(best, nested);
}

/// Brute-force point-segment distance: 1001-point grid plus golden-section search.
double brute_point_segment_distance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const PairDistance d(a, b, p, p);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 1000; ++i) best = std::min(best, d(i / 1000.0, 0.0));
  return std::min(best, golden_min([&](double s) { return d(s, 0.0); }));
}

// ---------------------------------------------------------------------------------------------
// Random configurations, biased towards the hard cases.

/// A unit vector at angle ~10^U(lo,hi) radians from u (and randomly flipped).

struct SegmentPair {
  Vec3 a0, a1, b0, b1;
  int kind;
};

constexpr int kKinds = 10;

/// Ten kinds: 0-2 general, 3 parallel, 4 collinear, 5 nearly parallel, 6 crossing,
/// 7 zero-length segment(s), 8 shared endpoint, 9 nearly parallel and nearly crossing.
SegmentPair random_segment_pair(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind_dist(0, kKinds - 1);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int kind = kind_dist(rng);
  const Vec3 origin = uniform_box(rng, 2.0);
  const double len1 = log_uniform(rng, -3.0, 0.3);
  const double len2 = log_uniform(rng, -3.0, 0.3);
  const Vec3 u1 = random_unit(rng);
  Vec3 u2 = random_unit(rng);
  SegmentPair p{};
  p.kind = kind;
  p.a0 = origin + uniform_box(rng, 0.5);
  p.a1 = p.a0 + len1 * u1;
  p.b0 = origin + uniform_box(rng, 0.5);
  switch (kind) {
    case 3:  // parallel or antiparallel, random offset
      u2 = std::bernoulli_distribution(0.5)(rng) ? u1 : Vec3(-u1);
      p.b0 = p.a0 + uniform_box(rng, 0.5 * len1 + 0.1);
      break;
    case 4:  // collinear: overlapping or disjoint
      u2 = std::bernoulli_distribution(0.5)(rng) ? u1 : Vec3(-u1);
      p.b0 = p.a0 + std::uniform_real_distribution<double>(-1.5, 2.5)(rng) * len1 * u1;
      break;
    case 5:  // nearly parallel
      u2 = nearly_parallel(rng, u1, -12.0, -1.0);
      p.b0 = p.a0 + uniform_box(rng, 0.5 * len1 + 0.1);
      break;
    case 6:
    case 9: {  // crossing at X (up to rounding); kind 9 nearly parallel as well
      if (kind == 9) u2 = nearly_parallel(rng, u1, -12.0, -2.0);
      const Vec3 x = p.a0 + u01(rng) * len1 * u1;
      p.b0 = x - u01(rng) * len2 * u2;
      // kind 9: sometimes lift the second segment slightly off the first
      if (kind == 9 && std::bernoulli_distribution(0.5)(rng)) {
        const Vec3 n = u1.cross(u2).normalized();
        p.b0 += log_uniform(rng, -12.0, -3.0) * n;
      }
      break;
    }
    case 8:  // shared endpoint
      p.b0 = std::bernoulli_distribution(0.5)(rng) ? p.a1 : p.a0;
      break;
    default:
      break;
  }
  p.b1 = p.b0 + len2 * u2;
  if (kind == 7) {
    const int which = std::uniform_int_distribution<int>(0, 2)(rng);
    if (which != 1) p.a1 = p.a0;
    if (which != 0) p.b1 = p.b0;
  }
  if (kind == 8 && std::bernoulli_distribution(0.5)(rng)) std::swap(p.b0, p.b1);
  return p;
}

std::string describe(const SegmentPair& p) {
  auto v = [](const Vec3& x) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.17g, %.17g, %.17g)", x.x(), x.y(), x.z());
    return std::string(buf);
  };
  return "kind " + std::to_string(p.kind) + ": a0=" + v(p.a0) + " a1=" + v(p.a1) + " b0=" + v(p.b0) + " b1=" + v(p.b1);
}

// ---------------------------------------------------------------------------------------------
// Random cases against brute force.

TEST(SegmentSegmentClosest, AgreesWithBruteForceOnRandomPairs) {
  std::mt19937_64 rng(20240611);
  const int n = scaled(100000);
  std::array<int, kKinds> per_kind{};
  int failures = 0;
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const SegmentPair p = random_segment_pair(rng);
    ++per_kind[static_cast<std::size_t>(p.kind)];
    const SegmentClosestPoints got = segment_segment_closest(p.a0, p.a1, p.b0, p.b1);
    const double ref = brute_segment_distance(p.a0, p.a1, p.b0, p.b1);
    const double err = std::abs(got.distance_m - ref);
    worst = std::max(worst, err);
    // The parameters, points and distance must be mutually consistent.
    const bool consistent = got.s >= 0.0 && got.s <= 1.0 && got.t >= 0.0 && got.t <= 1.0 &&
                            (got.on_first_m - (p.a0 + got.s * (p.a1 - p.a0))).norm() <= 1e-12 &&
                            (got.on_second_m - (p.b0 + got.t * (p.b1 - p.b0))).norm() <= 1e-12 &&
                            std::abs((got.on_first_m - got.on_second_m).norm() - got.distance_m) <= 1e-12;
    const double value_only = segment_segment_distance(p.a0, p.a1, p.b0, p.b1);
    if (!(err <= kTol) || !consistent || !(std::abs(value_only - got.distance_m) <= 1e-14)) {
      if (++failures <= 10) {
        ADD_FAILURE() << describe(p) << "\n  ours " << got.distance_m << " (s=" << got.s << ", t=" << got.t
                      << ") brute force " << ref << " value-only " << value_only << " consistent " << consistent;
      }
    }
  }
  EXPECT_EQ(failures, 0);
  for (int k = 0; k < kKinds; ++k) EXPECT_GT(per_kind[static_cast<std::size_t>(k)], 0) << k;
  record("worst_error_m", worst);
}

TEST(SegmentSegmentClosest, IsSymmetricInItsArguments) {
  std::mt19937_64 rng(7);
  const int n = scaled(20000);
  for (int i = 0; i < n; ++i) {
    const SegmentPair p = random_segment_pair(rng);
    const double d = segment_segment_closest(p.a0, p.a1, p.b0, p.b1).distance_m;
    ASSERT_NEAR(segment_segment_closest(p.b0, p.b1, p.a0, p.a1).distance_m, d, 1e-12) << describe(p);
    ASSERT_NEAR(segment_segment_closest(p.a1, p.a0, p.b1, p.b0).distance_m, d, 1e-12) << describe(p);
  }
}

TEST(CapsuleSphereDistance, AgreesWithBruteForceOnRandomPairs) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> radius(0.0, 0.3);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<int> kind_dist(0, 5);
  const int n = scaled(100000);
  int failures = 0;
  for (int i = 0; i < n; ++i) {
    const SegmentPair seg = random_segment_pair(rng);
    Capsule cap{seg.a0, seg.a1, radius(rng)};
    const Vec3 axis = cap.b_m - cap.a_m;
    Vec3 centre;
    switch (kind_dist(rng)) {
      case 0:  // on the axis line (inside, or beyond either end)
        centre = cap.a_m + std::uniform_real_distribution<double>(-1.0, 2.0)(rng) * axis;
        break;
      case 1:  // exactly at an end point
        centre = std::bernoulli_distribution(0.5)(rng) ? cap.a_m : cap.b_m;
        break;
      case 2:  // near an end point
        centre = cap.b_m + log_uniform(rng, -9.0, -1.0) * random_unit(rng);
        break;
      case 3:  // near the axis, any region
        centre = cap.a_m + u01(rng) * axis + log_uniform(rng, -9.0, 0.0) * random_unit(rng);
        break;
      default:
        centre = seg.b0;
        break;
    }
    const Sphere sph{centre, radius(rng)};
    const double ref = brute_point_segment_distance(cap.a_m, cap.b_m, centre) - cap.radius_m - sph.radius_m;
    const SurfaceDistance got = capsule_sphere_distance(cap, sph);
    const double fast = capsule_sphere_distance_m(cap, sph);
    const double u = closest_parameter_on_segment(cap.a_m, cap.b_m, centre);
    const bool consistent =
        got.on_second_m == centre && u >= 0.0 && u <= 1.0 && (got.on_first_m - (cap.a_m + u * axis)).norm() <= 1e-12 &&
        std::abs((got.on_first_m - centre).norm() - cap.radius_m - sph.radius_m - got.distance_m) <= 1e-12;
    if (!(std::abs(got.distance_m - ref) <= kTol) || !(std::abs(fast - got.distance_m) <= 1e-14) || !consistent) {
      if (++failures <= 10) {
        ADD_FAILURE() << describe(seg) << " centre " << centre.transpose() << "\n  ours " << got.distance_m << " fast "
                      << fast << " brute force " << ref;
      }
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(CapsuleSphereAxis2, EqualsTheOneByOneDistanceBitForBitOnRandomBatches) {
  // The vectorized kernel of the pair loop against capsule_sphere_distance_m, exactly: batches of
  // 1-40 spheres (the vector body and its remainder), from every region of random capsules,
  // zero-length ones included, and a start offset into the columns.
  std::mt19937_64 rng(314);
  std::uniform_real_distribution<double> radius(0.0, 0.3), along(-1.0, 2.0);
  std::uniform_int_distribution<int> count_dist(1, 40), kind_dist(0, 3);
  const int batches = scaled(10000);
  int compared = 0, failures = 0;
  for (int b = 0; b < batches; ++b) {
    const SegmentPair seg = random_segment_pair(rng);
    const Capsule cap{seg.a0, std::bernoulli_distribution(0.1)(rng) ? seg.a0 : seg.a1, radius(rng)};
    const Vec3 axis = cap.b_m - cap.a_m;
    const int first = std::uniform_int_distribution<int>(0, 3)(rng), count = count_dist(rng);
    std::vector<Sphere> spheres;
    for (int k = 0; k < first + count; ++k) {
      Vec3 centre;
      switch (kind_dist(rng)) {
        case 0:
          centre = cap.a_m + along(rng) * axis;
          break;  // on the axis line
        case 1:
          centre = std::bernoulli_distribution(0.5)(rng) ? cap.a_m : cap.b_m;
          break;
        case 2:
          centre = cap.a_m + along(rng) * axis + log_uniform(rng, -9.0, 0.0) * random_unit(rng);
          break;
        default:
          centre = uniform_box(rng, 2.0);
          break;
      }
      spheres.push_back({centre, radius(rng)});
    }
    const SphereColumns columns(spheres);
    std::vector<double> axis2(count);
    capsule_sphere_axis2_m2(CapsuleAxis(cap, axis, axis.squaredNorm()), columns, first, count, axis2.data());
    for (int k = 0; k < count; ++k) {
      const Sphere& s = spheres[first + k];
      const double got = std::sqrt(axis2[k]) - cap.radius_m - s.radius_m;
      ++compared;
      if (!(got == capsule_sphere_distance_m(cap, s)) && ++failures <= 10) {
        ADD_FAILURE() << describe(seg) << " centre " << s.center_m.transpose() << ": batch " << got << ", one by one "
                      << capsule_sphere_distance_m(cap, s);
      }
    }
  }
  EXPECT_EQ(failures, 0) << "of " << compared;
}

TEST(CapsuleCapsuleDistance, AgreesWithBruteForceOnRandomPairs) {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> radius(0.0, 0.3);
  const int n = scaled(100000);
  int failures = 0;
  for (int i = 0; i < n; ++i) {
    const SegmentPair p = random_segment_pair(rng);
    const Capsule c1{p.a0, p.a1, radius(rng)};
    const Capsule c2{p.b0, p.b1, radius(rng)};
    const double ref = brute_segment_distance(p.a0, p.a1, p.b0, p.b1) - c1.radius_m - c2.radius_m;
    const SurfaceDistance got = capsule_capsule_distance(c1, c2);
    const double fast = capsule_capsule_distance_m(c1, c2);
    const bool consistent =
        std::abs((got.on_first_m - got.on_second_m).norm() - c1.radius_m - c2.radius_m - got.distance_m) <= 1e-12 &&
        point_segment_distance(c1.a_m, c1.b_m, got.on_first_m) <= 1e-12 &&
        point_segment_distance(c2.a_m, c2.b_m, got.on_second_m) <= 1e-12;
    if (!(std::abs(got.distance_m - ref) <= kTol) || !(std::abs(fast - got.distance_m) <= 1e-14) || !consistent) {
      if (++failures <= 10) {
        ADD_FAILURE() << describe(p) << "\n  ours " << got.distance_m << " fast " << fast << " brute force " << ref;
      }
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(ClosestParameterOnSegment, AgreesWithBruteForceOnRandomPoints) {
  std::mt19937_64 rng(5);
  const int n = scaled(20000);
  for (int i = 0; i < n; ++i) {
    const SegmentPair p = random_segment_pair(rng);
    const double u = closest_parameter_on_segment(p.a0, p.a1, p.b0);
    ASSERT_GE(u, 0.0);
    ASSERT_LE(u, 1.0);
    const double d = (p.a0 + u * (p.a1 - p.a0) - p.b0).norm();
    ASSERT_NEAR(d, brute_point_segment_distance(p.a0, p.a1, p.b0), kTol) << describe(p);
  }
}

// ---------------------------------------------------------------------------------------------
// Reference self-check: the brute force itself must find known minima (else the random tests
// above could pass vacuously).

TEST(DistanceBruteForceReference, FindsKnownMinimaIncludingInteriorAndCornerOnes) {
  // Skew, interior optimum: x-axis segment vs y-direction segment one metre above it.
  EXPECT_NEAR(brute_segment_distance({-1, 0, 0}, {1, 0, 0}, {0.3, -1, 1}, {0.3, 1, 1}), 1.0, 1e-12);
  // Corner optimum.
  EXPECT_NEAR(brute_segment_distance({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 1, 0}), 1.0, 1e-12);
  // A long narrow valley: nearly parallel, crossing in the middle.
  const double tn = std::tan(1e-7);
  EXPECT_NEAR(brute_segment_distance({0, 0, 0}, {1, 0, 0}, {0, -0.5 * tn, 2e-3}, {1, 0.5 * tn, 2e-3}), 2e-3, 1e-12);
  EXPECT_NEAR(brute_point_segment_distance({0, 0, 0}, {2, 0, 0}, {0.7, 3, 4}), 5.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Named degenerate configurations with closed-form answers.

TEST(SegmentSegmentClosest, ParallelOverlappingSegmentsAreTheirOffsetApart) {
  const auto r = segment_segment_closest({0, 0, 0}, {2, 0, 0}, {1, 0.5, 0}, {3, 0.5, 0});
  EXPECT_DOUBLE_EQ(r.distance_m, 0.5);
  // Any pair on the overlap [1, 2] is a valid answer; it must be a perpendicular pair in it.
  EXPECT_GE(r.on_first_m.x(), 1.0 - 1e-15);
  EXPECT_LE(r.on_first_m.x(), 2.0 + 1e-15);
  EXPECT_NEAR(r.on_second_m.x(), r.on_first_m.x(), 1e-15);
}

TEST(SegmentSegmentClosest, AntiparallelOverlappingSegmentsAreTheirOffsetApart) {
  const auto r = segment_segment_closest({0, 0, 0}, {2, 0, 0}, {3, 0, 0.25}, {1, 0, 0.25});
  EXPECT_DOUBLE_EQ(r.distance_m, 0.25);
  EXPECT_NEAR(r.on_second_m.x(), r.on_first_m.x(), 1e-15);
}

TEST(SegmentSegmentClosest, ParallelDisjointSegmentsMeetAtTheNearestEndpoints) {
  const auto r = segment_segment_closest({0, 0, 0}, {1, 0, 0}, {3, 4, 0}, {5, 4, 0});
  EXPECT_DOUBLE_EQ(r.distance_m, std::sqrt(4.0 + 16.0));
  EXPECT_EQ(r.s, 1.0);
  EXPECT_EQ(r.t, 0.0);
  const auto q = segment_segment_closest({0, 0, 0}, {1, 0, 0}, {5, 4, 0}, {3, 4, 0});
  EXPECT_DOUBLE_EQ(q.distance_m, std::sqrt(20.0));
  EXPECT_EQ(q.t, 1.0);
}

TEST(SegmentSegmentClosest, CollinearOverlappingSegmentsTouch) {
  const auto r = segment_segment_closest({0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {5, 0, 0});
  EXPECT_EQ(r.distance_m, 0.0);
  const auto inside = segment_segment_closest({0, 1, 1}, {4, 1, 1}, {3, 1, 1}, {1, 1, 1});
  EXPECT_EQ(inside.distance_m, 0.0);
}

TEST(SegmentSegmentClosest, CollinearDisjointSegmentsAreTheGapApart) {
  const auto r = segment_segment_closest({0, 0, 0}, {1, 0, 0}, {1.5, 0, 0}, {3, 0, 0});
  EXPECT_DOUBLE_EQ(r.distance_m, 0.5);
  EXPECT_EQ(r.s, 1.0);
  EXPECT_EQ(r.t, 0.0);
  const auto flipped = segment_segment_closest({0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {1.5, 0, 0});
  EXPECT_DOUBLE_EQ(flipped.distance_m, 0.5);
  EXPECT_EQ(flipped.t, 1.0);
}

TEST(SegmentSegmentClosest, CrossingSegmentsHaveDistanceZeroAtTheCrossing) {
  const auto r = segment_segment_closest({-1, 0, 0}, {1, 0, 0}, {0.5, -2, 0}, {0.5, 2, 0});
  EXPECT_EQ(r.distance_m, 0.0);
  EXPECT_DOUBLE_EQ(r.s, 0.75);
  EXPECT_DOUBLE_EQ(r.t, 0.5);
  EXPECT_TRUE(r.on_first_m.isApprox(Vec3(0.5, 0, 0)));
}

TEST(SegmentSegmentClosest, SkewSegmentsMeetAtInteriorPointsOnTheCommonNormal) {
  const auto r = segment_segment_closest({-1, 0, 0}, {1, 0, 0}, {0.25, -1, 2}, {0.25, 3, 2});
  EXPECT_DOUBLE_EQ(r.distance_m, 2.0);
  EXPECT_DOUBLE_EQ(r.s, 0.625);
  EXPECT_DOUBLE_EQ(r.t, 0.25);
}

TEST(SegmentSegmentClosest, SegmentsTouchingEndToEndAtAnAngleHaveDistanceZero) {
  const auto r = segment_segment_closest({0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 1});
  EXPECT_EQ(r.distance_m, 0.0);
  EXPECT_EQ(r.s, 1.0);
  EXPECT_EQ(r.t, 0.0);
}

TEST(SegmentSegmentClosest, TwoZeroLengthSegmentsArePointToPoint) {
  const auto r = segment_segment_closest({1, 2, 3}, {1, 2, 3}, {4, 6, 3}, {4, 6, 3});
  EXPECT_EQ(r.distance_m, 5.0);
  EXPECT_EQ(r.s, 0.0);
  EXPECT_EQ(r.t, 0.0);
  const auto same = segment_segment_closest({1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3});
  EXPECT_EQ(same.distance_m, 0.0);
}

TEST(SegmentSegmentClosest, ZeroLengthFirstSegmentIsAPointToSegmentQuery) {
  const auto r = segment_segment_closest({0.5, 1, 0}, {0.5, 1, 0}, {0, 0, 0}, {2, 0, 0});
  EXPECT_DOUBLE_EQ(r.distance_m, 1.0);
  EXPECT_EQ(r.s, 0.0);
  EXPECT_DOUBLE_EQ(r.t, 0.25);
  const auto beyond = segment_segment_closest({-3, 4, 0}, {-3, 4, 0}, {0, 0, 0}, {2, 0, 0});
  EXPECT_DOUBLE_EQ(beyond.distance_m, 5.0);
  EXPECT_EQ(beyond.t, 0.0);
}

TEST(SegmentSegmentClosest, ZeroLengthSecondSegmentIsAPointToSegmentQuery) {
  const auto r = segment_segment_closest({0, 0, 0}, {2, 0, 0}, {1.5, 0, 2}, {1.5, 0, 2});
  EXPECT_DOUBLE_EQ(r.distance_m, 2.0);
  EXPECT_DOUBLE_EQ(r.s, 0.75);
  EXPECT_EQ(r.t, 0.0);
  const auto beyond = segment_segment_closest({0, 0, 0}, {2, 0, 0}, {5, 4, 0}, {5, 4, 0});
  EXPECT_DOUBLE_EQ(beyond.distance_m, 5.0);
  EXPECT_EQ(beyond.s, 1.0);
}

TEST(SegmentSegmentClosest, NearlyParallelCrossingSegmentsKeepFullAccuracy) {
  // Segment 2 lies in the plane z = h and crosses above segment 1 at x = 0.5 at angle theta:
  // the exact distance is h for every theta. The textbook dot-product solve of the normal
  // equations loses ~sqrt(eps) here at theta ~ 1e-8; the cross-product solve does not.
  for (double theta : {1e-2, 1e-4, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-12, 1e-14, 0.0}) {
    for (double h : {0.0, 1e-12, 1e-9, 1e-6, 1e-3}) {
      const double tn = std::tan(theta);
      const Vec3 b0(0, -0.5 * tn, h);
      const Vec3 b1(1, 0.5 * tn, h);
      const auto r = segment_segment_closest({0, 0, 0}, {1, 0, 0}, b0, b1);
      EXPECT_NEAR(r.distance_m, h, 1e-15) << "theta " << theta << " h " << h;
      EXPECT_NEAR(segment_segment_distance({0, 0, 0}, {1, 0, 0}, b0, b1), h, 1e-15);
    }
  }
}

TEST(SegmentSegmentClosest, PathologicalInputsNeverProduceNaN) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double small = 1e-160;  // squares underflow to zero
  const std::array<std::array<Vec3, 4>, 7> cases = {{
      {Vec3(0, 0, 0), Vec3(tiny, 0, 0), Vec3(0, 1, 0), Vec3(tiny, 1, tiny)},
      {Vec3(0, 0, 0), Vec3(small, 0, 0), Vec3(0, small, 0), Vec3(small, small, 0)},
      {Vec3(0, 0, 0), Vec3(small, small, 0), Vec3(1, 1, 1), Vec3(1, 1, 1)},
      {Vec3(1e70, 0, 0), Vec3(-1e70, 0, 0), Vec3(0, 1e70, 1), Vec3(0, -1e70, 1)},
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)},
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0)},
      {Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(2, 2, 2)},
  }};
  for (const auto& c : cases) {
    const auto r = segment_segment_closest(c[0], c[1], c[2], c[3]);
    EXPECT_TRUE(std::isfinite(r.distance_m) && std::isfinite(r.s) && std::isfinite(r.t))
        << c[0].transpose() << " | " << c[1].transpose() << " | " << c[2].transpose() << " | " << c[3].transpose();
    EXPECT_TRUE(r.on_first_m.allFinite() && r.on_second_m.allFinite());
    EXPECT_GE(r.s, 0.0);
    EXPECT_LE(r.s, 1.0);
    EXPECT_GE(r.t, 0.0);
    EXPECT_LE(r.t, 1.0);
  }
  EXPECT_EQ(segment_segment_closest(cases[4][0], cases[4][1], cases[4][2], cases[4][3]).distance_m, 0.0);
}

TEST(ClosestParameterOnSegment, ZeroLengthSegmentGivesZero) {
  EXPECT_EQ(closest_parameter_on_segment({1, 1, 1}, {1, 1, 1}, {5, -2, 0}), 0.0);
  EXPECT_EQ(closest_parameter_on_segment({1, 1, 1}, {1, 1, 1}, {1, 1, 1}), 0.0);
}

TEST(ClosestParameterOnSegment, ClampsToTheEndsAndIsLinearInBetween) {
  EXPECT_EQ(closest_parameter_on_segment({0, 0, 0}, {4, 0, 0}, {-1, 3, 0}), 0.0);
  EXPECT_EQ(closest_parameter_on_segment({0, 0, 0}, {4, 0, 0}, {9, 3, 0}), 1.0);
  EXPECT_DOUBLE_EQ(closest_parameter_on_segment({0, 0, 0}, {4, 0, 0}, {1, 3, -7}), 0.25);
  EXPECT_DOUBLE_EQ(closest_parameter_on_segment({4, 0, 0}, {0, 0, 0}, {1, 3, -7}), 0.75);
}

// --- capsule / sphere ---

TEST(CapsuleSphereDistance, SphereTouchingTheBarrelGivesZero) {
  const Capsule cap{{0, 0, 0}, {0, 0, 2}, 0.5};
  const SurfaceDistance d = capsule_sphere_distance(cap, Sphere{{0.75, 0, 1.5}, 0.25});
  EXPECT_NEAR(d.distance_m, 0.0, 1e-15);
  EXPECT_TRUE(d.on_first_m.isApprox(Vec3(0, 0, 1.5)));
  EXPECT_EQ(d.on_second_m, Vec3(0.75, 0, 1.5));
}

TEST(CapsuleSphereDistance, SphereTouchingEitherCapGivesZero) {
  const Capsule cap{{0, 0, 0}, {0, 0, 2}, 0.5};
  EXPECT_NEAR(capsule_sphere_distance_m(cap, Sphere{{0, 0, -1}, 0.5}), 0.0, 1e-15);
  EXPECT_NEAR(capsule_sphere_distance_m(cap, Sphere{{0, 0.6, 2.8}, 0.5}), 0.0, 1e-15);
}

TEST(CapsuleSphereDistance, SphereCentreInsideTheCapsuleGivesNegativeDistance) {
  const Capsule cap{{0, 0, 0}, {0, 0, 2}, 0.5};
  // Centre 0.2 from the axis: penetration = 0.5 + 0.1 - 0.2.
  const SurfaceDistance d = capsule_sphere_distance(cap, Sphere{{0.2, 0, 1}, 0.1});
  EXPECT_NEAR(d.distance_m, -0.4, 1e-15);
  EXPECT_LT(d.distance_m, 0.0);
  // Centre on the axis: both radii.
  EXPECT_NEAR(capsule_sphere_distance_m(cap, Sphere{{0, 0, 0.3}, 0.1}), -0.6, 1e-15);
  // Centre inside cap B (a point sphere), measured from end point B.
  EXPECT_NEAR(capsule_sphere_distance_m(cap, Sphere{{0, 0.3, 2.2}, 0.0}), std::sqrt(0.13) - 0.5, 1e-15);
  // Centre inside cap A.
  EXPECT_NEAR(capsule_sphere_distance_m(cap, Sphere{{0, 0, -0.1}, 0.05}), 0.1 - 0.55, 1e-15);
}

TEST(CapsuleSphereDistance, SphereBeyondEndAIsMeasuredFromEndpointA) {
  const Capsule cap{{1, 1, 1}, {3, 1, 1}, 0.25};
  const SurfaceDistance d = capsule_sphere_distance(cap, Sphere{{-2, 5, 1}, 0.75});
  EXPECT_DOUBLE_EQ(d.distance_m, 5.0 - 1.0);
  EXPECT_EQ(d.on_first_m, cap.a_m);
}

TEST(CapsuleSphereDistance, SphereBesideTheBarrelIsMeasuredPerpendicularToTheAxis) {
  const Capsule cap{{1, 1, 1}, {3, 1, 1}, 0.25};
  const SurfaceDistance d = capsule_sphere_distance(cap, Sphere{{2.5, 4, 5}, 0.75});
  EXPECT_DOUBLE_EQ(d.distance_m, 5.0 - 1.0);
  EXPECT_TRUE(d.on_first_m.isApprox(Vec3(2.5, 1, 1)));
}

TEST(CapsuleSphereDistance, SphereBeyondEndBIsMeasuredFromEndpointB) {
  const Capsule cap{{1, 1, 1}, {3, 1, 1}, 0.25};
  const SurfaceDistance d = capsule_sphere_distance(cap, Sphere{{6, 1, 5}, 0.75});
  EXPECT_DOUBLE_EQ(d.distance_m, 5.0 - 1.0);
  EXPECT_EQ(d.on_first_m, cap.b_m);
}

TEST(CapsuleSphereDistance, ZeroLengthCapsuleIsASphere) {
  const Capsule cap{{1, 2, 3}, {1, 2, 3}, 0.5};
  EXPECT_DOUBLE_EQ(capsule_sphere_distance_m(cap, Sphere{{4, 6, 3}, 1.5}), 3.0);
  EXPECT_EQ(capsule_sphere_distance(cap, Sphere{{4, 6, 3}, 1.5}).on_first_m, cap.a_m);
}

TEST(CapsuleCapsuleDistance, ParallelCapsulesAreAxisGapMinusRadiiApart) {
  const Capsule c1{{0, 0, 0}, {2, 0, 0}, 0.1};
  const Capsule c2{{1, 1, 0}, {3, 1, 0}, 0.2};
  EXPECT_DOUBLE_EQ(capsule_capsule_distance_m(c1, c2), 0.7);
  const SurfaceDistance d = capsule_capsule_distance(c1, c2);
  EXPECT_DOUBLE_EQ(d.distance_m, 0.7);
  EXPECT_NEAR((d.on_first_m - d.on_second_m).norm(), 1.0, 1e-15);
}

TEST(CapsuleCapsuleDistance, TouchingCapsulesGiveZero) {
  const Capsule c1{{0, 0, 0}, {2, 0, 0}, 0.25};
  const Capsule c2{{1, -1, 0.5}, {1, 1, 0.5}, 0.25};
  EXPECT_NEAR(capsule_capsule_distance_m(c1, c2), 0.0, 1e-15);
  const Capsule end_to_end{{2.5, 0, 0}, {4, 0, 0}, 0.25};
  EXPECT_NEAR(capsule_capsule_distance_m(c1, end_to_end), 0.0, 1e-15);
}

TEST(CapsuleCapsuleDistance, CrossingAxesGiveMinusBothRadii) {
  const Capsule c1{{-1, 0, 0}, {1, 0, 0}, 0.25};
  const Capsule c2{{0, -1, 0}, {0, 1, 0}, 0.5};
  const SurfaceDistance d = capsule_capsule_distance(c1, c2);
  EXPECT_EQ(d.distance_m, -0.75);
  EXPECT_TRUE(d.on_first_m.isZero());
  EXPECT_TRUE(d.on_second_m.isZero());
}

TEST(CapsuleCapsuleDistance, OverlappingCapsulesGiveTheirPenetrationDepth) {
  const Capsule c1{{0, 0, 0}, {0, 0, 1}, 0.3};
  const Capsule c2{{0.4, -1, 0.5}, {0.4, 1, 0.5}, 0.2};
  EXPECT_NEAR(capsule_capsule_distance_m(c1, c2), 0.4 - 0.5, 1e-15);
}

}  // namespace
}  // namespace apfstar
