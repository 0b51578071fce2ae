// The mesh obstacle and capsule_mesh_distance (triangle_mesh.hpp) against hand-computed values
// region by region, the build's topology (closedness, repair, dropped triangles), ray parity
// against the generalized winding number, seeded random cases against brute force
// (geometry/mesh_random.hpp), and pruning against the unpruned answer.
//
// Tolerance: 1e-9 m on values of a ~1 m scene (the kernel is exact up to rounding and the
// reference converges to rounding; the worst disagreement is recorded).
#include "apfstar/geometry/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "geometry/mesh_random.hpp"
#include "mesh_shapes.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using test::record;
using test::scaled;

constexpr double kTol = 1e-9;
constexpr double kR = 0.1;

/// One triangle in z = 0: (0, 0, 0), (2, 0, 0), (0, 2, 0), normal +z. An open shell.
MeshObstacle one_triangle() {
  TriangleMesh m;
  m.vertices_m = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  m.triangles = {{0, 1, 2}};
  return MeshObstacle(m);
}

/// on_first on the axis, on_first = on_second + (d + r) n, n unit.
std::string check_witnesses(const Capsule& c, const CellDistance& got) {
  std::string failed;
  if (!(point_segment_distance(c.a_m, c.b_m, got.on_first_m) <= 1e-12)) failed += " on_first off the axis;";
  if (!(std::abs(got.normal.norm() - 1.0) <= 1e-12)) failed += " normal not unit;";
  const Vec3 rebuilt = got.on_second_m + (got.distance_m + c.radius_m) * got.normal;
  if (!((rebuilt - got.on_first_m).norm() <= kTol)) failed += " on_first != on_second + (d + r) n;";
  return failed;
}

TEST(CapsuleMeshDistance, OneTriangleRegionByRegion) {
  const MeshObstacle tri = one_triangle();
  EXPECT_FALSE(tri.closed());
  struct Named {
    const char* region;
    Vec3 a, b;
    double expected;  // the axis-to-surface distance
  };
  const double s2 = std::sqrt(2.0);
  const Named cases[] = {
      {"face interior, a point above", {0.5, 0.5, 1}, {0.5, 0.5, 1}, 1.0},
      {"face interior, a point below (a shell: unsigned)", {0.5, 0.5, -0.7}, {0.5, 0.5, -0.7}, 0.7},
      {"face interior, parallel segment", {0.2, 0.2, 0.5}, {0.8, 0.8, 0.5}, 0.5},
      {"face interior, slanted segment", {0.3, 0.3, 0.25}, {0.6, 0.3, 2.0}, 0.25},
      {"edge y = 0, a point", {1, -1, 0}, {1, -1, 0}, 1.0},
      {"edge y = 0, across it", {1, -1, 1}, {1, -1, -1}, 1.0},
      {"edge x = 0, parallel to it", {-1, 0.5, 0}, {-1, 1.5, 0}, 1.0},
      {"edge x + y = 2, a point", {2, 2, 0}, {2, 2, 0}, s2},
      {"edge x + y = 2, skew segment", {1.5, 1.5, 1}, {1.5, 1.5, -1}, 1.0 / s2},
      {"vertex (0, 0, 0)", {-1, -1, -1}, {-1, -1, -1}, std::sqrt(3.0)},
      {"vertex (2, 0, 0)", {3, -1, 0}, {3, -1, 0}, s2},
      {"vertex (0, 2, 0), segment past it", {-1, 3, -1}, {1, 3, -1}, s2},
      {"segment crossing the face", {0.5, 0.5, -1}, {0.5, 0.5, 1}, 0.0},
      {"segment ending on the face", {0.5, 0.5, 0}, {0.5, 0.5, 3}, 0.0},
      {"segment in the plane, through the triangle", {-1, 0.5, 0}, {3, 0.5, 0}, 0.0},
      {"segment in the plane, outside it", {3, 3, 0}, {4, 2, 0}, std::sqrt(8.0)},
  };
  for (const Named& n : cases) {
    const Capsule c{n.a, n.b, kR};
    const CellDistance d = capsule_mesh_distance(c, tri);
    EXPECT_NEAR(d.distance_m, n.expected - kR, 1e-15) << n.region;
    EXPECT_EQ(check_witnesses(c, d), "") << n.region;
  }
  // Witnesses by hand.
  const CellDistance above = capsule_mesh_distance({{0.5, 0.5, 1}, {0.5, 0.5, 1}, kR}, tri);
  EXPECT_TRUE(above.on_second_m.isApprox(Vec3(0.5, 0.5, 0)));
  EXPECT_TRUE(above.normal.isApprox(Vec3::UnitZ()));
  const CellDistance below = capsule_mesh_distance({{0.5, 0.5, -0.7}, {0.5, 0.5, -0.7}, kR}, tri);
  EXPECT_TRUE(below.normal.isApprox(-Vec3::UnitZ()));
  const CellDistance vertex = capsule_mesh_distance({{3, -1, 0}, {3, -1, 0}, kR}, tri);
  EXPECT_TRUE(vertex.on_second_m.isApprox(Vec3(2, 0, 0)));
  // Crossing a shell: the face normal, on the side of the axis's midpoint.
  const CellDistance cross = capsule_mesh_distance({{0.5, 0.5, -1}, {0.5, 0.5, 3}, kR}, tri);
  EXPECT_TRUE(cross.on_first_m.isApprox(Vec3(0.5, 0.5, 0)));
  EXPECT_TRUE(cross.normal.isApprox(Vec3::UnitZ()));
  const CellDistance cross_down = capsule_mesh_distance({{0.5, 0.5, 1}, {0.5, 0.5, -3}, kR}, tri);
  EXPECT_TRUE(cross_down.normal.isApprox(-Vec3::UnitZ()));
  // A zero radius: a segment, a point.
  EXPECT_NEAR(capsule_mesh_distance({{0.5, 0.5, 2}, {0.5, 0.5, 2}, 0.0}, tri).distance_m, 2.0, 1e-15);
}

