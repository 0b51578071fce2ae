// Blended paths: the blend geometry (tangent to both legs, deviation, radius), continuity of the
// pieces, the derivatives against finite differences, and arcs certified conservatively.
#include "apfstar/trajectory/blended_path.hpp"

#include <gtest/gtest.h>

#include "trajectory/trajectory_fixtures.hpp"

namespace apfstar {
namespace {

Joints random_unit(std::mt19937_64& rng) {
  Joints d;
  for (int j = 0; j < kDof; ++j) d[j] = test::uniform_in(rng, -1, 1);
  return d.normalized();
}

TEST(CornerBlend, IsTangentToBothLegsAndKeepsItsDeviation) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < test::scaled(2000); ++i) {
    const Joints corner = Joints::Constant(0.1) + 0.5 * random_unit(rng);
    const Joints a = corner - test::uniform_in(rng, 0.01, 1.0) * random_unit(rng);
    const Joints b = corner + test::uniform_in(rng, 0.01, 1.0) * random_unit(rng);
    const double delta = test::uniform_in(rng, 1e-4, 0.3);
    const PathPiece arc = corner_blend(a, corner, b, delta);
    const Joints u1 = (corner - a).normalized(), u2 = (b - corner).normalized();
    if (arc.kind != PathPiece::Kind::kArc) continue;
    const double theta = arc.angle();
    EXPECT_NEAR(theta, std::acos(std::clamp(u1.dot(u2), -1.0, 1.0)), 1e-7);
    EXPECT_NEAR((arc.tangent(0) - u1).norm(), 0.0, 1e-9);
    EXPECT_NEAR((arc.tangent(arc.length) - u2).norm(), 0.0, 1e-9);
    // The ends lie on the legs, at most half of each leg from the corner.
    const double l_in = (corner - arc.position(0)).norm(), l_out = (arc.position(arc.length) - corner).norm();
    EXPECT_NEAR((corner - l_in * u1 - arc.position(0)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((corner + l_out * u2 - arc.position(arc.length)).norm(), 0.0, 1e-9);
    EXPECT_LE(l_in, 0.5 * (corner - a).norm() + 1e-12);
    EXPECT_LE(l_out, 0.5 * (b - corner).norm() + 1e-12);
    // No point of the arc is farther than delta from the corner's polyline, and the midpoint
    // is exactly arc.deviation from the corner.
    EXPECT_LE(arc.deviation, delta * (1 + 1e-9));
    EXPECT_NEAR((arc.position(0.5 * arc.length) - corner).norm(), arc.deviation, 1e-9);
    for (int k = 0; k <= 20; ++k) {
      const Joints q = arc.position(arc.length * k / 20.0);
      EXPECT_LE(test::distance_to_polyline(q, {a, corner, b}), delta + 1e-9);
      EXPECT_NEAR((q - arc.center).norm(), arc.radius, 1e-9);
    }
  }
}

TEST(CornerBlend, StraightCornersAndReversalsAreNotBlended) {
  const Joints a = Joints::Zero(), c = Joints::Constant(0.1), b = Joints::Constant(0.2);
  EXPECT_EQ(corner_blend(a, c, b, 0.1).kind, PathPiece::Kind::kLine);
  EXPECT_EQ(corner_blend(a, c, a, 0.1).kind, PathPiece::Kind::kLine);  // reversal
  EXPECT_EQ(corner_blend(a, c, (Joints() << 0.1, 0.1, 0.1, 0.1, 0.1, 0.3).finished(), 0.0).kind,
            PathPiece::Kind::kLine);  // delta 0
}

TEST(BlendedPath, IsContinuousWithUnitTangentsAndCurvatureMatchingFiniteDifferences) {
  std::mt19937_64 rng(12);
  for (int i = 0; i < test::scaled(200); ++i) {
    std::vector<Joints> poly{Joints::Zero()};
    const int n = std::uniform_int_distribution<int>(2, 12)(rng);
    for (int k = 0; k < n; ++k) poly.push_back(poly.back() + test::uniform_in(rng, 0.02, 0.8) * random_unit(rng));
    std::vector<double> delta(poly.size() - 2);
    for (double& d : delta) d = test::uniform_in(rng, 0.0, 0.2);
    const BlendedPath p(poly, delta);
    EXPECT_EQ(p.position(0), poly.front());
    EXPECT_EQ(p.position(p.length()), poly.back());
    EXPECT_EQ(p.corners().size(), poly.size() - 2);
    double sum = 0;
    for (std::size_t k = 0; k < p.pieces().size(); ++k) {
      const PathPiece& piece = p.pieces()[k];
      EXPECT_NEAR(piece.s0, sum, 1e-12);
      sum += piece.length;
      if (k + 1 < p.pieces().size()) {
        const PathPiece& next = p.pieces()[k + 1];
        EXPECT_NEAR((piece.position(piece.length) - next.position(0)).norm(), 0.0, 1e-9);
        const bool stop =
            std::any_of(p.stops().begin(), p.stops().end(), [&](double s) { return std::fabs(s - next.s0) < 1e-12; });
        if (!stop) {
          EXPECT_NEAR((piece.tangent(piece.length) - next.tangent(0)).norm(), 0.0, 1e-9);
        }
      }
    }
    EXPECT_NEAR(sum, p.length(), 1e-12);
    for (int k = 1; k < 200; ++k) {
      const double s = p.length() * k / 200.0;
      EXPECT_NEAR(p.tangent(s).norm(), 1.0, 1e-12);
      EXPECT_LE(test::distance_to_polyline(p.position(s), poly), 0.2 + 1e-9);
      // Central differences within one piece.
      const PathPiece& piece = p.pieces()[static_cast<std::size_t>(p.piece_at(s))];
      const double t = s - piece.s0, h = 1e-5;
      if (t < 2 * h || t > piece.length - 2 * h) continue;
      const Joints fd1 = (piece.position(t + h) - piece.position(t - h)) / (2 * h);
      const Joints fd2 = (piece.position(t + h) - 2 * piece.position(t) + piece.position(t - h)) / (h * h);
      // Truncation h^2 |q'''| / 6 (|q'''| = 1 / r^2 on an arc) and rounding eps |q| / h.
      const double kappa = piece.kind == PathPiece::Kind::kArc ? 1.0 / piece.radius : 0.0;
      EXPECT_NEAR((fd1 - piece.tangent(t)).norm(), 0.0, 1e-9 + h * h * kappa * kappa);
      EXPECT_NEAR((fd2 - piece.curvature(t)).norm(), 0.0, 1e-4 + h * h * kappa * kappa * kappa);
    }
  }
}

TEST(BlendedPath, SharpCornersAreStopsAndDuplicatesAreMerged) {
  const Joints a = Joints::Zero(), b = (Joints() << 0.5, 0, 0, 0, 0, 0).finished();
  const Joints c = (Joints() << 0.5, 0.5, 0, 0, 0, 0).finished();
  const std::vector<Joints> poly{a, b, b, c, b};
  const BlendedPath sharp(poly, std::vector<double>{0.0, 0.0, 0.1});
  ASSERT_EQ(sharp.polyline().size(), 4u);  // the duplicate b is gone
  ASSERT_EQ(sharp.corners().size(), 2u);
  EXPECT_EQ(sharp.corners()[0], CornerKind::kSharp);
  EXPECT_EQ(sharp.corners()[1], CornerKind::kSharp);  // c -> b reverses: always sharp
  ASSERT_EQ(sharp.stops().size(), 2u);
  EXPECT_NEAR(sharp.stops()[0], 0.5, 1e-12);
  EXPECT_NEAR(sharp.stops()[1], 1.0, 1e-12);
  EXPECT_NEAR(sharp.length(), 1.5, 1e-12);
  const BlendedPath blended(std::vector<Joints>{a, b, c}, std::vector<double>{0.05});
  EXPECT_EQ(blended.corners()[0], CornerKind::kBlended);
  EXPECT_TRUE(blended.stops().empty());
  EXPECT_LT(blended.length(), 1.0);
  const std::vector<Joints> samples = blended.sample_polyline(deg_to_rad(3));
  EXPECT_EQ(samples.front(), a);
  EXPECT_EQ(samples.back(), c);
  EXPECT_GE(samples.size(), 2u + 30u);  // a quarter turn in chords of at most 3 deg
}

TEST(CertifyPiece, NeverCertifiesAnArcThatDenseSamplingFindsColliding) {
  std::mt19937_64 rng(13);
  int certified = 0, rejected = 0;
  LinkGeometry g;
  for (int i = 0; i < test::scaled(400); ++i) {
    const test::ZigZagCase c = test::random_zigzag(rng);
    for (std::size_t k = 1; k + 1 < c.path.size(); ++k) {
      const PathPiece arc = corner_blend(c.path[k - 1], c.path[k], c.path[k + 1], test::uniform_in(rng, 0.01, 1.0));
      if (arc.kind != PathPiece::Kind::kArc) continue;
      const bool ok = certify_piece(*c.model, arc);
      (ok ? certified : rejected)++;
      if (ok) {
        for (int m = 0; m <= 400; ++m) {
          EXPECT_GT(c.model->clearance_m(arc.position(arc.length * m / 400.0)), 0.0) << i << " " << k;
        }
      }
      // A sphere on a link at one point of the arc: the arc collides, whatever its chords do.
      c.model->geometry(arc.position(arc.length * test::uniform_in(rng, 0.05, 0.95)), g);
      const Capsule& cap = g.capsules[std::uniform_int_distribution<std::size_t>(0, 2)(rng)];
      std::vector<Obstacle> cell = c.model->obstacles();
      cell.emplace_back().shape.emplace<Sphere>(
          Sphere{cap.a_m + test::uniform_in(rng, 0, 1) * (cap.b_m - cap.a_m), test::uniform_in(rng, 0.002, 0.03)});
      const CollisionModel blocked(c.model->robot(), cell);
      EXPECT_FALSE(certify_piece(blocked, arc)) << i << " " << k;
      ++rejected;
    }
    if (HasFailure()) return;
  }
  EXPECT_GT(certified, 100);
  std::printf("arcs: %d certified, %d not\n", certified, rejected);
}

TEST(CertifyPiece, KeepsTheMarginOnTheArcItself) {
  std::mt19937_64 rng(14);
  MotionCheckSettings keep;
  keep.margin_m = 0.01;
  for (int i = 0; i < test::scaled(100); ++i) {
    const test::ZigZagCase c = test::random_zigzag(rng);
    for (std::size_t k = 1; k + 1 < c.path.size(); ++k) {
      const PathPiece arc = corner_blend(c.path[k - 1], c.path[k], c.path[k + 1], 0.2);
      if (arc.kind != PathPiece::Kind::kArc || !certify_piece(*c.model, arc, keep)) continue;
      for (int m = 0; m <= 100; ++m) EXPECT_GE(c.model->clearance_m(arc.position(arc.length * m / 100.0)), 0.01);
    }
  }
}

}  // namespace
}  // namespace apfstar
