// Capsule to cuboid, cylinder and half-space (cell_distance.hpp) against FCL 0.7 on the same
// seeded random cases as cell_distance_test (geometry/cell_random.hpp).
//
// Which FCL code runs: fcl::distance has no closed form for capsule-box or capsule-cylinder;
// both go to GJK, which stops when an iteration improves the distance by less than
// DistanceRequest::distance_tolerance (we ask for 1e-12). Neither of FCL's GJKs reaches that on
// these curved shapes (measured and printed: libccd's errs by up to ~3e-6 m, FCL's own
// "indep" one by up to ~4e-3 m on boxes and ~7e-8 m on cylinders), but both report the distance
// between two real points of the shapes, so each is an upper bound on the true distance, and so
// is their minimum, which is within 2e-9 m of ours (measured worst ~1e-9 m). So two checks on
// separated cases: ours never above min(libccd, indep) + 1e-9 (an exact value cannot exceed an
// upper bound), and min(libccd, indep) - ours <= kFclGjkTol = 2e-9 m (FCL's error, not ours:
// cell_distance_test holds ours to 1e-9 against brute force).
// fcl::collide gives the intersect / apart verdict (libccd's MPR for box and cylinder,
// capsuleHalfspaceIntersect in closed form for the half-space), compared wherever our distance
// is clear of zero by 1e-9 m. FCL's half-space distance is not usable (GJK on an unbounded
// shape), so for capsule-half-space the verdict and collide's penetration depth are compared:
// FCL's capsuleHalfspaceIntersect depth is r - the nearer end's plane distance, our -distance.
#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "apfstar/geometry/cell_distance.hpp"
#include "fcl_shapes.hpp"
#include "geometry/cell_random.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using fcl_shapes::capsule_transform;
using test::record;
using test::scaled;

/// min(libccd, indep) - ours, allowed (FCL's GJK error; measured worst ~1.1e-9 m, see the file comment).
constexpr double kFclGjkTol = 2e-9;
/// Below this |distance| the verdict is not compared (a touching pair is either).
constexpr double kFclVerdictMargin = 1e-9;
constexpr double kTol = 1e-9;

struct FclPair {
  std::shared_ptr<fcl::CollisionGeometryd> g1, g2;
  fcl::Transform3d tf1, tf2;
};

FclPair fcl_capsule(const Capsule& c) {
  return {std::make_shared<fcl::Capsuled>(c.radius_m, (c.b_m - c.a_m).norm()), nullptr, capsule_transform(c),
          fcl::Transform3d::Identity()};
}

FclPair with(FclPair p, std::shared_ptr<fcl::CollisionGeometryd> g, const fcl::Transform3d& tf) {
  p.g2 = std::move(g);
  p.tf2 = tf;
  return p;
}

FclPair fcl_pair(const Capsule& c, const Cuboid& b) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = b.rotation;
  tf.translation() = b.center_m;
  return with(fcl_capsule(c), std::make_shared<fcl::Boxd>(2.0 * b.half_size_m), tf);
}

FclPair fcl_pair(const Capsule& c, const Cylinder& cyl) {
  return with(fcl_capsule(c), std::make_shared<fcl::Cylinderd>(cyl.radius_m, (cyl.to_m - cyl.from_m).norm()),
              capsule_transform({cyl.from_m, cyl.to_m, 0.0}));
}

FclPair fcl_pair(const Capsule& c, const HalfSpace& h) {
  return with(fcl_capsule(c), std::make_shared<fcl::Halfspaced>(h.normal, h.normal.dot(h.point_m)),
              fcl::Transform3d::Identity());
}

double fcl_distance(const FclPair& p, fcl::GJKSolverType solver) {
  fcl::CollisionObjectd o1(p.g1, p.tf1);
  fcl::CollisionObjectd o2(p.g2, p.tf2);
  fcl::DistanceRequestd request;
  request.distance_tolerance = 1e-12;
  request.gjk_solver_type = solver;
  fcl::DistanceResultd result;
  return fcl::distance(&o1, &o2, request, result);
}

/// FCL's verdict, and the penetration depth of its first contact when it has one.
bool fcl_collides(const FclPair& p, double* depth = nullptr) {
  fcl::CollisionObjectd o1(p.g1, p.tf1);
  fcl::CollisionObjectd o2(p.g2, p.tf2);
  fcl::CollisionRequestd request;
  request.enable_contact = depth != nullptr;
  fcl::CollisionResultd result;
  fcl::collide(&o1, &o2, request, result);
  if (depth && result.numContacts() > 0) *depth = result.getContact(0).penetration_depth;
  return result.isCollision();
}

