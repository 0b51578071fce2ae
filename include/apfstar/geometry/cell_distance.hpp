// Exact distance kernels from a link capsule to the cell's obstacle shapes (cell_shapes.hpp):
// cuboid, flat-capped cylinder, capsule and half-space. Metres.
//
// What is computed
// Every kernel returns  distance_m = min over the capsule's axis points x of sdf(x) - r,
// where sdf is the obstacle's signed distance function (Euclidean distance outside, minus the
// depth below the nearest face inside) and r the capsule's radius. So:
// - apart: distance_m > 0 is the exact surface-to-surface distance;
// - intersecting: distance_m <= 0; it is minus the penetration depth of the capsule's deepest
//   ball (the ball of radius r about the deepest axis point). That is a lower bound on the
//   capsule's own penetration depth (minimum translation distance), equal to it whenever that
//   ball is what must be pushed out (e.g. a capsule across a floor, a link in a thin wall).
// This is the convention of capsule_sphere_distance and capsule_capsule_distance (distance.hpp),
// whose values are exactly this quantity for a sphere and a capsule obstacle.
//
// Points (CellDistance): on_first_m is that axis point, on_second_m the obstacle's surface point
// nearest to it, normal the obstacle's outward unit normal there (the gradient of sdf at
// on_first_m, the direction that moves the link out), with on_first = on_second + (d + r) normal.
// Unlike SurfaceDistance the second point is a SURFACE point (a box or a plane has no centre);
// the normal is what the repulsion gradient needs, and it is defined even where the two points
// coincide (an axis touching the surface).
//
// Methods (t is the segment parameter, x(t) = a + t (b - a), t in [0, 1]):
// - The intersection verdict is decided first, by clipping the segment to the shape (slabs for
//   the box, the cap slab and then the closest approach to the axis for the cylinder).
// - Apart: f(t) = dist(x(t), shape)^2 is convex and C1 (f' = 2 (x - proj x) . (b - a) is
//   continuous and non-decreasing), and piecewise simple between the breakpoints where a clamp
//   of the projection switches (a coordinate reaching a face plane, the axis distance reaching
//   the cylinder's radius). f' at the sorted breakpoints brackets the one piece holding the
//   minimiser, which is then found in closed form: a quadratic on every piece of the box, the
//   distance to a plane or the closest approach to the axis on the cylinder's cap and side
//   pieces. Exact up to rounding; no sampling, no iteration.
//   The one exception is the cylinder's rim piece (the point is both beyond a cap plane and
//   outside the radius: distance to a circle, whose stationarity condition is a quartic). There
//   f is smooth and convex and the root of f' is found by Newton's method safeguarded by
//   bisection of the bracket, until a Newton step is below 1e-7 in t (or the bracket below 4
//   ulps): quadratic convergence leaves |t - t*| ~ 1e-14 after that step. Because f is convex
//   and f'(t*) = 0, f(t) - f(t*) <= |f'(t)| |t - t*| ~ f'' |t - t*|^2, far below the rounding
//   of f; and the distance is evaluated at a real point of the segment, so it is never below
//   the true one by more than rounding. Measured against brute force:
//   tests/geometry/cell_distance_test.cpp (1e-9 m, worst seen ~1e-15 m).
// - Intersecting: sdf(x(t)) inside the shape is a max of simple functions of t (the box: the
//   six linear |x_i| - h_i; the cylinder: rho(t) - R, convex, and the two linear cap terms);
//   outside the shape that max is positive, so its minimum over [0, 1] is the deepest value.
//   The minimum of a max of such functions lies at an end of [0, 1], at one function's own
//   minimiser or where two of them cross; all those candidates are computed in closed form
//   (for the cylinder the crossings of rho with a linear term are the roots of a quadratic,
//   polished by one Newton step on the unsquared equation) and the max is evaluated at each.
//   Exact up to rounding.
// - Half-space: sdf is linear along the segment, so its minimum is at an end point.
//
// Preconditions: those of cell_shapes.hpp. No NaN for any finite input that meets them,
// zero-length capsule axes included.
#pragma once

#include <algorithm>
#include <cmath>

#include "apfstar/core/types.hpp"
#include "apfstar/geometry/cell_shapes.hpp"
#include "apfstar/geometry/detail/cell_box.hpp"
#include "apfstar/geometry/detail/cell_cylinder.hpp"
#include "apfstar/geometry/distance.hpp"
#include "apfstar/geometry/shapes.hpp"

