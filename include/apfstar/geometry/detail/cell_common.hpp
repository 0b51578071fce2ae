// Small helpers of the capsule-to-cell-shape distances: a perpendicular, a short sort, quadratic roots.
// Private to cell_distance.hpp (namespace apfstar::detail); the methods are stated there.
#pragma once

#include <algorithm>
#include <cmath>

#include "apfstar/core/types.hpp"

namespace apfstar::detail {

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

}  // namespace apfstar::detail