TEST(CapsuleMeshDistance, ClosedCubeIsASolid) {
  const MeshObstacle cube(test::cube_mesh(1.0));
  ASSERT_TRUE(cube.closed());
  EXPECT_EQ(cube.flipped_triangles(), 0u);
  EXPECT_NEAR(cube.volume_m3(), 8.0, 1e-12);
  EXPECT_NEAR(cube.area_m2(), 24.0, 1e-12);
  struct Named {
    const char* region;
    Vec3 a, b;
    double expected;  // distance_m + r
  };
  const Named cases[] = {
      {"outside a face", {2, 0.3, 0.1}, {2, -0.3, 0.4}, 1.0},
      {"outside an edge", {2, 2, 0}, {2, 2, 0.5}, std::sqrt(2.0)},
      {"outside a vertex", {2, 2, 2}, {3, 3, 3}, std::sqrt(3.0)},
      {"a point inside: minus its depth", {0.2, 0, 0}, {0.2, 0, 0}, -0.8},
      {"fully inside: the deeper end", {-0.5, 0, 0}, {0.3, 0.1, 0}, -0.7},
      {"one end inside", {0.5, 0, 0}, {3, 0, 0}, -0.5},
      {"crossing, both ends outside", {-2, 0.1, 0.2}, {2, 0.1, 0.2}, 0.0},
      {"touching a face from outside", {1, 0, 0}, {3, 0, 0}, 0.0},
      {"lying on a face", {-0.5, 1, 0}, {0.5, 1, 0}, 0.0},
  };
  for (const Named& n : cases) {
    const Capsule c{n.a, n.b, kR};
    const CellDistance d = capsule_mesh_distance(c, cube);
    EXPECT_NEAR(d.distance_m, n.expected - kR, 1e-15) << n.region;
    EXPECT_EQ(check_witnesses(c, d), "") << n.region;
  }
  // Inside, the normal leads out through the nearest face.
  const CellDistance inside = capsule_mesh_distance({{0.2, -0.7, 0}, {0.2, -0.7, 0}, kR}, cube);
  EXPECT_TRUE(inside.normal.isApprox(-Vec3::UnitY()));
  EXPECT_TRUE(inside.on_second_m.isApprox(Vec3(0.2, -1, 0)));
  // Touching from outside: the outward face normal.
  EXPECT_TRUE(capsule_mesh_distance({{1, 0, 0}, {3, 0, 0}, kR}, cube).normal.isApprox(Vec3::UnitX()));
  // A capsule deep inside collides even with a small limit (the pruning does not hide it).
  EXPECT_LT(capsule_mesh_distance({{-0.1, 0, 0}, {0.1, 0, 0}, 0.01}, cube, 0.05).distance_m, 0.0);
}

