// The mesh obstacle's queries: the nearest-point search, ray parity and the capsule distance (its
// build is triangle_mesh_build.cpp). The methods are stated in the header.
#include "apfstar/geometry/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

#include "apfstar/geometry/distance.hpp"

namespace apfstar {

namespace {

constexpr int kMaxDepth = 64;  // a median split halves the range: depth ~log2(n), far below this

/// The point of triangle (a, b, c) with unit normal n nearest to p (Ericson 5.1.5; the interior
/// case projects onto the plane, which does not cancel as the barycentric form does).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) noexcept {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  return p - ap.dot(n) * n;
}

/// Is x (on the triangle's plane) inside the closed triangle? The three edge functions.
bool in_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) noexcept {
  return (b - a).cross(x - a).dot(n) >= 0.0 && (c - b).cross(x - b).dot(n) >= 0.0 && (a - c).cross(x - c).dot(n) >= 0.0;
}

struct Candidate {
  double d2;
  Vec3 on_segment, on_triangle;
};

/// Squared distance between the segment p + t d and the triangle, with the closest points: the
/// segment crosses the triangle (0), else the minimum is between an end point and the triangle or
/// between the segment and an edge (both convex: a minimum in both interiors would be a crossing).
Candidate segment_triangle(const Vec3& p, const Vec3& d, bool point, const Vec3& a, const Vec3& b, const Vec3& c,
                           const Vec3& n) noexcept {
  Candidate best;
  {
    const Vec3 q = closest_on_triangle(p, a, b, c, n);
    best = {(p - q).squaredNorm(), p, q};
  }
  if (point) return best;
  const double sp = (p - a).dot(n);
  const double sq = sp + d.dot(n);
  if (((sp <= 0.0 && sq >= 0.0) || (sp >= 0.0 && sq <= 0.0)) && sp != sq) {
    const Vec3 x = p + (sp / (sp - sq)) * d;
    if (in_triangle(x, a, b, c, n)) return {0.0, x, x - (x - a).dot(n) * n};
  }
  const Vec3 e = p + d;
  {
    const Vec3 q = closest_on_triangle(e, a, b, c, n);
    const double d2 = (e - q).squaredNorm();
    if (d2 < best.d2) best = {d2, e, q};
  }
  const Vec3* v[4] = {&a, &b, &c, &a};
  for (int k = 0; k < 3; ++k) {
    const Vec3& e0 = *v[k];
    const Vec3& e1 = *v[k + 1];
    double s = 0.0;
    double t = 0.0;
    detail::segment_segment_parameters(p, d, e0, e1, e1 - e0, s, t);
    const Vec3 x = p + s * d;
    const Vec3 y = e0 + t * (e1 - e0);
    const double d2 = (x - y).squaredNorm();
    if (d2 < best.d2) best = {d2, x, y};
  }
  return best;
}

/// A lower bound on the squared distance from the segment a + t d (its box [seg_lo, seg_hi]) to
/// anything in the box [lo, hi]: the larger of the gap between the two boxes and the gap along
/// the axis n from x, the segment's point nearest the box's centre c, to c. Every segment point y
/// has (y - x) . n <= 0 (x is a projection onto a convex set), every box point is at least
/// |c - x| - sum |n_i| h_i beyond x along n: a separating axis. The box gap alone is 0 for every
/// box a long diagonal link's box overlaps, which orders and prunes nothing.
double node_bound2(const Vec3& a, const Vec3& d, double inv_dd, const Vec3& seg_centre, const Vec3& seg_half,
                   const Vec3& centre, const Vec3& half) noexcept {
  const double gap2 = ((centre - seg_centre).cwiseAbs() - half - seg_half).cwiseMax(0.0).squaredNorm();
  const double u = detail::clamp01((centre - a).dot(d) * inv_dd);
  const Vec3 w = centre - (a + u * d);
  // The gap along n = w / |w| is |w| - s / |w| with s = sum |w_i| h_i; squared without a root.
  const double len2 = w.squaredNorm();
  const double s = w.cwiseAbs().dot(half);
  if (!(len2 > s)) return gap2;
  const double axis2 = (len2 - s) * (len2 - s) / len2;
  return std::max(gap2, axis2);
}

