// Independent references and seeded random cases for the cell shape kernels
// (apfstar/geometry/cell_distance.hpp), shared by cell_distance_test and cell_distance_fcl_test.
//
// The reference for "min over the capsule's axis of the obstacle's signed distance" uses only
// the textbook point signed-distance functions below (written independently of the kernels:
// no breakpoints, no candidates) and a 1-D search: dense sampling of the segment, then golden
// section inside the bracket of the best sample. The function of t is convex (the signed
// distance to a convex set is convex), so the bracket holds the minimiser and golden section
// converges to it; the result is the value at a real point, to rounding.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>

#include "apfstar/geometry/cell_shapes.hpp"
#include "geometry/geometry_random.hpp"
#include "golden_section.hpp"

namespace apfstar::test {

/// Signed distance of x to the cuboid (the "length(max(q, 0)) + min(max q, 0)" form).
inline double cuboid_sdf(const Cuboid& b, const Vec3& x) {
  const Vec3 q = (b.rotation.transpose() * (x - b.center_m)).cwiseAbs() - b.half_size_m;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/// Signed distance of x to the flat-capped cylinder, measured from its from_m end.
inline double cylinder_sdf(const Cylinder& c, const Vec3& x) {
  const double length = (c.to_m - c.from_m).norm();
  const Vec3 u = (c.to_m - c.from_m) / length;
  const double s = (x - c.from_m).dot(u);
  const double radial = ((x - c.from_m) - s * u).norm() - c.radius_m;
  const double axial = std::max(-s, s - length);
  return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0)) + std::min(std::max(radial, axial), 0.0);
}

inline double half_space_sdf(const HalfSpace& h, const Vec3& x) { return (x - h.point_m).dot(h.normal); }

/// min over t in [0, 1] of sdf(a + t (b - a)) - radius (see the file comment); t_out its parameter.
template <class Sdf>
double reference_distance(const Capsule& c, const Sdf& sdf, double* t_out = nullptr, int samples = 400) {
  const Vec3 d = c.b_m - c.a_m;
  const auto f = [&](double t) { return sdf(c.a_m + t * d); };
  int best = 0;
  double best_v = f(0.0);
  for (int k = 1; k <= samples; ++k) {
    const double v = f(static_cast<double>(k) / samples);
    if (v < best_v) {
      best_v = v;
      best = k;
    }
  }
  double lo = std::max(best - 1, 0) / static_cast<double>(samples);
  double hi = std::min(best + 1, samples) / static_cast<double>(samples);
  double t = 0.0;
  double v = test::golden_section_min(f, lo, hi, 90, &t);
  if (best_v < v) {
    v = best_v;
    t = static_cast<double>(best) / samples;
  }
  if (t_out) *t_out = t;
  return v - c.radius_m;
}

/// A uniformly random rotation.
inline Mat3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

/// A case: a capsule and a shape, with the kind of configuration it was drawn as.
template <class Shape>
struct CellCase {
  Capsule capsule;
  Shape shape;
  int kind;
};

inline constexpr int kCuboidKinds = 8;
inline constexpr const char* kCuboidKindNames[kCuboidKinds] = {"general",       "near a face",     "near an edge",
                                                               "near a vertex", "crossing",        "parallel to a face",
                                                               "inside",        "zero-length axis"};

