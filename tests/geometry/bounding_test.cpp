// Bounding spheres: the box sphere (the paper's Eq. 3, corrected) and Welzl's minimal enclosing
// sphere against brute force over every sphere defined by 1, 2, 3 or 4 of the points.
#include "apfstar/geometry/bounding.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "geometry/geometry_random.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using test::random_unit;
using test::scaled;
using test::uniform_box;

constexpr double kTol = 1e-9;  // metres

/// Largest distance from the sphere's centre to a point minus its radius (<= 0: all inside).
double worst_excess(const Sphere& s, const std::vector<Vec3>& pts) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const Vec3& p : pts) worst = std::max(worst, (p - s.center_m).norm() - s.radius_m);
  return worst;
}

// ---------------------------------------------------------------------------------------------
// Independent reference: the minimal enclosing sphere is the smallest sphere circumscribing
// some affinely independent subset of at most 4 points (in the subset's affine hull) that
// contains all points. Enumerate every such subset; the circumscribed spheres are obtained by
// Eigen linear solves, not by the library's closed forms.

std::optional<Sphere> circumscribed(const std::vector<const Vec3*>& support) {
  const Vec3& p = *support[0];
  const auto k = static_cast<Eigen::Index>(support.size() - 1);
  if (k == 0) return Sphere{p, 0.0};
  // Centre c = p + sum_i x_i v_i with v_i = q_i - p, |c - q_i| = |c - p|:
  // sum_j (v_i . v_j) x_j = |v_i|^2 / 2, a Gram system (singular iff affinely dependent).
  Eigen::MatrixXd v(3, k);
  for (Eigen::Index i = 0; i < k; ++i) v.col(i) = *support[static_cast<std::size_t>(i + 1)] - p;
  const Eigen::MatrixXd gram = v.transpose() * v;
  Eigen::VectorXd rhs(k);
  for (Eigen::Index i = 0; i < k; ++i) rhs(i) = 0.5 * gram(i, i);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(gram);
  // Reject (nearly) affinely dependent subsets: their circumsphere is not a candidate.
  const double scale = gram.diagonal().maxCoeff();
  if (!(scale > 0.0)) return std::nullopt;
  if (std::abs(lu.determinant()) <= 1e-20 * std::pow(scale, static_cast<double>(k))) {
    return std::nullopt;
  }
  const Vec3 c = p + v * lu.solve(rhs);
  return Sphere{c, (c - p).norm()};
}