/// n cases of every kind: FCL's distance on separated ones (where compare_distance), its
/// verdict on all clear of zero. (A zero-length axis is FCL's capsule of length 0, a sphere.)
/// Returns the worst distance disagreement.
template <class Make, class Kernel>
double compare_with_fcl(std::uint64_t seed, int n, int kinds, const char* const* names, const Make& make,
                        const Kernel& kernel, bool compare_distance) {
  std::mt19937_64 rng(seed);
  int failures = 0;
  int separated = 0;
  int verdicts = 0;
  double worst = 0.0;
  double worst_ccd = 0.0;
  double worst_indep = 0.0;
  for (int i = 0; i < n; ++i) {
    const int kind = i % kinds;
    const auto cs = make(rng, kind);
    const double ours = kernel(cs.capsule, cs.shape).distance_m;
    const FclPair pair = fcl_pair(cs.capsule, cs.shape);
    std::string failed;
    if (compare_distance && ours > kFclVerdictMargin) {
      ++separated;
      const double ccd = fcl_distance(pair, fcl::GST_LIBCCD);
      const double indep = fcl_distance(pair, fcl::GST_INDEP);
      const double err = std::abs(std::min(ccd, indep) - ours);
      worst = std::max(worst, err);
      worst_ccd = std::max(worst_ccd, std::abs(ccd - ours));
      worst_indep = std::max(worst_indep, std::abs(indep - ours));
      if (!(err <= kFclGjkTol)) failed += " distance;";
      if (!(ours <= std::min(ccd, indep) + kTol)) failed += " above FCL's upper bound;";
    }
    if (std::abs(ours) > kFclVerdictMargin) {
      ++verdicts;
      if (fcl_collides(pair) != (ours < 0.0)) failed += " verdict;";
    }
    if (!failed.empty() && ++failures <= 10) {
      ADD_FAILURE() << names[kind] << ":" << failed << " a=" << cs.capsule.a_m.transpose()
                    << " b=" << cs.capsule.b_m.transpose() << " r=" << cs.capsule.radius_m << " ours " << ours;
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(separated + (compare_distance ? 0 : n), n / 5);
  EXPECT_GT(verdicts, n / 2);
  std::printf("  %d separated distances, %d verdicts compared\n", separated, verdicts);
  if (compare_distance) {
    record("fcl_libccd_worst_error_m", worst_ccd);
    record("fcl_indep_worst_error_m", worst_indep);
  }
  return worst;
}

TEST(CapsuleCuboidDistanceVsFcl, AgreesOnRandomCasesOfEveryRegion) {
  const double worst = compare_with_fcl(
      20240701, scaled(20000), test::kCuboidKinds, test::kCuboidKindNames, test::random_cuboid_case,
      [](const Capsule& c, const Cuboid& b) { return capsule_cuboid_distance(c, b); }, true);
  record("fcl_worst_error_m", worst);
}

TEST(CapsuleCylinderDistanceVsFcl, AgreesOnRandomCasesOfEveryRegion) {
  const double worst = compare_with_fcl(
      20240702, scaled(20000), test::kCylinderKinds, test::kCylinderKindNames, test::random_cylinder_case,
      [](const Capsule& c, const Cylinder& cyl) { return capsule_cylinder_distance(c, cyl); }, true);
  record("fcl_worst_error_m", worst);
}

TEST(CapsuleHalfSpaceDistanceVsFcl, AgreesOnVerdictAndPenetrationDepth) {
  static constexpr const char* kNames[] = {"general", "parallel to the plane", "crossing", "zero-length axis"};
  compare_with_fcl(
      20240703, scaled(20000), 4, kNames, test::random_half_space_case,
      [](const Capsule& c, const HalfSpace& h) { return capsule_half_space_distance(c, h); }, false);
  // FCL's closed-form capsule-halfspace contact depth is exactly our -distance.
  std::mt19937_64 rng(11);
  double worst = 0.0;
  int compared = 0;
  for (int i = 0; i < scaled(20000); ++i) {
    const auto cs = test::random_half_space_case(rng, i % 4);
    const double ours = capsule_half_space_distance(cs.capsule, cs.shape).distance_m;
    double depth = 0.0;
    if (!(ours < -kFclVerdictMargin) || !fcl_collides(fcl_pair(cs.capsule, cs.shape), &depth)) continue;
    ++compared;
    worst = std::max(worst, std::abs(depth + ours));
  }
  EXPECT_GT(compared, 1000);
  EXPECT_LE(worst, 1e-9);
  record("fcl_depth_worst_error_m", worst);
}

}  // namespace
}  // namespace apfstar
