// capsule_mesh_distance (triangle_mesh.hpp) against FCL 0.7: fcl::Capsule against
// fcl::BVHModel<OBBRSS> of the same triangles, on the seeded random cases of triangle_mesh_test
// (geometry/mesh_random.hpp).
//
// What FCL computes: a mesh is a surface to FCL (no inside), and its capsule-triangle distance
// is GJK, which stops at DistanceRequest::distance_tolerance (we ask for 1e-12) but reports the
// distance between two real points, an upper bound on the true one. So, where the capsule is
// apart from the surface (and, for a closed mesh, outside it): ours never above FCL's + 1e-9,
// and FCL's - ours within kFclGjkTol (FCL's error, measured and printed; triangle_mesh_test holds
// ours to 1e-9 against brute force). fcl::collide's verdict against the surface is compared
// wherever our distance is clear of zero; a capsule wholly inside a closed mesh is where the two
// differ by design (a solid for us, no contact for FCL), counted and checked apart.
#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "apfstar/geometry/triangle_mesh.hpp"
#include "fcl_shapes.hpp"
#include "geometry/mesh_random.hpp"
#include "mesh_shapes.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using fcl_shapes::capsule_transform;
using test::record;
using test::scaled;

constexpr double kFclGjkTol = 1e-9;  // FCL's GJK on capsule-triangle (measured worst ~2e-11 m, printed)
constexpr double kMargin = 1e-9;

using fcl_shapes::fcl_mesh;

double fcl_distance(const fcl::CollisionObjectd& capsule, const fcl::CollisionObjectd& mesh, fcl::GJKSolverType s) {
  fcl::DistanceRequestd request;
  request.distance_tolerance = 1e-12;
  request.gjk_solver_type = s;
  fcl::DistanceResultd result;
  return fcl::distance(&capsule, &mesh, request, result);
}

bool fcl_collides(const fcl::CollisionObjectd& capsule, const fcl::CollisionObjectd& mesh) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&capsule, &mesh, request, result);
  return result.isCollision();
}

void compare_with_fcl(const MeshObstacle& mesh, std::uint64_t seed, int n) {
  const fcl::CollisionObjectd f_mesh(fcl_mesh(mesh.mesh()), fcl::Transform3d::Identity());
  std::mt19937_64 rng(seed);
  int failures = 0;
  int separated = 0;
  int verdicts = 0;
  int wholly_inside = 0;
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const int kind = i % test::kMeshKinds;
    Capsule c = test::random_mesh_capsule(rng, mesh, kind);
    if (c.radius_m == 0.0) c.radius_m = 1e-3 * mesh.bounding_sphere().radius_m;  // FCL's capsule needs r > 0
    const fcl::CollisionObjectd f_capsule(std::make_shared<fcl::Capsuled>(c.radius_m, (c.b_m - c.a_m).norm()),
                                          capsule_transform(c));
    const CellDistance ours = capsule_mesh_distance(c, mesh);
    const bool inside = mesh.contains(c.a_m) || mesh.contains(c.b_m);
    std::string failed;
    if (ours.distance_m > kMargin) {
      ++separated;
      const double fcl =
          std::min(fcl_distance(f_capsule, f_mesh, fcl::GST_LIBCCD), fcl_distance(f_capsule, f_mesh, fcl::GST_INDEP));
      worst = std::max(worst, std::abs(fcl - ours.distance_m));
      if (!(ours.distance_m <= fcl + kMargin)) failed += " above FCL's upper bound;";
      if (!(fcl - ours.distance_m <= kFclGjkTol)) failed += " distance;";
    }
    // The surface verdict, where ours is clear of zero; inside a solid, FCL sees no contact
    // unless the capsule reaches the surface (our distance + 2r... : the axis within r of it).
    const double surface_gap = test::reference_axis_surface(c, mesh.mesh()) - c.radius_m;
    if (std::abs(surface_gap) > kMargin && std::abs(ours.distance_m) > kMargin) {
      ++verdicts;
      const bool fcl_hit = fcl_collides(f_capsule, f_mesh);
      if (fcl_hit != (surface_gap < 0.0)) failed += " FCL's verdict against the surface;";
      if (!inside && fcl_hit != (ours.distance_m < 0.0)) failed += " verdict;";
      if (inside && !fcl_hit) {
        ++wholly_inside;
        if (!(ours.distance_m < 0.0)) failed += " inside a solid but not colliding;";
      }
    }
    if (!failed.empty() && ++failures <= 10) {
      ADD_FAILURE() << test::kMeshKindNames[kind] << ":" << failed << " a=" << c.a_m.transpose()
                    << " b=" << c.b_m.transpose() << " r=" << c.radius_m << " ours " << ours.distance_m;
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(separated, n / 5);
  EXPECT_GT(verdicts, n / 2);
  if (mesh.closed()) {
    EXPECT_GT(wholly_inside, 0);
  }
  std::printf("  %d separated, %d verdicts, %d wholly inside a solid (FCL: no contact)\n", separated, verdicts,
              wholly_inside);
  record("fcl_worst_error_m", worst);
}

TEST(CapsuleMeshDistanceVsFcl, ClosedTorus) {
  compare_with_fcl(MeshObstacle(test::torus_mesh(0.5, 0.2, 16, 8)), 1701, scaled(3000));
}

TEST(CapsuleMeshDistanceVsFcl, ClosedSphere) {
  compare_with_fcl(MeshObstacle(test::sphere_mesh(0.3, 12, 8, Vec3(0.2, 0.1, -0.3))), 1702, scaled(3000));
}

TEST(CapsuleMeshDistanceVsFcl, OpenBox) {
  compare_with_fcl(MeshObstacle(test::open_box_mesh(0.4)), 1703, scaled(3000));
}

/// A capsule wholly inside a closed cube: a collision for us, no contact for FCL (a surface).
TEST(CapsuleMeshDistanceVsFcl, InsideAClosedCubeCollidesForUsOnly) {
  const MeshObstacle cube(test::cube_mesh(1.0));
  const Capsule c{{-0.3, 0, 0}, {0.3, 0.2, 0}, 0.1};
  const fcl::CollisionObjectd f_mesh(fcl_mesh(cube.mesh()), fcl::Transform3d::Identity());
  const fcl::CollisionObjectd f_capsule(std::make_shared<fcl::Capsuled>(c.radius_m, (c.b_m - c.a_m).norm()),
                                        capsule_transform(c));
  EXPECT_FALSE(fcl_collides(f_capsule, f_mesh));
  EXPECT_NEAR(capsule_mesh_distance(c, cube).distance_m, -0.7 - 0.1, 1e-12);
  // In the open box the same capsule is apart, as FCL says: the nearest wall 0.7 m away.
  const MeshObstacle box(test::open_box_mesh(1.0));
  const fcl::CollisionObjectd f_box(fcl_mesh(box.mesh()), fcl::Transform3d::Identity());
  EXPECT_NEAR(capsule_mesh_distance(c, box).distance_m, fcl_distance(f_capsule, f_box, fcl::GST_LIBCCD), 1e-6);
}

}  // namespace
}  // namespace apfstar