/// Fixed ray directions for parity: unit, no zero component, no two alike (so no ray runs along
/// an axis-aligned face or edge, the common case of exact hits).
const Vec3 kRays[3] = {Vec3(0.5773502691896258, 0.5970814739467418, 0.5569937812311473).normalized(),
                       Vec3(-0.6435942529055826, 0.3416407864998738, 0.6848609453052468).normalized(),
                       Vec3(0.2630084915932839, -0.8712163817591017, 0.4144710296208112).normalized()};

}  // namespace

MeshObstacle::Nearest MeshObstacle::nearest(const Vec3& a, const Vec3& d, double bound_m) const noexcept {
  Nearest out;
  const bool point = d.isZero(0.0);
  const Vec3 seg_centre = a + 0.5 * d;
  const Vec3 seg_half = 0.5 * d.cwiseAbs();
  const double dd = d.squaredNorm();
  const double inv_dd = dd > 0.0 ? 1.0 / dd : 0.0;
  double best2 = bound_m < std::numeric_limits<double>::infinity() ? bound_m * bound_m : bound_m;
  if (!(bound_m > 0.0)) best2 = 0.0;
  struct Item {
    std::uint32_t node;
    double lb2;
  };
  Item stack[2 * kMaxDepth];
  int top = 0;
  const double root2 = node_bound2(a, d, inv_dd, seg_centre, seg_half, nodes_[0].centre, nodes_[0].half);
  if (root2 < best2) stack[top++] = {0, root2};
  while (top > 0) {
    const Item item = stack[--top];
    if (!(item.lb2 < best2)) continue;
    const Node& node = nodes_[item.node];
    if (node.count > 0) {
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
        const Tri& t = tris_[k];
        // Cheap lower bounds before the exact test: the separating axis n from x, the segment's
        // point nearest the centroid c (the triangle's points lie at least |c - x| - max (c - v) . n
        // beyond x along n), and the triangle's plane when both ends are on one side of it.
        const double u = detail::clamp01((t.centre - a).dot(d) * inv_dd);
        const Vec3 w = t.centre - (a + u * d);
        const double len2 = w.squaredNorm();
        const double reach =
            std::max({(t.centre - t.a).dot(w), (t.centre - t.b).dot(w), (t.centre - t.c).dot(w)});  // times |w|
        if (len2 > reach && (len2 - reach) * (len2 - reach) >= best2 * len2) continue;
        const double sp = (a - t.a).dot(t.normal);
        const double sq = sp + d.dot(t.normal);
        if (sp * sq > 0.0) {
          const double lb = std::min(std::abs(sp), std::abs(sq));
          if (lb * lb >= best2) continue;
        }
        const Candidate c = segment_triangle(a, d, point, t.a, t.b, t.c, t.normal);
        if (c.d2 < best2) {
          best2 = c.d2;
          out.found = true;
          out.on_segment_m = c.on_segment;
          out.on_surface_m = c.on_triangle;
          out.triangle = k;
        }
      }
      continue;
    }
    const std::uint32_t left = item.node + 1;
    const std::uint32_t right = node.first;
    const double l2 = node_bound2(a, d, inv_dd, seg_centre, seg_half, nodes_[left].centre, nodes_[left].half);
    const double r2 = node_bound2(a, d, inv_dd, seg_centre, seg_half, nodes_[right].centre, nodes_[right].half);
    // The nearer child last, so it is taken first.
    const bool left_first = l2 <= r2;
    const Item near_item = left_first ? Item{left, l2} : Item{right, r2};
    const Item far_item = left_first ? Item{right, r2} : Item{left, l2};
    if (far_item.lb2 < best2) stack[top++] = far_item;
    if (near_item.lb2 < best2) stack[top++] = near_item;
  }
  if (out.found) out.distance_m = std::sqrt(best2);
  return out;
}

