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

namespace detail {

/// A unit vector perpendicular to the unit vector u.
[[nodiscard]] inline Vec3 any_perpendicular(const Vec3& u) noexcept {
  Eigen::Index least = 0;
  u.cwiseAbs().minCoeff(&least);
  return Vec3::Unit(least).cross(u).normalized();
}

/// Sorts n <= 6 values ascending (insertion sort: the lists are that short).
inline void sort_short(double* v, int n) noexcept {
  for (int i = 1; i < n; ++i) {
    const double x = v[i];
    int j = i - 1;
    for (; j >= 0 && v[j] > x; --j) v[j + 1] = v[j];
    v[j + 1] = x;
  }
}

/// Real roots of c2 t^2 + 2 c1 t + c0 = 0 appended to roots (n updated). With a negative
/// discriminant the vertex -c1 / c2 is appended instead: an extra candidate is harmless
/// wherever this is used, and it catches tangencies lost to rounding.
inline void quadratic_roots(double c2, double c1, double c0, double* roots, int& n) noexcept {
  if (c2 == 0.0) {
    if (c1 != 0.0) roots[n++] = -c0 / (2.0 * c1);
    return;
  }
  const double disc = c1 * c1 - c2 * c0;
  if (!(disc > 0.0)) {
    roots[n++] = -c1 / c2;
    return;
  }
  const double q = -(c1 + std::copysign(std::sqrt(disc), c1));  // no cancellation
  roots[n++] = q / c2;
  if (q != 0.0) roots[n++] = c0 / q;
}

// ---- Box, in its own frame: [-h, h]; a segment a + t d.

/// Signed distance of p to the box, its nearest surface point and outward normal.
inline double box_surface_point(const Vec3& p, const Vec3& h, Vec3& surface, Vec3& normal) noexcept {
  const Vec3 clamped = p.cwiseMax(-h).cwiseMin(h);
  const Vec3 out = p - clamped;
  const double out2 = out.squaredNorm();
  if (out2 > 0.0) {
    const double d = std::sqrt(out2);
    surface = clamped;
    normal = out / d;
    return d;
  }
  // Inside or on the surface: the nearest face is the axis with the largest |p_i| - h_i.
  Eigen::Index k = 0;
  const double depth = (p.cwiseAbs() - h).maxCoeff(&k);
  const double side = p[k] < 0.0 ? -1.0 : 1.0;
  surface = p;
  surface[k] = side * h[k];
  normal = side * Vec3::Unit(k);
  return depth;
}

/// Does the segment meet the box? (Slab clipping.)
[[nodiscard]] inline bool segment_meets_box(const Vec3& a, const Vec3& d, const Vec3& h) noexcept {
  double t0 = 0.0;
  double t1 = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (std::abs(a[i]) > h[i]) return false;
      continue;
    }
    double ta = (-h[i] - a[i]) / d[i];
    double tb = (h[i] - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

/// The parameter minimising the distance of a segment that misses the box (see the header).
[[nodiscard]] inline double segment_box_apart_parameter(const Vec3& a, const Vec3& d, const Vec3& h) noexcept {
  const auto slope = [&](double t) {  // f'(t) / 2
    const Vec3 p = a + t * d;
    return (p - p.cwiseMax(-h).cwiseMin(h)).dot(d);
  };
  double breaks[6];
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (const double face : {-h[i], h[i]}) {
      const double t = (face - a[i]) / d[i];
      if (t > 0.0 && t < 1.0) breaks[n++] = t;
    }
  }
  sort_short(breaks, n);
  if (slope(0.0) >= 0.0) return 0.0;
  double lo = 0.0;
  double hi = 1.0;
  for (int k = 0; k < n; ++k) {
    if (slope(breaks[k]) >= 0.0) {
      hi = breaks[k];
      break;
    }
    lo = breaks[k];
  }
  // On [lo, hi] the clamped coordinates are fixed; f is a quadratic there.
  const double mid = 0.5 * (lo + hi);
  double num = 0.0;
  double den = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double pm = a[i] + mid * d[i];
    if (pm > h[i]) {
      num += d[i] * (a[i] - h[i]);
      den += d[i] * d[i];
    } else if (pm < -h[i]) {
      num += d[i] * (a[i] + h[i]);
      den += d[i] * d[i];
    }
  }
  if (!(den > 0.0)) return lo;  // f constant on the piece
  return std::clamp(-num / den, lo, hi);
}