/// A random cuboid (half sizes 1 mm .. 0.5 m, a random pose; 20 % axis-aligned, where exactly
/// parallel cases occur) and a capsule of the given kind in its frame, radius 0 .. 5 cm.
inline CellCase<Cuboid> random_cuboid_case(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<int> axis_of(0, 2);
  Cuboid box;
  box.center_m = uniform_box(rng, 1.0);
  box.half_size_m = {log_uniform(rng, -3.0, -0.3), log_uniform(rng, -3.0, -0.3), log_uniform(rng, -3.0, -0.3)};
  if (!std::bernoulli_distribution(0.2)(rng)) box.rotation = random_rotation(rng);
  const Vec3 h = box.half_size_m;
  const auto sign = [&] { return std::bernoulli_distribution(0.5)(rng) ? 1.0 : -1.0; };
  const auto in_box = [&](double scale) {
    return Vec3(scale * h.x() * (2 * u01(rng) - 1), scale * h.y() * (2 * u01(rng) - 1),
                scale * h.z() * (2 * u01(rng) - 1));
  };
  const double len = log_uniform(rng, -3.0, 0.0);
  Vec3 a;
  Vec3 dir = random_unit(rng);
  switch (kind) {
    case 0:
      a = in_box(2.0) + uniform_box(rng, 0.3);
      break;
    case 1: {  // a face point lifted off by 1e-9 .. 0.1 m
      const int k = axis_of(rng);
      a = in_box(1.0);
      a[k] = sign() * (h[k] + log_uniform(rng, -9.0, -1.0));
      break;
    }
    case 2: {  // an edge point lifted off in both outward directions
      const int k = axis_of(rng);
      a = in_box(1.0);
      a[(k + 1) % 3] = sign() * (h[(k + 1) % 3] + log_uniform(rng, -9.0, -1.0));
      a[(k + 2) % 3] = sign() * (h[(k + 2) % 3] + log_uniform(rng, -9.0, -1.0));
      break;
    }
    case 3:  // a vertex lifted off
      for (int i = 0; i < 3; ++i) a[i] = sign() * (h[i] + log_uniform(rng, -9.0, -1.0));
      break;
    case 4: {  // through an inside point, both ends well out
      const Vec3 x = in_box(1.0);
      const double reach = h.norm() + 0.2;
      a = x - u01(rng) * reach * dir;
      return {{box.center_m + box.rotation * a, box.center_m + box.rotation * (x + u01(rng) * reach * dir), 0.0},
              box,
              kind};
    }
    case 5: {  // parallel to a face (exactly, in the box frame), 1e-9 .. 0.1 m above it
      const int k = axis_of(rng);
      a = in_box(1.5);
      a[k] = sign() * (h[k] + log_uniform(rng, -9.0, -1.0));
      dir[k] = 0.0;
      dir.normalize();
      break;
    }
    case 6:
      a = in_box(1.0);
      dir = in_box(1.0) - a;
      break;
    default:
      a = in_box(2.0);
      dir = Vec3::Zero();
      break;
  }
  const Vec3 b = kind == 6 ? Vec3(a + dir) : Vec3(a + len * dir);
  Capsule c{box.center_m + box.rotation * a, box.center_m + box.rotation * b, 0.0};
  c.radius_m = std::bernoulli_distribution(0.2)(rng) ? 0.0 : 0.05 * u01(rng);
  return {c, box, kind};
}

inline constexpr int kCylinderKinds = 10;
inline constexpr const char* kCylinderKindNames[kCylinderKinds] = {
    "general",           "near the side", "near a cap",       "near a rim",     "crossing", "parallel to the axis",
    "parallel to a cap", "inside",        "zero-length axis", "skew past a rim"};