namespace apfstar {

/// Signed distance from a capsule to an obstacle shape, its witness points and the normal.
struct CellDistance {
  double distance_m;  ///< min over the axis of sdf - capsule radius: > 0 apart, <= 0 intersecting
  Vec3 on_first_m;    ///< the capsule's axis point where that minimum is attained
  Vec3 on_second_m;   ///< the obstacle's surface point nearest to on_first_m
  Vec3 normal;        ///< outward unit normal of the obstacle at on_second_m (sdf's gradient)
};

/// Capsule to oriented box: exact (see the header).
[[nodiscard]] inline CellDistance capsule_cuboid_distance(const Capsule& c, const Cuboid& box) noexcept {
  const Mat3 to_box = box.rotation.transpose();
  const Vec3 axis = c.b_m - c.a_m;
  const Vec3 a = to_box * (c.a_m - box.center_m);
  const Vec3 d = to_box * axis;
  const Vec3& h = box.half_size_m;
  const bool meets = detail::segment_meets_box(a, d, h);
  const double t =
      meets ? detail::segment_box_deepest_parameter(a, d, h) : detail::segment_box_apart_parameter(a, d, h);
  Vec3 surface;
  Vec3 normal;
  const double sdf = detail::box_surface_point(a + t * d, h, surface, normal);
  // A segment that meets the box is never reported apart, whatever the rounding of sdf.
  return {(meets ? std::min(sdf, 0.0) : sdf) - c.radius_m, c.a_m + t * axis, box.center_m + box.rotation * surface,
          box.rotation * normal};
}

/// Capsule to flat-capped cylinder: exact but for the rim piece's converged Newton iteration
/// (see the header). A zero-length cylinder is taken as a disc across z.
[[nodiscard]] inline CellDistance capsule_cylinder_distance(const Capsule& c, const Cylinder& cyl) noexcept {
  const Vec3 centre = 0.5 * (cyl.from_m + cyl.to_m);
  const Vec3 along = cyl.to_m - cyl.from_m;
  const double length = along.norm();
  const Vec3 u = length > 0.0 ? Vec3(along / length) : Vec3::UnitZ();
  const double half_length = 0.5 * length;
  const Vec3 axis = c.b_m - c.a_m;
  const detail::CylinderSegment s(c.a_m - centre, axis, u);
  const bool meets = detail::segment_meets_cylinder(s, half_length, cyl.radius_m);
  const double t = meets ? detail::segment_cylinder_deepest_parameter(s, half_length, cyl.radius_m)
                         : detail::segment_cylinder_apart_parameter(s, half_length, cyl.radius_m);
  const Vec3 on_axis = c.a_m + t * axis;
  Vec3 surface;
  Vec3 normal;
  const double sdf = detail::cylinder_surface_point(on_axis - centre, u, half_length, cyl.radius_m, surface, normal);
  return {(meets ? std::min(sdf, 0.0) : sdf) - c.radius_m, on_axis, centre + surface, normal};
}

/// Capsule to half-space: the nearer end point's signed plane distance minus the radius. A
/// segment parallel to the plane reports its end a.
[[nodiscard]] inline CellDistance capsule_half_space_distance(const Capsule& c, const HalfSpace& hs) noexcept {
  const double sa = (c.a_m - hs.point_m).dot(hs.normal);
  const double sb = (c.b_m - hs.point_m).dot(hs.normal);
  const bool use_b = sb < sa;
  const Vec3& p = use_b ? c.b_m : c.a_m;
  const double sdf = use_b ? sb : sa;
  return {sdf - c.radius_m, p, p - sdf * hs.normal, hs.normal};
}

/// Capsule to capsule obstacle, in this header's convention (capsule_capsule_distance, with the
/// obstacle's surface point and the normal). Touching axes take the normal across both axes.
[[nodiscard]] inline CellDistance capsule_capsule_cell_distance(const Capsule& c, const Capsule& obstacle) noexcept {
  const SegmentClosestPoints p = segment_segment_closest(c.a_m, c.b_m, obstacle.a_m, obstacle.b_m);
  Vec3 normal;
  if (p.distance_m > 0.0) {
    normal = (p.on_first_m - p.on_second_m) / p.distance_m;
  } else {
    const Vec3 d1 = c.b_m - c.a_m;
    const Vec3 d2 = obstacle.b_m - obstacle.a_m;
    const Vec3 across = d1.cross(d2);
    normal = across.squaredNorm() > 0.0 ? Vec3(across.normalized())
             : d2.squaredNorm() > 0.0   ? detail::any_perpendicular(d2.normalized())
             : d1.squaredNorm() > 0.0   ? detail::any_perpendicular(d1.normalized())
                                        : Vec3::UnitX();
  }
  return {p.distance_m - c.radius_m - obstacle.radius_m, p.on_first_m, p.on_second_m + obstacle.radius_m * normal,
          normal};
}

}  // namespace apfstar
