// Seeded random capsules about a mesh and the brute-force reference of capsule_mesh_distance
// (apfstar/geometry/triangle_mesh.hpp), shared by triangle_mesh_test and triangle_mesh_fcl_test.
//
// The reference: for each triangle, g(t) = dist(a + t (b - a), triangle) is convex in t (the
// distance to a convex set along a line), so its minimum over [0, 1] is found by dense sampling
// and golden section inside the best sample's bracket (reference_point_triangle, written apart
// from the kernel); the axis-to-surface distance is the least of those over every triangle.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/geometry_random.hpp"
#include "golden_section.hpp"
#include "mesh_shapes.hpp"

namespace apfstar::test {

/// min over the axis of the distance to the surface (unsigned), by brute force.
inline double reference_axis_surface(const Capsule& c, const TriangleMesh& m, int samples = 24) {
  const Vec3 d = c.b_m - c.a_m;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& tri : m.triangles) {
    const Vec3& p0 = m.vertices_m[tri[0]];
    const Vec3& p1 = m.vertices_m[tri[1]];
    const Vec3& p2 = m.vertices_m[tri[2]];
    const auto f = [&](double t) { return reference_point_triangle(c.a_m + t * d, p0, p1, p2); };
    int k_best = 0;
    double v_best = f(0.0);
    for (int k = 1; k <= samples; ++k) {
      const double v = f(static_cast<double>(k) / samples);
      if (v < v_best) {
        v_best = v;
        k_best = k;
      }
    }
    if (v_best < best + 1.0 && d.squaredNorm() > 0.0) {  // refine only where it can matter
      const double lo = std::max(k_best - 1, 0) / static_cast<double>(samples);
      const double hi = std::min(k_best + 1, samples) / static_cast<double>(samples);
      v_best = std::min(v_best, golden_section_min(f, lo, hi, 80));
    }
    best = std::min(best, v_best);
  }
  return best;
}

/// Unsigned distance from a point to the surface, by brute force.
inline double reference_point_surface(const Vec3& p, const TriangleMesh& m) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    best = std::min(best, reference_point_triangle(p, m.vertices_m[t[0]], m.vertices_m[t[1]], m.vertices_m[t[2]]));
  }
  return best;
}

inline constexpr int kMeshKinds = 7;
inline constexpr const char* kMeshKindNames[kMeshKinds] = {
    "general", "near a vertex", "near an edge", "near a face", "parallel to a face", "crossing", "point"};

/// A capsule of the given kind about the mesh (extent ~ its bounding sphere): lengths 1 mm ..
/// the sphere's diameter, radius 0 .. 5 % of the sphere's radius.
inline Capsule random_mesh_capsule(std::mt19937_64& rng, const MeshObstacle& mesh, int kind) {
  const TriangleMesh& m = mesh.mesh();
  const Sphere& s = mesh.bounding_sphere();
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> tri_of(0, m.triangles.size() - 1);
  const auto& t = m.triangles[tri_of(rng)];
  const Vec3 p0 = m.vertices_m[t[0]], p1 = m.vertices_m[t[1]], p2 = m.vertices_m[t[2]];
  const Vec3 n = (p1 - p0).cross(p2 - p0).normalized();
  const double scale = s.radius_m;
  const double off = scale * log_uniform(rng, -9.0, -0.5) * (std::bernoulli_distribution(0.5)(rng) ? 1.0 : -1.0);
  const double len = scale * log_uniform(rng, -3.0, 0.3);
  const double radius = kind == 0 ? 0.0 : 0.05 * scale * u01(rng);
  Vec3 dir = random_unit(rng);
  Vec3 a;
  switch (kind) {
    case 1:
      a = p0 + std::abs(off) * random_unit(rng);
      break;
    case 2: {
      const double w = u01(rng);
      a = p0 + w * (p1 - p0) + std::abs(off) * random_unit(rng);
      break;
    }
    case 3: {
      double x = u01(rng), y = u01(rng);
      if (x + y > 1.0) x = 1.0 - x, y = 1.0 - y;
      a = p0 + x * (p1 - p0) + y * (p2 - p0) + off * n;
      break;
    }
    case 4: {
      double x = u01(rng), y = u01(rng);
      if (x + y > 1.0) x = 1.0 - x, y = 1.0 - y;
      a = p0 + x * (p1 - p0) + y * (p2 - p0) + off * n;
      dir = (dir - dir.dot(n) * n).normalized();
      break;
    }
    case 5: {  // through a face point
      double x = u01(rng), y = u01(rng);
      if (x + y > 1.0) x = 1.0 - x, y = 1.0 - y;
      const Vec3 hit = p0 + x * (p1 - p0) + y * (p2 - p0);
      a = hit - u01(rng) * len * dir;
      break;
    }
    case 6:
      a = s.center_m + 1.3 * scale * Vec3(2 * u01(rng) - 1, 2 * u01(rng) - 1, 2 * u01(rng) - 1);
      return {a, a, radius};
    default:
      a = s.center_m + 1.3 * scale * Vec3(2 * u01(rng) - 1, 2 * u01(rng) - 1, 2 * u01(rng) - 1);
      break;
  }
  return {a, a + len * dir, radius};
}

}  // namespace apfstar::test