/// The parameter of the deepest point of a segment that meets the box: the minimiser of
/// max_i |a_i + t d_i| - h_i, at an end or where two of its six lines cross.
[[nodiscard]] inline double segment_box_deepest_parameter(const Vec3& a, const Vec3& d, const Vec3& h) noexcept {
  const auto depth = [&](double t) { return ((a + t * d).cwiseAbs() - h).maxCoeff(); };
  double slope[6];
  double offset[6];
  for (int i = 0; i < 3; ++i) {
    slope[2 * i] = d[i];
    offset[2 * i] = a[i] - h[i];
    slope[2 * i + 1] = -d[i];
    offset[2 * i + 1] = -a[i] - h[i];
  }
  double best_t = 0.0;
  double best = depth(0.0);
  const auto consider = [&](double t) {
    const double v = depth(t);
    if (v < best) {
      best = v;
      best_t = t;
    }
  };
  consider(1.0);
  for (int j = 0; j < 6; ++j) {
    for (int k = j + 1; k < 6; ++k) {
      if (slope[j] == slope[k]) continue;
      const double t = (offset[k] - offset[j]) / (slope[j] - slope[k]);
      if (t > 0.0 && t < 1.0) consider(t);
    }
  }
  return best_t;
}

// ---- Cylinder, relative to its centre: unit axis u, half length H, radius R.

/// Signed distance of w (relative to the centre) to the cylinder, its nearest surface point
/// (relative to the centre) and outward normal.
inline double cylinder_surface_point(const Vec3& w, const Vec3& u, double half_length, double radius, Vec3& surface,
                                     Vec3& normal) noexcept {
  const double z = w.dot(u);
  const Vec3 perp = w - z * u;
  const double rho = perp.norm();
  const double side = z < 0.0 ? -1.0 : 1.0;
  const Vec3 radial = rho > 0.0 ? Vec3(perp / rho) : any_perpendicular(u);
  const double beyond_cap = std::abs(z) - half_length;
  const double beyond_side = rho - radius;
  if (beyond_cap > 0.0 || beyond_side > 0.0) {
    const double ez = std::max(beyond_cap, 0.0);
    const double er = std::max(beyond_side, 0.0);
    const double d = std::sqrt(ez * ez + er * er);  // (not std::hypot: several times slower, and no overflow here)
    surface = side * std::min(std::abs(z), half_length) * u + std::min(rho, radius) * radial;
    normal = (ez * side * u + er * radial) / d;
    return d;
  }
  if (beyond_side >= beyond_cap) {  // the side is nearer
    surface = z * u + radius * radial;
    normal = radial;
    return beyond_side;
  }
  surface = side * half_length * u + perp;
  normal = side * u;
  return beyond_cap;
}

/// The segment w0 + t d relative to the cylinder's centre, split into axial and radial parts:
/// z(t) = z0 + t dz, radial(t) = q0 + t q, |radial(t)|^2 = qq t^2 + 2 q0q t + q0q0.
struct CylinderSegment {
  CylinderSegment(const Vec3& w0, const Vec3& d, const Vec3& u)
      : z0(w0.dot(u)),
        dz(d.dot(u)),
        q0(w0 - z0 * u),
        q(d - dz * u),
        qq(q.squaredNorm()),
        q0q(q0.dot(q)),
        q0q0(q0.squaredNorm()) {}
  [[nodiscard]] double z(double t) const noexcept { return z0 + t * dz; }
  [[nodiscard]] double rho(double t) const noexcept { return (q0 + t * q).norm(); }
  /// The parameter of the closest approach to the axis within [lo, hi].
  [[nodiscard]] double nearest_axis(double lo, double hi) const noexcept {
    return qq > 0.0 ? std::clamp(-q0q / qq, lo, hi) : lo;
  }

  double z0, dz;
  Vec3 q0, q;
  double qq, q0q, q0q0;
};

