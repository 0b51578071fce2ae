// A segment against a flat-capped cylinder about its centre: surface point, meeting test, closest and deepest
// parameters. Private to cell_distance.hpp (namespace apfstar::detail); the methods are stated there.
#pragma once

#include <algorithm>
#include <cmath>

#include "apfstar/geometry/detail/cell_common.hpp"

namespace apfstar::detail {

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

}  // namespace apfstar::detail
