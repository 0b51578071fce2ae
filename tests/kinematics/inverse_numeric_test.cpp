// Numeric IK (damped least squares): convergence from nearby seeds, position-only goals with the
// null-space pull, and failure on unreachable targets.
#include "apfstar/kinematics/inverse_numeric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "apfstar/kinematics/inverse.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

Joints perturbed(const Robot& r, const Joints& q, double amount, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-amount, amount);
  Joints s = q;
  for (int i = 0; i < kDof; ++i) s[i] += u(rng);
  return s.cwiseMax(r.lower_limits()).cwiseMin(r.upper_limits());
}

TEST(NumericIk, ConvergesFromNearbySeedsOnRandomPoses) {
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  const auto ik = ClosedFormIk::create(r);
  std::mt19937_64 rng(21);
  const int cases = test::scaled(5000);
  int near_singular = 0, other_branch = 0, not_converged = 0;
  double worst_joint = 0;
  IkSolutionSet set;
  for (int t = 0; t < cases; ++t) {
    const Joints q = test::random_joints(r, rng);
    const FrameSet frames = fk.frames(q);
    const Frame pose = frames[kDof];
    const Joints seed = perturbed(r, q, 0.1, rng);
    // Near a singularity two branches are close (the elbow's differ by 2 beta; across q5 = 0
    // the wrist flips), so a seed 0.1 rad away may head for the other one: then it must be
    // another exact solution, or (when that one lies beyond a limit, e.g. q6 + pi past 400 deg)
    // no solution at all. Elsewhere DLS must converge onto the original.
    const double beta = q[2] + std::atan2(0.302, 0.07);
    const double rho = std::hypot(frames[4].origin_m.x(), frames[4].origin_m.y());
    const bool near = std::fabs(std::sin(q[4])) < 0.1 || std::fabs(std::sin(beta)) < 0.1 || rho < 0.05;
    near_singular += near;
    const auto s = solve_numeric(r, pose, seed);
    if (!s) {
      ++not_converged;
      EXPECT_TRUE(near) << "case " << t << " did not converge";
      continue;
    }
    EXPECT_TRUE(r.within_limits(*s));
    const Frame f = fk.flange(*s);
    EXPECT_LT((f.origin_m - pose.origin_m).norm(), 1e-9) << "case " << t;
    EXPECT_LT((f.rotation - pose.rotation).norm(), 1e-9) << "case " << t;
    const double err = (*s - q).cwiseAbs().maxCoeff();
    if (!near) {
      worst_joint = std::max(worst_joint, err);
      EXPECT_LT(err, 1e-7) << "case " << t;
    } else if (err > 1e-7) {
      ++other_branch;
      ik->solve(pose, set, s->x(), (*s)[3]);
      double best = 1e9;
      for (int k = 0; k < set.count; ++k) {
        best = std::min(best, (set.solutions[k] - *s).cwiseAbs().maxCoeff());
      }
      if (std::fabs(std::sin(q[4])) > 1e-3) {
        EXPECT_LT(best, 1e-6) << "case " << t;
      }
    }
  }
  std::printf(
      "[ numeric ] %d cases, %d near a singularity (of them %d on another branch, %d "
      "not converged); worst joint error elsewhere %.3g rad\n",
      cases, near_singular, other_branch, not_converged, worst_joint);
  EXPECT_LT(not_converged, cases / 500 + 1);
}

TEST(NumericIk, PositionOnlyReachesRandomPositions) {
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  std::mt19937_64 rng(22);
  NumericIkSettings settings;
  settings.position_only = true;
  const int cases = test::scaled(2000);
  int converged = 0;
  for (int t = 0; t < cases; ++t) {
    const Joints q = test::random_joints(r, rng);
    const Vec3 p = fk.flange_position(q);
    const Joints seed = perturbed(r, q, 0.5, rng);
    const auto s = solve_numeric(r, Frame{Mat3::Identity(), p}, seed, settings);
    if (!s) continue;
    ++converged;
    EXPECT_TRUE(r.within_limits(*s));
    EXPECT_LT((fk.flange_position(*s) - p).norm(), 1e-9);
  }
  std::printf("[ numeric position-only ] %d of %d converged from 0.5 rad away\n", converged, cases);
  EXPECT_GE(converged, cases * 95 / 100);
}

TEST(NumericIk, PositionOnlyPullKeepsTheSeedWhereItCan) {
  // The seed already reaches the target: the answer is the seed itself (no self-motion).
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  std::mt19937_64 rng(23);
  NumericIkSettings settings;
  settings.position_only = true;
  for (int t = 0; t < test::scaled(200); ++t) {
    const Joints q = test::random_joints(r, rng);
    const auto s = solve_numeric(r, Frame{Mat3::Identity(), fk.flange_position(q)}, q, settings);
    ASSERT_TRUE(s);
    EXPECT_LT((*s - q).norm(), 1e-12);
  }
  // A small displacement: the result stays much closer to the seed than an unpulled solve.
  int closer = 0, total = 0;
  for (int t = 0; t < test::scaled(200); ++t) {
    const Joints q = test::random_joints(r, rng);
    if (std::fabs(std::sin(q[4])) < 0.2) continue;
    const Vec3 p = fk.flange_position(q) + Vec3(0.01, -0.01, 0.01);
    NumericIkSettings nopull = settings;
    nopull.null_space_gain = 0.0;
    const auto a = solve_numeric(r, Frame{Mat3::Identity(), p}, q, settings);
    const auto b = solve_numeric(r, Frame{Mat3::Identity(), p}, q, nopull);
    if (!a || !b) continue;
    ++total;
    EXPECT_LT((fk.flange_position(*a) - p).norm(), 1e-9);
    closer += (*a - q).norm() <= (*b - q).norm() + 1e-9;
  }
  ASSERT_GT(total, 0);
  EXPECT_GE(closer, total * 9 / 10);
}

TEST(NumericIk, TargetsBeyondReachFail) {
  const Robot r = irb120();
  Frame far{Mat3::Identity(), Vec3(1.0, 0.2, 0.3)};
  EXPECT_FALSE(solve_numeric(r, far, Joints::Zero()));
  NumericIkSettings settings;
  settings.position_only = true;
  EXPECT_FALSE(solve_numeric(r, far, Joints::Zero(), settings));
  Frame nan{Mat3::Identity(), Vec3(std::nan(""), 0, 0)};
  EXPECT_FALSE(solve_numeric(r, nan, Joints::Zero()));
}

TEST(NumericIk, StaysWithinTheLimits) {
  // A target only reachable outside the limits (joint 1 at 180 deg): DLS is clamped and fails.
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  Joints q = Joints::Zero();
  const Frame home = fk.flange(q);
  Frame behind = home;
  behind.origin_m = Vec3(-home.origin_m.x(), 0, home.origin_m.z());
  behind.rotation = Eigen::AngleAxisd(kPi, Vec3::UnitZ()).toRotationMatrix() * home.rotation;
  const auto s = solve_numeric(r, behind, q);
  if (s) {
    EXPECT_TRUE(r.within_limits(*s));
    EXPECT_LT((fk.flange_position(*s) - behind.origin_m).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace apfstar