int MeshObstacle::crossings(const Vec3& p, const Vec3& dir) const noexcept {
  const Vec3 inv = dir.cwiseInverse();
  const auto hits_box = [&](const Node& n) {
    const Vec3 t0 = (n.centre - n.half - p).cwiseProduct(inv);
    const Vec3 t1 = (n.centre + n.half - p).cwiseProduct(inv);
    const double enter = t0.cwiseMin(t1).maxCoeff();
    const double leave = t0.cwiseMax(t1).minCoeff();
    return leave >= std::max(enter, 0.0);
  };
  int count = 0;
  std::uint32_t stack[2 * kMaxDepth];
  int top = 0;
  if (hits_box(nodes_[0])) stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t i = stack[--top];
    const Node& node = nodes_[i];
    if (node.count > 0) {
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
        // Moeller-Trumbore: a crossing at t > 0 with barycentrics in the closed triangle.
        const Tri& t = tris_[k];
        const Vec3 e1 = t.b - t.a;
        const Vec3 e2 = t.c - t.a;
        const Vec3 h = dir.cross(e2);
        const double det = e1.dot(h);
        if (det == 0.0) continue;  // the ray is parallel to the triangle's plane
        const double f = 1.0 / det;
        const Vec3 s = p - t.a;
        const double u = f * s.dot(h);
        if (u < 0.0 || u > 1.0) continue;
        const Vec3 q = s.cross(e1);
        const double v = f * dir.dot(q);
        if (v < 0.0 || u + v > 1.0) continue;
        if (f * e2.dot(q) > 0.0) ++count;
      }
      continue;
    }
    if (hits_box(nodes_[i + 1])) stack[top++] = i + 1;
    if (hits_box(nodes_[node.first])) stack[top++] = node.first;
  }
  return count;
}

bool MeshObstacle::contains(const Vec3& p) const noexcept {
  if (!closed_) return false;
  const Node& root = nodes_[0];
  if (((p - root.centre).cwiseAbs().array() > root.half.array()).any()) return false;
  const bool first = (crossings(p, kRays[0]) & 1) != 0;
  const bool second = (crossings(p, kRays[1]) & 1) != 0;
  if (first == second) return first;
  return (crossings(p, kRays[2]) & 1) != 0;
}

CellDistance capsule_mesh_distance(const Capsule& c, const MeshObstacle& mesh, double limit_m) noexcept {
  const Vec3 d = c.b_m - c.a_m;
  const double r = c.radius_m;
  const MeshObstacle::Nearest n = mesh.nearest(c.a_m, d, limit_m + r);
  const bool touches = n.found && n.distance_m == 0.0;
  if (mesh.closed()) {
    // Off the surface the whole axis is on one side: one end decides, both when a crossing could
    // be hidden by rounding. Touching, an end inside may be deeper than the touch.
    const bool in_a = mesh.contains(c.a_m);
    const bool near = touches || (n.found && n.distance_m <= mesh.touch_tolerance_m());
    const bool in_b = (near || !in_a) ? (near && mesh.contains(c.b_m)) : true;
    if (touches || in_a || in_b) {
      double depth = 0.0;
      Vec3 deep = Vec3::Zero();
      Vec3 surface = Vec3::Zero();
      for (int end = 0; end < 2; ++end) {
        if (!(end == 0 ? in_a : in_b)) continue;
        const Vec3& x = end == 0 ? c.a_m : c.b_m;
        const MeshObstacle::Nearest e = mesh.nearest(x, Vec3::Zero());
        if (e.distance_m > depth) {
          depth = e.distance_m;
          deep = x;
          surface = e.on_surface_m;
        }
      }
      if (depth > 0.0) return {-depth - r, deep, surface, (surface - deep) / depth};
      if (n.found) return {-r, n.on_segment_m, n.on_surface_m, mesh.normal(n.triangle)};
      // An end inside within rounding of the surface, nothing found below the limit: touching.
      const MeshObstacle::Nearest e = mesh.nearest(c.a_m, d);
      return {-r, e.on_segment_m, e.on_surface_m, mesh.normal(e.triangle)};
    }
  }
  if (!n.found) {
    const Sphere& s = mesh.bounding_sphere();
    const Vec3 out = c.a_m - s.center_m;
    const double len = out.norm();
    const Vec3 u = len > 0.0 ? Vec3(out / len) : Vec3::UnitZ();
    return {limit_m, c.a_m, s.center_m + s.radius_m * u, u};
  }
  if (!touches) {
    return {n.distance_m - r, n.on_segment_m, n.on_surface_m, (n.on_segment_m - n.on_surface_m) / n.distance_m};
  }
  // An open mesh met by the axis: the face normal, turned to the side of the axis's midpoint.
  Vec3 normal = mesh.normal(n.triangle);
  if ((c.a_m + 0.5 * d - n.on_surface_m).dot(normal) < 0.0) normal = -normal;
  return {-r, n.on_segment_m, n.on_surface_m, normal};
}

}  // namespace apfstar