TEST(CapsuleMeshDistance, OpenBoxIsAShell) {
  const MeshObstacle box(test::open_box_mesh(1.0));
  EXPECT_FALSE(box.closed());
  EXPECT_NEAR(box.volume_m3(), 0.0, 0.0);
  EXPECT_NEAR(box.area_m2(), 20.0, 1e-12);
  // Inside the open box: only the walls count.
  const CellDistance inside = capsule_mesh_distance({{-0.5, 0, 0}, {0.5, 0, 0}, kR}, box);
  EXPECT_NEAR(inside.distance_m, 0.5 - kR, 1e-15);
  EXPECT_FALSE(box.contains(Vec3::Zero()));
  // Touching a wall from inside, and through the open top: no wall there.
  EXPECT_LT(capsule_mesh_distance({{-0.95, 0, 0}, {0.5, 0, 0}, kR}, box).distance_m, 0.0);
  EXPECT_NEAR(capsule_mesh_distance({{0, 0, 0.5}, {0, 0, 3}, kR}, box).distance_m, 1.0 - kR, 1e-15);
  // The same capsule in the closed cube collides.
  const MeshObstacle cube(test::cube_mesh(1.0));
  EXPECT_NEAR(capsule_mesh_distance({{-0.5, 0, 0}, {0.5, 0, 0}, kR}, cube).distance_m, -0.5 - kR, 1e-15);
}

TEST(MeshObstacle, TopologyRepairAndDroppedTriangles) {
  // All triangles inward: repaired (every one flipped), closed, positive volume.
  TriangleMesh inward = test::cube_mesh(1.0);
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  const MeshObstacle in(inward);
  EXPECT_TRUE(in.closed());
  EXPECT_EQ(in.flipped_triangles(), 12u);
  EXPECT_NEAR(in.volume_m3(), 8.0, 1e-12);
  for (std::uint32_t i = 0; i < in.triangle_count(); ++i) {
    const auto& t = in.mesh().triangles[i];
    const Vec3 centre = (in.mesh().vertices_m[t[0]] + in.mesh().vertices_m[t[1]] + in.mesh().vertices_m[t[2]]) / 3.0;
    EXPECT_GT(in.normal(i).dot(centre), 0.0) << "triangle " << i << " not outward";
  }
  // Three triangles flipped: repaired.
  TriangleMesh mixed = test::cube_mesh(1.0);
  for (int i : {0, 5, 7}) std::swap(mixed.triangles[i][1], mixed.triangles[i][2]);
  const MeshObstacle mix(mixed);
  EXPECT_TRUE(mix.closed());
  EXPECT_EQ(mix.flipped_triangles(), 3u);
  EXPECT_NEAR(mix.volume_m3(), 8.0, 1e-12);
  // STL style: every triangle with its own three vertices; welded by position, still closed.
  TriangleMesh soup;
  for (const auto& t : test::cube_mesh(1.0).triangles) {
    const auto base = static_cast<std::uint32_t>(soup.vertices_m.size());
    for (int k = 0; k < 3; ++k) soup.vertices_m.push_back(test::cube_mesh(1.0).vertices_m[t[k]]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  EXPECT_TRUE(MeshObstacle(soup).closed());
  // A missing triangle, or a third triangle on an edge: open.
  TriangleMesh holed = test::cube_mesh(1.0);
  holed.triangles.pop_back();
  EXPECT_FALSE(MeshObstacle(holed).closed());
  TriangleMesh fin = test::cube_mesh(1.0);
  fin.vertices_m.emplace_back(0, 0, 3);
  fin.triangles.push_back({4, 5, 8});  // on the top face's edge 4-5
  EXPECT_FALSE(MeshObstacle(fin).closed());
  // Zero-area triangles (a repeated index, collinear vertices) are dropped; closedness stays.
  TriangleMesh degenerate = test::cube_mesh(1.0);
  degenerate.vertices_m.emplace_back(0, -1, -1);  // on the edge 0-1
  degenerate.triangles.push_back({0, 0, 1});
  degenerate.triangles.push_back({0, 8, 1});
  const MeshObstacle dropped(degenerate);
  EXPECT_EQ(dropped.dropped_triangles(), 2u);
  EXPECT_EQ(dropped.triangle_count(), 12u);
  EXPECT_TRUE(dropped.closed());
  EXPECT_TRUE(is_zero_area_triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 1e-13}));
  EXPECT_FALSE(is_zero_area_triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 1e-6}));
  // Bad meshes.
  TriangleMesh only_degenerate;
  only_degenerate.vertices_m = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  only_degenerate.triangles = {{0, 1, 2}};
  EXPECT_THROW(MeshObstacle{only_degenerate}, std::invalid_argument);
  TriangleMesh bad_index = test::cube_mesh(1.0);
  bad_index.triangles[3][1] = 8;
  EXPECT_THROW(MeshObstacle{bad_index}, std::invalid_argument);
  TriangleMesh nan = test::cube_mesh(1.0);
  nan.vertices_m[2].x() = std::nan("");
  EXPECT_THROW(MeshObstacle{nan}, std::invalid_argument);
}