Sphere brute_force_minimal_sphere(const std::vector<Vec3>& pts) {
  const std::size_t n = pts.size();
  Sphere best{Vec3::Zero(), std::numeric_limits<double>::infinity()};
  auto consider = [&](const std::vector<const Vec3*>& support) {
    const std::optional<Sphere> s = circumscribed(support);
    if (!s || s->radius_m >= best.radius_m) return;
    for (const Vec3& q : pts) {
      if ((q - s->center_m).norm() > s->radius_m * (1.0 + 1e-12) + 1e-12) return;
    }
    best = *s;
  };
  for (std::size_t i = 0; i < n; ++i) {
    consider({&pts[i]});
    for (std::size_t j = i + 1; j < n; ++j) {
      consider({&pts[i], &pts[j]});
      for (std::size_t k = j + 1; k < n; ++k) {
        consider({&pts[i], &pts[j], &pts[k]});
        for (std::size_t l = k + 1; l < n; ++l) consider({&pts[i], &pts[j], &pts[k], &pts[l]});
      }
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Random point sets of several shapes.

/// Kinds: 0 uniform cube, 1 gaussian, 2 on a sphere, 3 coplanar, 4 collinear, 5 integer grid
/// (duplicates and exact co-circularities), 6 two clusters, 7 duplicates of a few points.
std::vector<Vec3> random_point_set(std::mt19937_64& rng, int n, int kind) {
  const Vec3 origin = uniform_box(rng, 5.0);
  const Vec3 e1 = random_unit(rng);
  const Vec3 e2 = e1.cross(random_unit(rng)).normalized();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_int_distribution<int> grid(-2, 2);
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    switch (kind) {
      case 0:
        pts.push_back(origin + uniform_box(rng, 1.0));
        break;
      case 1:
        pts.emplace_back(origin + Vec3(g(rng), g(rng), 0.1 * g(rng)));
        break;
      case 2:
        pts.push_back(origin + 0.7 * random_unit(rng));
        break;
      case 3:
        pts.push_back(origin + u(rng) * e1 + u(rng) * e2);
        break;
      case 4:
        pts.push_back(origin + u(rng) * e1);
        break;
      case 5:
        pts.emplace_back(grid(rng), grid(rng), grid(rng));
        break;
      case 6:
        pts.push_back(origin + (i % 2 == 0 ? 1.0 : -1.0) * e1 + 1e-3 * uniform_box(rng, 1.0));
        break;
      default: {
        const int m = std::max(1, n / 3);
        if (i < m)
          pts.push_back(origin + uniform_box(rng, 1.0));
        else
          pts.push_back(pts[static_cast<std::size_t>(std::uniform_int_distribution<int>(0, m - 1)(rng))]);
        break;
      }
    }
  }
  return pts;
}

// ---------------------------------------------------------------------------------------------
// Box spheres.

std::array<Vec3, 8> corners(const Box& b) {
  std::array<Vec3, 8> c;
  for (int i = 0; i < 8; ++i) {
    c[static_cast<std::size_t>(i)] = Vec3((i & 1) ? b.max_m.x() : b.min_m.x(), (i & 2) ? b.max_m.y() : b.min_m.y(),
                                          (i & 4) ? b.max_m.z() : b.min_m.z());
  }
  return c;
}

TEST(BoundingSphereOfBox, ContainsAllCornersWithRadiusExactlyHalfTheDiagonal) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> size(0.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    // Near the origin and far from it (up to 1 km away).
    const Vec3 lo = uniform_box(rng, i % 2 == 0 ? 1.0 : 1000.0);
    const Box box{lo, lo + Vec3(size(rng), size(rng), size(rng))};
    const Sphere s = bounding_sphere(box);
    const double dx = box.max_m.x() - box.min_m.x();
    const double dy = box.max_m.y() - box.min_m.y();
    const double dz = box.max_m.z() - box.min_m.z();
    EXPECT_DOUBLE_EQ(s.radius_m, 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz));
    EXPECT_LE((s.center_m - 0.5 * (box.min_m + box.max_m)).norm(), 1e-15 * (1.0 + lo.norm()));
    for (const Vec3& c : corners(box)) {
      // Every corner is inside, and on the sphere (so no smaller sphere about this centre).
      EXPECT_NEAR((c - s.center_m).norm(), s.radius_m, 1e-12 * (1.0 + lo.norm()));
    }
  }
}

TEST(BoundingSphereOfBox, IsTheMinimalEnclosingSphereOfTheCorners) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> size(0.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3 lo = uniform_box(rng, 10.0);
    const Box box{lo, lo + Vec3(size(rng), size(rng), size(rng))};
    const auto c = corners(box);
    const Sphere welzl = minimal_enclosing_sphere(std::span<const Vec3>(c.data(), c.size()));
    const Sphere s = bounding_sphere(box);
    EXPECT_NEAR(welzl.radius_m, s.radius_m, kTol);
    EXPECT_LE((welzl.center_m - s.center_m).norm(), 1e-6);
  }
}