/// A random cylinder (radius 1 mm .. 0.3 m, half length 1 mm .. 0.5 m, random pose) and a
/// capsule of the given kind, radius 0 .. 5 cm.
inline CellCase<Cylinder> random_cylinder_case(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const Mat3 frame = random_rotation(rng);  // column 2 is the axis
  const Vec3 centre = uniform_box(rng, 1.0);
  const double radius = log_uniform(rng, -3.0, -0.5);
  const double half = log_uniform(rng, -3.0, -0.3);
  const Cylinder cyl{centre - half * frame.col(2), centre + half * frame.col(2), radius};
  const auto sign = [&] { return std::bernoulli_distribution(0.5)(rng) ? 1.0 : -1.0; };
  const auto local = [&](double rho, double angle, double z) {
    return Vec3(rho * std::cos(angle), rho * std::sin(angle), z);
  };
  const auto angle = [&] { return 2.0 * kPi * u01(rng); };
  const auto gap = [&] { return log_uniform(rng, -9.0, -1.0); };
  const double len = log_uniform(rng, -3.0, 0.0);
  Vec3 a;
  Vec3 dir = random_unit(rng);
  Vec3 b;
  bool have_b = false;
  switch (kind) {
    case 0:
      a = local(2.0 * radius * u01(rng) + 0.3 * u01(rng), angle(), (2.0 * u01(rng) - 1.0) * (2.0 * half + 0.3));
      break;
    case 1:
      a = local(radius + gap(), angle(), (2.0 * u01(rng) - 1.0) * half);
      break;
    case 2:
      a = local(radius * u01(rng), angle(), sign() * (half + gap()));
      break;
    case 3:
      a = local(radius + gap(), angle(), sign() * (half + gap()));
      break;
    case 4: {
      const Vec3 x = local(radius * std::sqrt(u01(rng)), angle(), (2.0 * u01(rng) - 1.0) * half);
      const double reach = std::hypot(radius, half) + 0.2;
      a = x - u01(rng) * reach * dir;
      b = x + u01(rng) * reach * dir;
      have_b = true;
      break;
    }
    case 5:
      a = local(radius + gap(), angle(), (2.0 * u01(rng) - 1.0) * (half + 0.2));
      dir = sign() * Vec3::UnitZ();
      break;
    case 6:
      a = local(1.5 * radius * u01(rng), angle(), sign() * (half + gap()));
      dir.z() = 0.0;
      dir.normalize();
      break;
    case 7:
      a = local(radius * std::sqrt(u01(rng)), angle(), (2.0 * u01(rng) - 1.0) * half);
      b = local(radius * std::sqrt(u01(rng)), angle(), (2.0 * u01(rng) - 1.0) * half);
      have_b = true;
      break;
    case 8:
      a = local(2.0 * radius * u01(rng), angle(), (2.0 * u01(rng) - 1.0) * 2.0 * half);
      dir = Vec3::Zero();
      break;
    default: {  // a line passing 1e-9 .. 0.1 m outside a rim point, outward of it
      const double phi = angle();
      const double side = sign();
      const Vec3 rim = local(radius, phi, side * half);
      const Vec3 out = Vec3(std::cos(phi), std::sin(phi), side).normalized();
      Vec3 along = random_unit(rng);
      along = (along - along.dot(out) * out).normalized();
      const Vec3 x = rim + gap() * out;
      a = x - u01(rng) * len * along;
      b = a + len * along;
      have_b = true;
      break;
    }
  }
  if (!have_b) b = a + len * dir;
  Capsule c{centre + frame * a, centre + frame * b, 0.0};
  c.radius_m = std::bernoulli_distribution(0.2)(rng) ? 0.0 : 0.05 * u01(rng);
  return {c, cyl, kind};
}

/// A random half-space through a point near the origin and a capsule near it: general,
/// parallel to the plane, crossing it, or a point.
inline CellCase<HalfSpace> random_half_space_case(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const HalfSpace hs{uniform_box(rng, 1.0), random_unit(rng)};
  Vec3 a = hs.point_m + uniform_box(rng, 1.0);
  Vec3 dir = random_unit(rng);
  if (kind == 1) dir = (dir - dir.dot(hs.normal) * hs.normal).normalized();
  if (kind == 3) dir = Vec3::Zero();
  const double len = log_uniform(rng, -3.0, 0.0);
  Vec3 b = a + len * dir;
  if (kind == 2) {  // ends on both sides
    const Vec3 x = hs.point_m + uniform_box(rng, 0.5);
    a = x + (0.01 + u01(rng)) * hs.normal + uniform_box(rng, 0.2);
    b = x - (0.01 + u01(rng)) * hs.normal + uniform_box(rng, 0.2);
  }
  return {{a, b, std::bernoulli_distribution(0.2)(rng) ? 0.0 : 0.05 * u01(rng)}, hs, kind};
}

}  // namespace apfstar::test
