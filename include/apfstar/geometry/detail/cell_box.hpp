// A segment against an axis-aligned box in its own frame: surface point, meeting test, closest and deepest parameters.
// Private to cell_distance.hpp (namespace apfstar::detail); the methods are stated there.
#pragma once

#include <algorithm>
#include <cmath>

#include "apfstar/geometry/detail/cell_common.hpp"

namespace apfstar::detail {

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

}  // namespace apfstar::detail