TEST(BoundingSphereOfBox, PrintedEq3WithMaxPlusMinWouldBeWrongFarFromTheOrigin) {
  // The paper prints r = |max + min| / 2; the half diagonal is |max - min| / 2.
  auto printed_radius = [](const Box& b) { return 0.5 * (b.max_m + b.min_m).norm(); };
  const Box far{{10.0, 20.0, 30.0}, {11.0, 20.5, 31.0}};
  const Sphere s = bounding_sphere(far);
  EXPECT_DOUBLE_EQ(s.radius_m, 0.75);  // 0.5 * sqrt(1 + 0.25 + 1)
  // The printed formula gives the distance of the box centre from the world origin: ~50x too
  // large here, so every clearance against it would be wildly pessimistic.
  EXPECT_GT(printed_radius(far), 50.0 * s.radius_m);
  // And for a box centred at the origin it gives 0: a sphere that contains none of the corners.
  const Box centred{{-1.0, -2.0, -0.5}, {1.0, 2.0, 0.5}};
  EXPECT_EQ(printed_radius(centred), 0.0);
  for (const Vec3& c : corners(centred)) {
    EXPECT_GT((c - bounding_sphere(centred).center_m).norm(), printed_radius(centred));
    EXPECT_NEAR((c - bounding_sphere(centred).center_m).norm(), bounding_sphere(centred).radius_m, 1e-15);
  }
}

TEST(BoundingSphereOfBox, DegenerateBoxesGiveTheirHalfDiagonal) {
  EXPECT_EQ(bounding_sphere(Box{{1, 2, 3}, {1, 2, 3}}).radius_m, 0.0);
  EXPECT_EQ(bounding_sphere(Box{{1, 2, 3}, {1, 2, 3}}).center_m, Vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(bounding_sphere(Box{{0, 0, 0}, {3, 4, 0}}).radius_m, 2.5);  // flat
  EXPECT_DOUBLE_EQ(bounding_sphere(Box{{0, 0, 0}, {0, 0, 7}}).radius_m, 3.5);  // a segment
}

// ---------------------------------------------------------------------------------------------
// Minimal enclosing sphere.

Sphere mes(const std::vector<Vec3>& pts) { return minimal_enclosing_sphere(pts); }

TEST(MinimalEnclosingSphere, ThrowsOnEmptyInput) {
  EXPECT_THROW((void)minimal_enclosing_sphere(std::span<const Vec3>{}), std::invalid_argument);
}

TEST(MinimalEnclosingSphere, ThrowsOnANonFiniteCoordinate) {
  const std::vector<Vec3> pts = {{0, 0, 0}, {1, std::numeric_limits<double>::quiet_NaN(), 0}};
  EXPECT_THROW((void)mes(pts), std::invalid_argument);
  const std::vector<Vec3> inf = {{0, 0, std::numeric_limits<double>::infinity()}};
  EXPECT_THROW((void)mes(inf), std::invalid_argument);
}

TEST(MinimalEnclosingSphere, OnePointGivesRadiusZeroAtThePoint) {
  const Sphere s = mes({{1.5, -2, 7}});
  EXPECT_EQ(s.radius_m, 0.0);
  EXPECT_EQ(s.center_m, Vec3(1.5, -2, 7));
}

TEST(MinimalEnclosingSphere, TwoPointsGiveTheSphereOnTheirDiameter) {
  const Sphere s = mes({{0, 0, 0}, {2, 4, 4}});
  EXPECT_DOUBLE_EQ(s.radius_m, 3.0);
  EXPECT_TRUE(s.center_m.isApprox(Vec3(1, 2, 2)));
}

TEST(MinimalEnclosingSphere, DuplicatePointsAreHarmless) {
  std::vector<Vec3> same(1000, Vec3(3, 1, 4));
  const Sphere s = mes(same);
  EXPECT_EQ(s.radius_m, 0.0);
  EXPECT_EQ(s.center_m, Vec3(3, 1, 4));
  // Many copies of a triangle's corners: the triangle's circumcircle (an acute triangle).
  std::vector<Vec3> tri;
  for (int i = 0; i < 500; ++i) {
    tri.emplace_back(0, 0, 0);
    tri.emplace_back(2, 0, 0);
    tri.emplace_back(1, 1.5, 0);
  }
  const Sphere t = mes(tri);
  // Circumcentre (1, y): 1 + y^2 = (1.5 - y)^2 -> y = 1.25 / 3.
  const double y = 1.25 / 3.0;
  EXPECT_NEAR(t.radius_m, std::sqrt(1.0 + y * y), 1e-12);
  EXPECT_LE((t.center_m - Vec3(1, y, 0)).norm(), 1e-9);
}

TEST(MinimalEnclosingSphere, CollinearPointsGiveTheSphereOnTheExtremePair) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int rep = 0; rep < 50; ++rep) {
    const Vec3 o = uniform_box(rng, 5.0);
    const Vec3 dir = random_unit(rng);
    std::vector<Vec3> pts;
    double lo = 1.0;
    double hi = -1.0;
    for (int i = 0; i < 200; ++i) {
      const double t = u(rng);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
      pts.push_back(o + t * dir);  // collinear up to rounding
    }
    const Sphere s = mes(pts);
    EXPECT_NEAR(s.radius_m, 0.5 * (hi - lo), 1e-12);
    EXPECT_LE((s.center_m - (o + 0.5 * (lo + hi) * dir)).norm(), 1e-6);
    EXPECT_LE(worst_excess(s, pts), 0.0);
  }
}

