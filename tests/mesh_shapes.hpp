// Triangle meshes generated in code, for the mesh tests and the mesh benchmark: a cube, an open
// box, a torus, a sphere; and the independent references the tests judge the mesh kernels by
// (point-triangle distance by projection, the generalized winding number).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>

#include "apfstar/geometry/distance.hpp"
#include "apfstar/geometry/mesh_primitives.hpp"
#include "apfstar/geometry/triangle_mesh.hpp"

namespace apfstar::test {

/// The cube [-h, h]^3, 12 triangles, counter-clockwise seen from outside.
inline TriangleMesh cube_mesh(double h = 1.0) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices_m.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  // Faces as quads (outward), split into two triangles each.
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

/// The cube without its top face (z = +h): an open box, 10 triangles.
inline TriangleMesh open_box_mesh(double h = 1.0) {
  TriangleMesh m = cube_mesh(h);
  m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);  // the quad {4, 5, 7, 6}
  return m;
}

/// The library's torus (apfstar/geometry/mesh_primitives.hpp), under the tests' name.
using ::apfstar::torus_mesh;

/// A UV sphere: nu meridians, nv parallels (poles as single vertices), outward.
inline TriangleMesh sphere_mesh(double radius, int nu, int nv, const Vec3& centre = Vec3::Zero()) {
  TriangleMesh m;
  m.vertices_m.push_back(centre + Vec3(0, 0, radius));
  for (int j = 1; j < nv; ++j) {
    const double v = kPi * j / nv;
    for (int i = 0; i < nu; ++i) {
      const double u = 2.0 * kPi * i / nu;
      m.vertices_m.push_back(centre + radius * Vec3(std::sin(v) * std::cos(u), std::sin(v) * std::sin(u), std::cos(v)));
    }
  }
  m.vertices_m.push_back(centre + Vec3(0, 0, -radius));
  const auto ring = [&](int j, int i) { return static_cast<std::uint32_t>(1 + (j - 1) * nu + (i + nu) % nu); };
  const auto south = static_cast<std::uint32_t>(m.vertices_m.size() - 1);
  for (int i = 0; i < nu; ++i) {
    m.triangles.push_back({0, ring(1, i), ring(1, i + 1)});
    for (int j = 1; j + 1 < nv; ++j) {
      m.triangles.push_back({ring(j, i), ring(j + 1, i), ring(j + 1, i + 1)});
      m.triangles.push_back({ring(j, i), ring(j + 1, i + 1), ring(j, i + 1)});
    }
    m.triangles.push_back({ring(nv - 1, i), south, ring(nv - 1, i + 1)});
  }
  return m;
}

/// Distance from p to the triangle (a, b, c), written independently of the kernel: the
/// projection onto the plane when its barycentric coordinates (solved from the 2x2 normal
/// equations) are all >= 0, else the nearest of the three edges.
inline double reference_point_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e0 = b - a;
  const Vec3 e1 = c - a;
  const Vec3 w = p - a;
  const double a00 = e0.dot(e0), a01 = e0.dot(e1), a11 = e1.dot(e1);
  const double b0 = w.dot(e0), b1 = w.dot(e1);
  const double det = a00 * a11 - a01 * a01;
  const double s = (a11 * b0 - a01 * b1) / det;
  const double t = (a00 * b1 - a01 * b0) / det;
  if (s >= 0.0 && t >= 0.0 && s + t <= 1.0) return (p - (a + s * e0 + t * e1)).norm();
  return std::min({point_segment_distance(a, b, p), point_segment_distance(b, c, p), point_segment_distance(c, a, p)});
}

/// Generalized winding number of the closed mesh around p (Van Oosterom and Strackee's solid
/// angle of each triangle, summed, over 4 pi): 1 inside a consistently outward solid, 0 outside.
inline double winding_number(const TriangleMesh& m, const Vec3& p) {
  double sum = 0.0;
  for (const auto& t : m.triangles) {
    const Vec3 a = m.vertices_m[t[0]] - p;
    const Vec3 b = m.vertices_m[t[1]] - p;
    const Vec3 c = m.vertices_m[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += 2.0 * std::atan2(num, den);
  }
  return sum / (4.0 * kPi);
}

/// The mesh as an ASCII STL file at `path` (17 digits: it reads back exactly); returns the path.
inline std::string write_ascii_stl(const std::string& path, const TriangleMesh& m) {
  std::ofstream f(path);
  f.precision(17);
  f << "solid part\n";
  for (const auto& t : m.triangles) {
    f << " facet normal 0 0 0\n  outer loop\n";
    for (const auto i : t) {
      f << "   vertex " << m.vertices_m[i].x() << " " << m.vertices_m[i].y() << " " << m.vertices_m[i].z() << "\n";
    }
    f << "  endloop\n endfacet\n";
  }
  f << "endsolid part\n";
  return path;
}

}  // namespace apfstar::test