/// Does the segment meet the cylinder? Clip to the cap slab, then the closest approach to the axis.
[[nodiscard]] inline bool segment_meets_cylinder(const CylinderSegment& s, double half_length, double radius) noexcept {
  double t0 = 0.0;
  double t1 = 1.0;
  if (s.dz == 0.0) {
    if (std::abs(s.z0) > half_length) return false;
  } else {
    double ta = (-half_length - s.z0) / s.dz;
    double tb = (half_length - s.z0) / s.dz;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return (s.q0 + s.nearest_axis(t0, t1) * s.q).squaredNorm() <= radius * radius;
}

/// The parameter of the deepest point of a segment that meets the cylinder: the minimiser of
/// max(rho(t) - R, z(t) - H, -z(t) - H) (see the header).
[[nodiscard]] inline double segment_cylinder_deepest_parameter(const CylinderSegment& s, double half_length,
                                                               double radius) noexcept {
  const auto depth = [&](double t) { return std::max(s.rho(t) - radius, std::abs(s.z(t)) - half_length); };
  double cand[12];
  int n = 0;
  cand[n++] = 1.0;
  cand[n++] = s.nearest_axis(0.0, 1.0);
  if (s.dz != 0.0) cand[n++] = -s.z0 / s.dz;  // the two cap terms cross
  // rho(t) - R = side z(t) - H  <=>  rho(t) = k0 + k1 t, squared: a quadratic.
  for (const double side : {-1.0, 1.0}) {
    const double k0 = radius - half_length + side * s.z0;
    const double k1 = side * s.dz;
    const int first = n;
    quadratic_roots(s.qq - k1 * k1, s.q0q - k0 * k1, s.q0q0 - k0 * k0, cand, n);
    for (int i = first, end = n; i < end; ++i) {  // one Newton step on rho(t) - k0 - k1 t
      const double t = cand[i];
      const double rho = s.rho(t);
      const double slope = rho > 0.0 ? (s.q0q + s.qq * t) / rho - k1 : 0.0;
      if (slope != 0.0) cand[n++] = t - (rho - k0 - k1 * t) / slope;
    }
  }
  double best_t = 0.0;
  double best = depth(0.0);
  for (int i = 0; i < n; ++i) {
    const double t = cand[i];
    if (!(t > 0.0 && t <= 1.0)) continue;
    const double v = depth(t);
    if (v < best) {
      best = v;
      best_t = t;
    }
  }
  return best_t;
}

/// The parameter minimising the distance of a segment that misses the cylinder (see the header).
[[nodiscard]] inline double segment_cylinder_apart_parameter(const CylinderSegment& s, double half_length,
                                                             double radius) noexcept {
  const auto slope = [&](double t) {  // f'(t) / 2 = (x - proj x) . d
    const double z = s.z(t);
    const Vec3 radial = s.q0 + t * s.q;
    const double rho = radial.norm();
    const double ez = std::max(std::abs(z) - half_length, 0.0);
    const double er = rho > radius ? (rho - radius) / rho : 0.0;
    return (z < 0.0 ? -ez : ez) * s.dz + er * radial.dot(s.q);
  };
  double breaks[6];
  int n = 0;
  if (s.dz != 0.0) {
    breaks[n++] = (-half_length - s.z0) / s.dz;
    breaks[n++] = (half_length - s.z0) / s.dz;
  }
  if (s.qq > 0.0) {
    const double disc = s.q0q * s.q0q - s.qq * (s.q0q0 - radius * radius);
    if (disc > 0.0) quadratic_roots(s.qq, s.q0q, s.q0q0 - radius * radius, breaks, n);
  }
  int kept = 0;
  for (int i = 0; i < n; ++i) {
    if (breaks[i] > 0.0 && breaks[i] < 1.0) breaks[kept++] = breaks[i];
  }
  sort_short(breaks, kept);
  if (slope(0.0) >= 0.0) return 0.0;
  double lo = 0.0;
  double hi = 1.0;
  for (int k = 0; k < kept; ++k) {
    if (slope(breaks[k]) >= 0.0) {
      hi = breaks[k];
      break;
    }
    lo = breaks[k];
  }
  const double mid = 0.5 * (lo + hi);
  const double z_mid = s.z(mid);
  const bool beyond_cap = std::abs(z_mid) > half_length;
  const bool beyond_side = s.rho(mid) > radius;
  if (!beyond_cap) return s.nearest_axis(lo, hi);  // side piece (or, by rounding, inside)
  const double cap_z = z_mid < 0.0 ? -half_length : half_length;
  if (!beyond_side) {  // cap piece: the distance to the cap plane
    return s.dz != 0.0 ? std::clamp((cap_z - s.z0) / s.dz, lo, hi) : lo;
  }
  // Rim piece: f(t) = (rho - R)^2 + (z - cap_z)^2, smooth and convex; safeguarded Newton on f'.
  // Stop after a Newton step below 1e-7 (in t): with quadratic convergence the t error left is
  // ~1e-14, and the distance error is second order in it (f' = 0 at t*), so at rounding level.
  constexpr double kStep = 4.0 * 2.220446049250313e-16;
  constexpr double kNewtonStop = 1e-7;
  double t = mid;
  for (int iter = 0; iter < 100 && hi - lo > kStep; ++iter) {
    const double rho = s.rho(t);
    if (!(rho > 0.0)) break;
    const double rho1 = (s.q0q + s.qq * t) / rho;  // rho'
    const double g = (rho - radius) * rho1 + (s.z(t) - cap_z) * s.dz;
    if (g == 0.0) break;
    (g < 0.0 ? lo : hi) = t;
    const double g1 = rho1 * rho1 + (rho - radius) * (s.qq - rho1 * rho1) / rho + s.dz * s.dz;
    const double step = g1 > 0.0 ? g / g1 : 0.0;
    const double next = t - step;
    if (g1 > 0.0 && next > lo && next < hi) {
      t = next;
      if (std::abs(step) <= kNewtonStop) break;
    } else {
      t = 0.5 * (lo + hi);
    }
  }
  return t;
}

}  // namespace detail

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