TEST(MinimalEnclosingSphere, CoplanarAndCocircularPointsGiveTheirCircle) {
  // A regular 12-gon on a circle of radius 2 in a tilted plane, plus interior points.
  const Vec3 c(1, -2, 3);
  const Vec3 e1 = Vec3(1, 1, 0).normalized();
  const Vec3 e2 = Vec3(-1, 1, 1).normalized().cross(e1).normalized();
  std::vector<Vec3> pts;
  for (int k = 0; k < 12; ++k) {
    const double a = 2.0 * kPi * k / 12.0;
    pts.push_back(c + 2.0 * (std::cos(a) * e1 + std::sin(a) * e2));
    pts.push_back(c + 0.9 * (std::cos(a + 0.3) * e1 + std::sin(a + 0.3) * e2));
  }
  const Sphere s = mes(pts);
  EXPECT_NEAR(s.radius_m, 2.0, 1e-12);
  EXPECT_LE((s.center_m - c).norm(), 1e-6);
  EXPECT_LE(worst_excess(s, pts), 0.0);
}

TEST(MinimalEnclosingSphere, ManyCosphericalPointsGiveTheirSphere) {
  // Every point on one sphere (each a potential support point: the hardest case for rounding),
  // including an antipodal pair, so the minimal sphere is that sphere exactly.
  std::mt19937_64 rng(17);
  const Vec3 c(-3, 0.5, 2);
  const double r = 1.25;
  std::vector<Vec3> pts = {c + r * Vec3::UnitX(), c - r * Vec3::UnitX()};
  const int n = scaled(100000);
  for (int i = 0; i < n; ++i) pts.push_back(c + r * random_unit(rng));
  const Sphere s = mes(pts);
  EXPECT_NEAR(s.radius_m, r, kTol);
  EXPECT_LE((s.center_m - c).norm(), 1e-6);
  EXPECT_LE(worst_excess(s, pts), 0.0);
}

