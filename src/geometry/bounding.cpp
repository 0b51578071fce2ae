#include "apfstar/geometry/bounding.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace apfstar {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// A point counts as outside a ball only beyond r (1 + kRelSlack) + abs_slack: rounding in the
/// centre and radius must not make a boundary point look outside (that would ask for a
/// circumsphere of a degenerate support set).
constexpr double kRelSlack = 1e-12;
/// sin(angle) below which three points are treated as collinear, and |det| / (|a||b||c|) below
/// which four points are treated as coplanar: only exact degeneracies up to rounding.
constexpr double kDegenerate = 64.0 * kEps;

/// splitmix64: a tiny, portable generator so the permutation is the same on every standard
/// library (std::shuffle's use of the engine is implementation-defined).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() noexcept {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
  }
  /// In [0, bound), bound > 0. The modulo bias (< bound / 2^64) is irrelevant to correctness.
  std::size_t below(std::size_t bound) noexcept { return static_cast<std::size_t>(next() % bound); }
};

struct Ball {
  Vec3 center;
  double radius;
  double limit2;  ///< (radius + slack)^2: squared distance beyond which a point is outside
};

class Welzl {
 public:
  explicit Welzl(double abs_slack) : abs_slack_(abs_slack) {}

  [[nodiscard]] bool outside(const Ball& ball, const Vec3& p) const noexcept {
    return (p - ball.center).squaredNorm() > ball.limit2;
  }

  [[nodiscard]] Ball make(const Vec3& center, double radius) const noexcept {
    const double limit = radius * (1.0 + kRelSlack) + abs_slack_;
    return Ball{center, radius, limit * limit};
  }

  [[nodiscard]] Ball ball1(const Vec3& p) const noexcept { return make(p, 0.0); }

  [[nodiscard]] Ball ball2(const Vec3& p, const Vec3& q) const noexcept {
    return make(0.5 * (p + q), 0.5 * (q - p).norm());
  }

  /// Smallest ball with p, q, r on its boundary (their circumcircle); for collinear points,
  /// which have none, the smallest ball containing the three.
  [[nodiscard]] Ball ball3(const Vec3& p, const Vec3& q, const Vec3& r) const noexcept {
    const Vec3 a = q - p;
    const Vec3 b = r - p;
    const Vec3 axb = a.cross(b);
    const double a2 = a.squaredNorm();
    const double b2 = b.squaredNorm();
    const double n2 = axb.squaredNorm();
    if (n2 <= kDegenerate * kDegenerate * a2 * b2) return farthest_pair(p, q, r);
    const Vec3 offset = (a2 * b - b2 * a).cross(axb) / (2.0 * n2);
    return make(p + offset, offset.norm());
  }

  /// The ball with p, q, r, s on its boundary (their circumsphere); for coplanar points, the
  /// smallest ball containing the four (it is determined by two or three of them).
  [[nodiscard]] Ball ball4(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) const noexcept {
    const Vec3 a = q - p;
    const Vec3 b = r - p;
    const Vec3 c = s - p;
    const Vec3 bxc = b.cross(c);
    const double det = a.dot(bxc);
    if (std::abs(det) <= kDegenerate * a.norm() * b.norm() * c.norm()) {
      return smallest_of_four(p, q, r, s);
    }
    const Vec3 offset =
        (a.squaredNorm() * bxc + b.squaredNorm() * c.cross(a) + c.squaredNorm() * a.cross(b)) / (2.0 * det);
    return make(p + offset, offset.norm());
  }

 private:
  [[nodiscard]] Ball farthest_pair(const Vec3& p, const Vec3& q, const Vec3& r) const noexcept {
    const double pq = (q - p).squaredNorm();
    const double pr = (r - p).squaredNorm();
    const double qr = (r - q).squaredNorm();
    if (pq >= pr && pq >= qr) return ball2(p, q);
    if (pr >= qr) return ball2(p, r);
    return ball2(q, r);
  }

  [[nodiscard]] Ball smallest_of_four(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) const noexcept {
    const Vec3* v[4] = {&p, &q, &r, &s};
    auto contains_all = [&](const Ball& ball) {
      return !outside(ball, p) && !outside(ball, q) && !outside(ball, r) && !outside(ball, s);
    };
    Ball best = make(p, std::numeric_limits<double>::infinity());
    bool found = false;
    auto consider = [&](const Ball& ball) {
      if (ball.radius < best.radius && contains_all(ball)) {
        best = ball;
        found = true;
      }
    };
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) {
        consider(ball2(*v[i], *v[j]));
        for (int k = j + 1; k < 4; ++k) consider(ball3(*v[i], *v[j], *v[k]));
      }
    }
    if (!found) {  // unreachable up to rounding; stay safe: widen the best pair ball
      best = ball2(p, q);
      double r2 = 0.0;
      for (const Vec3* x : v) r2 = std::max(r2, (*x - best.center).squaredNorm());
      best = make(best.center, std::sqrt(r2));
    }
    return best;
  }

  double abs_slack_;
};

}  // namespace

Sphere minimal_enclosing_sphere(std::span<const Vec3> points) {
  return minimal_enclosing_sphere(points, kMinimalEnclosingSphereSeed);
}

Sphere minimal_enclosing_sphere(std::span<const Vec3> points, std::uint64_t seed) {
  if (points.empty()) {
    throw std::invalid_argument("minimal_enclosing_sphere: the point set is empty");
  }
  double scale = 0.0;
  for (const Vec3& p : points) {
    if (!p.allFinite()) {
      throw std::invalid_argument("minimal_enclosing_sphere: a point has a non-finite coordinate");
    }
    scale = std::max(scale, p.cwiseAbs().maxCoeff());
  }

  // Welzl's algorithm needs a random order for its expected linear time.
  std::vector<Vec3> pts(points.begin(), points.end());
  SplitMix64 rng{seed};
  for (std::size_t i = pts.size() - 1; i > 0; --i) std::swap(pts[i], pts[rng.below(i + 1)]);

  // Rounding in a centre is ~eps * scale; a few of those are the absolute slack.
  const Welzl w(16.0 * kEps * scale);
  const std::size_t n = pts.size();
  Ball ball = w.ball1(pts[0]);
  // One pass is Welzl's algorithm (mb(P, R) with |R| = 0..3 unrolled into nested loops). A
  // second pass only does work if rounding in a degenerate support set left a point out.
  for (int pass = 0; pass < 3; ++pass) {
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!w.outside(ball, pts[i])) continue;
      changed = true;
      ball = w.ball1(pts[i]);
      for (std::size_t j = 0; j < i; ++j) {
        if (!w.outside(ball, pts[j])) continue;
        ball = w.ball2(pts[i], pts[j]);
        for (std::size_t k = 0; k < j; ++k) {
          if (!w.outside(ball, pts[k])) continue;
          ball = w.ball3(pts[i], pts[j], pts[k]);
          for (std::size_t l = 0; l < k; ++l) {
            if (!w.outside(ball, pts[l])) continue;
            ball = w.ball4(pts[i], pts[j], pts[k], pts[l]);
          }
        }
      }
    }
    if (!changed) break;
  }

  // Guarantee containment exactly as evaluated, whatever the rounding above.
  double r2 = ball.radius * ball.radius;
  for (const Vec3& p : pts) r2 = std::max(r2, (p - ball.center).squaredNorm());
  return Sphere{ball.center, std::max(ball.radius, std::sqrt(r2))};
}

}  // namespace apfstar