TEST(MeshObstacle, BoundingSphereAndPlacement) {
  const MeshObstacle cube(test::cube_mesh(1.0));
  EXPECT_TRUE(cube.bounding_sphere().center_m.isZero(1e-12));
  EXPECT_NEAR(cube.bounding_sphere().radius_m, std::sqrt(3.0), 1e-12);
  const Mat3 rot = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 pos(0.4, -0.2, 1.1);
  const double scale = 0.25;
  const MeshObstacle placed = cube.placed(pos, rot, scale);
  EXPECT_TRUE(placed.closed());
  EXPECT_NEAR(placed.volume_m3(), 8.0 * scale * scale * scale, 1e-12);
  EXPECT_NEAR(placed.bounding_sphere().radius_m, scale * std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(placed.bounding_sphere().center_m.isApprox(pos, 1e-12));
  // Every query agrees with the unplaced cube's answer for the query taken back, times the scale.
  std::mt19937_64 rng(5);
  for (int i = 0; i < scaled(500); ++i) {
    const Vec3 a = pos + test::uniform_box(rng, 0.6);
    const Vec3 b = a + test::uniform_box(rng, 0.3);
    const Capsule world{a, b, 0.0};
    const Capsule local{rot.transpose() * (a - pos) / scale, rot.transpose() * (b - pos) / scale, 0.0};
    EXPECT_NEAR(capsule_mesh_distance(world, placed).distance_m, scale * capsule_mesh_distance(local, cube).distance_m,
                1e-12);
  }
  EXPECT_THROW((void)cube.placed(pos, rot, 0.0), std::invalid_argument);
  EXPECT_THROW((void)cube.placed(pos, -rot, 1.0), std::invalid_argument);
}

TEST(MeshObstacle, ContainsAgreesWithTheWindingNumber) {
  const TriangleMesh torus = test::torus_mesh(0.5, 0.2, 24, 12);
  const TriangleMesh cube = test::cube_mesh(0.3);
  const TriangleMesh sphere = test::sphere_mesh(0.4, 20, 10, Vec3(0.1, 0, 0));
  std::mt19937_64 rng(77);
  int inside = 0;
  int total = 0;
  for (const TriangleMesh* m : {&torus, &cube, &sphere}) {
    const MeshObstacle obstacle(*m);
    ASSERT_TRUE(obstacle.closed());
    EXPECT_EQ(obstacle.flipped_triangles(), 0u);
    for (int i = 0; i < scaled(3000); ++i) {
      // Also points with round coordinates (on the cube's face planes and the torus's axis).
      Vec3 p = test::uniform_box(rng, 0.8);
      if (i % 4 == 0) p = (p * 10).array().round() / 10;
      const double w = test::winding_number(obstacle.mesh(), p);
      if (std::abs(w - 0.5) < 0.45 || test::reference_point_surface(p, obstacle.mesh()) < 1e-12) continue;
      ++total;
      inside += w > 0.5;
      EXPECT_EQ(obstacle.contains(p), w > 0.5) << "p = " << p.transpose() << " winding " << w;
    }
  }
  EXPECT_GT(inside, total / 20);
  std::printf("  %d of %d points inside\n", inside, total);
}

/// Random capsules about the mesh against brute force: the value apart (exact), the verdict,
/// and inside a closed mesh the deeper end's depth. Returns the worst error apart.
double compare_with_brute_force(const MeshObstacle& mesh, std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  int failures = 0;
  int meeting = 0;
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const int kind = i % test::kMeshKinds;
    const Capsule c = test::random_mesh_capsule(rng, mesh, kind);
    const double axis = test::reference_axis_surface(c, mesh.mesh());
    const CellDistance got = capsule_mesh_distance(c, mesh);
    std::string failed = check_witnesses(c, got);
    const bool a_in = mesh.closed() && test::winding_number(mesh.mesh(), c.a_m) > 0.5;
    const bool b_in = mesh.closed() && test::winding_number(mesh.mesh(), c.b_m) > 0.5;
    if (a_in || b_in) {
      ++meeting;
      double depth = 0.0;
      if (a_in) depth = std::max(depth, test::reference_point_surface(c.a_m, mesh.mesh()));
      if (b_in) depth = std::max(depth, test::reference_point_surface(c.b_m, mesh.mesh()));
      if (!(std::abs(got.distance_m - (-depth - c.radius_m)) <= kTol)) failed += " depth;";
      if (!(got.distance_m <= -c.radius_m)) failed += " inside but not <= -r;";
    } else if (axis <= 1e-12) {
      ++meeting;
      if (!(std::abs(got.distance_m + c.radius_m) <= kTol)) failed += " touching but not -r;";
    } else {
      const double err = std::abs(got.distance_m - (axis - c.radius_m));
      worst = std::max(worst, err);
      if (!(err <= kTol)) failed += " distance;";
      if (axis > kTol && !(got.distance_m > -c.radius_m)) failed += " apart but reported meeting;";
    }
    if (!failed.empty() && ++failures <= 10) {
      ADD_FAILURE() << test::kMeshKindNames[kind] << ":" << failed << " a=" << c.a_m.transpose()
                    << " b=" << c.b_m.transpose() << " r=" << c.radius_m << " ours " << got.distance_m
                    << " brute force axis " << axis;
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(meeting, n / 50);
  std::printf("  %d of %d meeting\n", meeting, n);
  return worst;
}

TEST(CapsuleMeshDistance, MatchesBruteForceOnAClosedTorus) {
  const MeshObstacle torus(test::torus_mesh(0.5, 0.2, 16, 8));
  record("worst_error_m", compare_with_brute_force(torus, 1601, scaled(3000)));
}

// A finer mesh: a deeper hierarchy, where a bound that is not one would hide the nearest triangle.
TEST(CapsuleMeshDistance, MatchesBruteForceOnAFineTorus) {
  const MeshObstacle torus(test::torus_mesh(0.3, 0.1, 50, 30));
  record("worst_error_m", compare_with_brute_force(torus, 1607, scaled(300)));
}

TEST(CapsuleMeshDistance, MatchesBruteForceOnAClosedSphere) {
  const MeshObstacle sphere(test::sphere_mesh(0.3, 12, 8, Vec3(0.2, 0.1, -0.3)));
  record("worst_error_m", compare_with_brute_force(sphere, 1602, scaled(3000)));
}

TEST(CapsuleMeshDistance, MatchesBruteForceOnAnOpenShellAndASoup) {
  const MeshObstacle box(test::open_box_mesh(0.4));
  record("worst_error_m_open_box", compare_with_brute_force(box, 1603, scaled(2000)));
  // A soup of random triangles: open, overlapping, some slivers.
  std::mt19937_64 rng(1604);
  TriangleMesh soup;
  for (int i = 0; i < 60; ++i) {
    const Vec3 base = test::uniform_box(rng, 0.5);
    const auto first = static_cast<std::uint32_t>(soup.vertices_m.size());
    soup.vertices_m.push_back(base);
    soup.vertices_m.push_back(base + test::uniform_box(rng, 0.2));
    soup.vertices_m.push_back(base + (i % 10 == 0 ? 1e-4 : 1.0) * test::uniform_box(rng, 0.2));
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  const MeshObstacle soup_obstacle(soup);
  EXPECT_FALSE(soup_obstacle.closed());
  record("worst_error_m_soup", compare_with_brute_force(soup_obstacle, 1605, scaled(2000)));
}

TEST(CapsuleMeshDistance, PruningNeverHidesAPairBelowTheLimit) {
  const MeshObstacle torus(test::torus_mesh(0.5, 0.2, 40, 20));
  const MeshObstacle box(test::open_box_mesh(0.4));
  std::mt19937_64 rng(1606);
  int below = 0;
  int total = 0;
  for (const MeshObstacle* mesh : {&torus, &box}) {
    for (int i = 0; i < scaled(5000); ++i) {
      const Capsule c = test::random_mesh_capsule(rng, *mesh, i % test::kMeshKinds);
      const double limit = test::log_uniform(rng, -4.0, 0.0);
      const CellDistance exact = capsule_mesh_distance(c, *mesh);
      const CellDistance pruned = capsule_mesh_distance(c, *mesh, limit);
      ++total;
      if (exact.distance_m < limit) {
        ++below;
        EXPECT_EQ(pruned.distance_m, exact.distance_m) << "a=" << c.a_m.transpose() << " limit " << limit;
        EXPECT_TRUE(pruned.on_first_m.isApprox(exact.on_first_m, 1e-9) || exact.distance_m <= -c.radius_m);
      } else {
        EXPECT_GE(pruned.distance_m, limit) << "a=" << c.a_m.transpose() << " limit " << limit;
      }
    }
  }
  EXPECT_GT(below, total / 10);
  EXPECT_LT(below, total - total / 10);
  std::printf("  %d of %d below the limit\n", below, total);
}

}  // namespace
}  // namespace apfstar
