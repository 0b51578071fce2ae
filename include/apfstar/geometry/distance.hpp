// Exact distance kernels of the collision model: point-segment, segment-segment,
// capsule-sphere and capsule-capsule. Metres.
//
// These run in the innermost loop of the planner (every link capsule against every obstacle
// sphere, for every candidate configuration), so they are inline, allocate nothing and make no
// virtual calls. They are exact up to floating-point rounding: closed form, no iteration, no
// tolerance-driven early exit. (A branch-free variant of segment-segment that computes both
// edge candidates up front measured ~10 % slower on robot-scale pairs, so the clamping stays
// as two branches.) Measured cost, Release, one core at 2.1 GHz: capsule-sphere ~4 ns,
// capsule-capsule ~11 ns (bench/geometry_fcl_bench.cpp, against FCL).
//
// Conventions
// - A segment [a, b] is parametrised a + s (b - a), s in [0, 1].
// - Surface distances are signed: d = |axis-to-axis| - r1 - r2, so a negative value is the
//   penetration depth measured along the line joining the closest axis points. The points
//   returned are those closest AXIS points (a segment point, or a sphere centre), not surface
//   points: the planner wants the axis-to-axis direction for its repulsive gradient, and the
//   surface points follow from it when needed (p1 + r1 u, p2 - r2 u).
//
// Robustness
// - No NaN for any finite input: zero-length segments, parallel, collinear-overlapping and
//   crossing segments are all handled (the clamps below map NaN to 0 as a last line of defence).
// - Segment-segment solves the 2x2 normal equations through cross products
//   (Lagrange's identity: a e - b^2 = |d1 x d2|^2 and b f - c e = (d1 x d2).(d2 x r)), so the
//   determinant is computed without cancellation. With the textbook dot-product form, nearly
//   parallel segments lose the line-line parameter to cancellation (FCL 0.7 errs by up to
//   ~1e-8 m at angles near 1e-8 rad, see tests/geometry/distance_fcl_test.cpp); with this form
//   the error in the distance stays at the rounding level of the coordinates whatever the angle
//   (worst 1.5e-14 m against brute force over 100,000 adversarial pairs).
// - Valid for coordinates up to ~1e75 m (|d1 x d2|^2 is a product of four lengths).
#pragma once

#include <cmath>

#include "apfstar/core/types.hpp"
#include "apfstar/geometry/shapes.hpp"