TEST(MinimalEnclosingSphere, MatchesBruteForceOnSmallRandomSets) {
  std::mt19937_64 rng(2024);
  std::uniform_int_distribution<int> size(1, 12);
  std::uniform_int_distribution<int> kind(0, 7);
  const int sets = scaled(3000);
  int failures = 0;
  for (int i = 0; i < sets; ++i) {
    const int k = kind(rng);
    const std::vector<Vec3> pts = random_point_set(rng, size(rng), k);
    const Sphere got = mes(pts);
    const Sphere ref = brute_force_minimal_sphere(pts);
    const double excess = worst_excess(got, pts);
    if (!(std::abs(got.radius_m - ref.radius_m) <= kTol) || !(excess <= kTol) ||
        !((got.center_m - ref.center_m).norm() <= 1e-5)) {
      if (++failures <= 10) {
        ADD_FAILURE() << "kind " << k << " n " << pts.size() << ": radius " << got.radius_m << " brute force "
                      << ref.radius_m << " centre distance " << (got.center_m - ref.center_m).norm() << " worst excess "
                      << excess;
      }
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(MinimalEnclosingSphere, DoesNotDependOnTheSeed) {
  std::mt19937_64 rng(8);
  for (int k = 0; k < 8; ++k) {
    const std::vector<Vec3> pts = random_point_set(rng, 500, k);
    const Sphere a = minimal_enclosing_sphere(pts, 1);
    const Sphere b = minimal_enclosing_sphere(pts, 0xDEADBEEF);
    EXPECT_NEAR(a.radius_m, b.radius_m, 1e-12) << k;
    EXPECT_LE((a.center_m - b.center_m).norm(), 1e-6) << k;
    EXPECT_EQ(mes(pts).radius_m, minimal_enclosing_sphere(pts, kMinimalEnclosingSphereSeed).radius_m);
  }
}

TEST(MinimalEnclosingSphere, HundredThousandPointsAreEnclosedMinimally) {
  // Minimality certificate: the sphere is also the minimal sphere of just the points on its
  // boundary (found by brute force). A larger sphere would have no such support set.
  std::mt19937_64 rng(9);
  const int n = scaled(100000);
  for (int k : {0, 1, 3, 6}) {
    const std::vector<Vec3> pts = random_point_set(rng, n, k);
    const Sphere s = mes(pts);
    EXPECT_LE(worst_excess(s, pts), 0.0);
    std::vector<Vec3> boundary;
    for (const Vec3& p : pts) {
      if ((p - s.center_m).norm() >= s.radius_m - kTol) boundary.push_back(p);
    }
    ASSERT_GE(boundary.size(), 1U);
    ASSERT_LE(boundary.size(), 12U) << "kind " << k;
    EXPECT_NEAR(brute_force_minimal_sphere(boundary).radius_m, s.radius_m, kTol) << "kind " << k;
  }
}

TEST(MinimalEnclosingSphere, AMillionSortedPointsDoNotOverflowTheStack) {
  // Sorted input is the worst order for a recursive Welzl (recursion depth = n); this one is
  // iterative. A million collinear points along x, in order, and then a sorted cloud.
  const int n = scaled(1000000);
  std::vector<Vec3> line;
  line.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) line.emplace_back(1e-6 * i, 2.0, -1.0);
  const Sphere s = mes(line);
  EXPECT_NEAR(s.radius_m, 0.5e-6 * (n - 1), 1e-12);
  EXPECT_LE(worst_excess(s, line), 0.0);

  std::mt19937_64 rng(10);
  std::vector<Vec3> cloud = random_point_set(rng, n, 0);
  std::sort(cloud.begin(), cloud.end(), [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); });
  const Sphere c = mes(cloud);
  EXPECT_LE(worst_excess(c, cloud), 0.0);
  EXPECT_GT(c.radius_m, 0.0);
}

TEST(MinimalSphereBruteForceReference, FindsKnownMinimalSpheres) {
  // The reference itself must be right, or the comparison above proves nothing.
  const Sphere tetra = brute_force_minimal_sphere({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}});
  EXPECT_NEAR(tetra.radius_m, std::sqrt(3.0), 1e-12);
  EXPECT_LE(tetra.center_m.norm(), 1e-12);
  // Obtuse triangle: the longest side's diameter sphere, not the circumcircle.
  const Sphere obtuse = brute_force_minimal_sphere({{-1, 0, 0}, {1, 0, 0}, {0, 0.2, 0}});
  EXPECT_NEAR(obtuse.radius_m, 1.0, 1e-12);
  EXPECT_EQ(brute_force_minimal_sphere({{4, 4, 4}}).radius_m, 0.0);
}

}  // namespace
}  // namespace apfstar