namespace apfstar {

/// Closest points of two segments [a0, a1] and [b0, b1].
struct SegmentClosestPoints {
  double distance_m;  ///< |on_first_m - on_second_m| >= 0
  double s;           ///< on_first_m = a0 + s (a1 - a0), s in [0, 1]
  double t;           ///< on_second_m = b0 + t (b1 - b0), t in [0, 1]
  Vec3 on_first_m;
  Vec3 on_second_m;
};

/// Signed distance between two shapes and the closest points of their axes / centres.
struct SurfaceDistance {
  double distance_m;  ///< signed surface distance: negative = penetration depth
  Vec3 on_first_m;    ///< closest point of the first shape's axis (or its centre)
  Vec3 on_second_m;   ///< closest point of the second shape's axis (or its centre)
};

namespace detail {

/// Clamp to [0, 1]; NaN maps to 0 (every comparison with NaN is false). Two selects rather
/// than nested ones: the same values, in the form that lets the batch kernel's loop over
/// spheres (capsule_sphere_axis2_m2) vectorize.
[[nodiscard]] inline double clamp01(double x) noexcept {
  const double lo = x > 0.0 ? x : 0.0;
  return lo < 1.0 ? lo : 1.0;
}

/// Parameter of the point of the segment origin + u d, u in [0, 1], closest to p.
/// len2 = d.squaredNorm(), precomputed by the caller.
[[nodiscard]] inline double closest_parameter(const Vec3& origin, const Vec3& d, double len2, const Vec3& p) noexcept {
  return len2 > 0.0 ? clamp01((p - origin).dot(d) / len2) : 0.0;
}

/// Minimising parameters (s, t) of |a0 + s d1 - b0 - t d2| over [0,1]^2.
///
/// Method (Ericson, Real-Time Collision Detection, 5.1.9, with a cancellation-free solve):
/// 1. s0 = clamp(s*) where (s*, t*) is the minimiser over the two infinite lines; if the
///    lines are parallel any s0 is optimal along the valley (0 is taken), and if the second
///    segment is a point, s0 is the projection of that point.
/// 2. t = unclamped projection of a0 + s0 d1 onto line 2. If t is in [0,1] the KKT conditions
///    hold and (s0, t) is optimal. Otherwise the optimum lies on the edge t = 0 (or 1), where
///    s is the clamped projection of b0 (or b1) onto segment 1.
/// This is exact, not a heuristic: the squared distance is a convex quadratic on the square,
/// and in each branch the returned point satisfies its KKT conditions (the derivative along
/// the valley t = t(s) has the sign that makes the clamped s0 optimal, and a clamped t keeps
/// the t-derivative pointing out of the square after s is re-projected). tests/geometry/
/// distance_test.cpp confirms it against brute force on 100,000 adversarial pairs.
inline void segment_segment_parameters(const Vec3& a0, const Vec3& d1, const Vec3& b0, const Vec3& b1, const Vec3& d2,
                                       double& s, double& t) noexcept {
  const Vec3 r = a0 - b0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const Vec3 n = d1.cross(d2);
  const double denom = n.squaredNorm();  // = a e - b^2, without cancellation
  if (denom > 0.0) {
    s = clamp01(d2.cross(r).dot(n) / denom);  // (b f - c e) / (a e - b^2)
  } else if (e > 0.0) {
    s = 0.0;  // parallel (or first segment a point): every s0 leads to an optimum
  } else {
    s = closest_parameter(a0, d1, a, b0);  // second segment is a point
  }
  const double tn = (r + s * d1).dot(d2);  // (a0 + s d1 - b0) . d2
  t = e > 0.0 ? tn / e : 0.0;
  if (t < 0.0) {
    t = 0.0;
    s = closest_parameter(a0, d1, a, b0);
  } else if (t > 1.0) {
    t = 1.0;
    s = closest_parameter(a0, d1, a, b1);
  }
}

}  // namespace detail

/// Closest point of segment [a,b] to p: parameter in [0,1]. Zero-length segment -> 0.
[[nodiscard]] inline double closest_parameter_on_segment(const Vec3& a, const Vec3& b, const Vec3& p) noexcept {
  const Vec3 d = b - a;
  return detail::closest_parameter(a, d, d.squaredNorm(), p);
}

/// Distance from p to the segment [a, b].
[[nodiscard]] inline double point_segment_distance(const Vec3& a, const Vec3& b, const Vec3& p) noexcept {
  const Vec3 d = b - a;
  const double u = detail::closest_parameter(a, d, d.squaredNorm(), p);
  return (a + u * d - p).norm();
}

/// Exact closest points of two segments; robust for parallel, crossing, collinear-overlapping
/// and zero-length segments (no NaN ever).
[[nodiscard]] inline SegmentClosestPoints segment_segment_closest(const Vec3& a0, const Vec3& a1, const Vec3& b0,
                                                                  const Vec3& b1) noexcept {
  const Vec3 d1 = a1 - a0;
  const Vec3 d2 = b1 - b0;
  double s = 0.0;
  double t = 0.0;
  detail::segment_segment_parameters(a0, d1, b0, b1, d2, s, t);
  SegmentClosestPoints out{0.0, s, t, a0 + s * d1, b0 + t * d2};
  out.distance_m = (out.on_first_m - out.on_second_m).norm();
  return out;
}

/// Distance between the segments [a0, a1] and [b0, b1] (value only).
[[nodiscard]] inline double segment_segment_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0,
                                                     const Vec3& b1) noexcept {
  const Vec3 d1 = a1 - a0;
  const Vec3 d2 = b1 - b0;
  double s = 0.0;
  double t = 0.0;
  detail::segment_segment_parameters(a0, d1, b0, b1, d2, s, t);
  return ((a0 + s * d1) - (b0 + t * d2)).norm();
}

/// |closest(axis, centre) - centre| - rc - rs. on_first_m: the axis point, on_second_m: the centre.
[[nodiscard]] inline SurfaceDistance capsule_sphere_distance(const Capsule& c, const Sphere& s) noexcept {
  const Vec3 d = c.b_m - c.a_m;
  const double u = detail::closest_parameter(c.a_m, d, d.squaredNorm(), s.center_m);
  SurfaceDistance out{0.0, c.a_m + u * d, s.center_m};
  out.distance_m = (out.on_first_m - s.center_m).norm() - c.radius_m - s.radius_m;
  return out;
}

/// Axis-to-axis distance - r1 - r2. The points are the closest points of the two axes.
[[nodiscard]] inline SurfaceDistance capsule_capsule_distance(const Capsule& c1, const Capsule& c2) noexcept {
  const SegmentClosestPoints p = segment_segment_closest(c1.a_m, c1.b_m, c2.a_m, c2.b_m);
  return {p.distance_m - c1.radius_m - c2.radius_m, p.on_first_m, p.on_second_m};
}

/// Value-only capsule-sphere signed distance (same result as capsule_sphere_distance).
[[nodiscard]] inline double capsule_sphere_distance_m(const Capsule& c, const Sphere& s) noexcept {
  const Vec3 d = c.b_m - c.a_m;
  const double u = detail::closest_parameter(c.a_m, d, d.squaredNorm(), s.center_m);
  return ((c.a_m + u * d) - s.center_m).norm() - c.radius_m - s.radius_m;
}

/// A capsule's axis d = c.b_m - c.a_m (len2 = |d|^2) unpacked, for the pair loop's loops over
/// spheres.
struct CapsuleAxis {
  CapsuleAxis(const Capsule& c, const Vec3& d, double len2)
      : ax(c.a_m.x()),
        ay(c.a_m.y()),
        az(c.a_m.z()),
        dx(d.x()),
        dy(d.y()),
        dz(d.z()),
        // A zero-length axis gives u = 0 (closest_parameter); dividing by 1 instead keeps the
        // loops free of branches and the division from trapping, and the zero axis masks it.
        divisor(len2 > 0.0 ? len2 : 1.0) {}

  /// The squared distance from (x, y, z) to the axis: the same operations in the same order as
  /// capsule_sphere_distance_m, so sqrt of it minus the radii is that value bit for bit.
  [[nodiscard]] double squared_distance_m2(double x, double y, double z) const noexcept {
    const double q = (((x - ax) * dx + (y - ay) * dy) + (z - az) * dz) / divisor;
    const double u = detail::clamp01(q);
    const double ex = (ax + u * dx) - x, ey = (ay + u * dy) - y, ez = (az + u * dz) - z;
    return (ex * ex + ey * ey) + ez * ez;
  }

  double ax, ay, az, dx, dy, dz, divisor;
};

/// axis2_m2[k] = axis.squared_distance_m2 of sphere first + k's centre, for k < count: one
/// branch-free loop over the spheres, which vectorizes. Compiled for x86-64 and for AVX2 and
/// chosen when the program loads, so a portable binary computes four spheres per instruction
/// where the CPU can. The pair loop calls it from CollisionModel::kWideFrom spheres on.
void capsule_sphere_axis2_m2(const CapsuleAxis& axis, const SphereColumns& s, std::size_t first, std::size_t count,
                             double* axis2_m2) noexcept;

/// Value-only capsule-capsule signed distance (same result as capsule_capsule_distance).
[[nodiscard]] inline double capsule_capsule_distance_m(const Capsule& c1, const Capsule& c2) noexcept {
  return segment_segment_distance(c1.a_m, c1.b_m, c2.a_m, c2.b_m) - c1.radius_m - c2.radius_m;
}

}  // namespace apfstar
