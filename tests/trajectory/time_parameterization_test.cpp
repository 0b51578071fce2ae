// Time parameterization: on 1,000 seeded paths the trajectory never exceeds a velocity or an
// acceleration limit (at the sample rate and between samples), starts and ends at rest, follows
// the path within the blend deviation, and its blends are collision-free; durations against the
// analytic optimum of a straight segment, the speed scale, and blends against stopping.
#include "apfstar/trajectory/time_parameterization.hpp"

#include <gtest/gtest.h>

#include "apfstar/core/error.hpp"
#include "apfstar/trajectory/shortening.hpp"
#include "trajectory/trajectory_fixtures.hpp"

namespace apfstar {
namespace {

/// |v| and |a| within the limits (relative rounding 1e-12).
void expect_within_limits(const TrajectoryState& st, const JointLimits& lim, const std::string& what) {
  for (int j = 0; j < kDof; ++j) {
    ASSERT_LE(std::fabs(st.velocity_rad_s[j]), lim.velocity_rad_s[j] * (1 + 1e-12))
        << what << " t=" << st.time_s << " joint " << j + 1;
    ASSERT_LE(std::fabs(st.acceleration_rad_s2[j]), lim.acceleration_rad_s2[j] * (1 + 1e-12))
        << what << " t=" << st.time_s << " joint " << j + 1;
  }
}

/// Every property of a timed path against the polyline it was made from.
void expect_valid_trajectory(const CollisionModel& model, const std::vector<Joints>& path, const TimedPath& tp,
                             const TimingSettings& ts, std::mt19937_64& rng, const std::string& what) {
  const Trajectory& tr = tp.trajectory;
  const JointLimits lim = joint_limits(model.robot(), ts.speed_scale);
  const double T = tr.duration_s();
  ASSERT_TRUE(std::isfinite(T) && T > 0) << what;
  const std::vector<TrajectoryState> samples = tr.sample(ts.sample_rate_hz);
  ASSERT_GE(samples.size(), 2u) << what;
  // Starts and ends at rest, at the path's ends exactly.
  EXPECT_EQ(samples.front().time_s, 0.0);
  EXPECT_EQ(samples.front().position_rad, path.front()) << what;
  EXPECT_EQ(samples.front().velocity_rad_s, Joints::Zero()) << what;
  EXPECT_EQ(samples.back().time_s, T);
  EXPECT_EQ(samples.back().position_rad, path.back()) << what;
  EXPECT_EQ(samples.back().velocity_rad_s, Joints::Zero()) << what;
  EXPECT_EQ(samples.back().acceleration_rad_s2, Joints::Zero()) << what;
  const double dt_max = 1.0 / ts.sample_rate_hz;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const TrajectoryState& a = samples[k];
    expect_within_limits(a, lim, what);
    // Follows the path: within the largest blend deviation of the polyline; clear of obstacles.
    ASSERT_LE(test::distance_to_polyline(a.position_rad, path), tp.max_deviation_rad + 1e-9) << what;
    ASSERT_GT(model.clearance_m(a.position_rad), 0.0) << what << " t=" << a.time_s;
    if (k + 1 == samples.size()) break;
    const TrajectoryState& b = samples[k + 1];
    const double dt = b.time_s - a.time_s;
    ASSERT_GT(dt, 0.0) << what;
    ASSERT_LE(dt, dt_max + 1e-12) << what;
    // Between samples: the exact state at random instants, and the mean-value bounds (the mean
    // velocity and mean acceleration over the interval are within the limits, and the reported
    // velocities integrate to the positions: trapezoid error <= a_max dt^2 / 4).
    for (int m = 0; m < 3; ++m) expect_within_limits(tr.at(a.time_s + test::uniform_in(rng, 0, dt)), lim, what);
    for (int j = 0; j < kDof; ++j) {
      const double dq = b.position_rad[j] - a.position_rad[j];
      ASSERT_LE(std::fabs(dq) / dt, lim.velocity_rad_s[j] * (1 + 1e-9)) << what;
      ASSERT_LE(std::fabs(b.velocity_rad_s[j] - a.velocity_rad_s[j]) / dt, lim.acceleration_rad_s2[j] * (1 + 1e-9))
          << what << " t=" << a.time_s;
      ASSERT_NEAR(dq, 0.5 * dt * (a.velocity_rad_s[j] + b.velocity_rad_s[j]),
                  0.25 * lim.acceleration_rad_s2[j] * dt * dt + 1e-12)
          << what << " t=" << a.time_s << " joint " << j + 1;
    }
  }
  // At every knot and between knots.
  const auto& knots = tr.knots();
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    expect_within_limits(tr.at(knots[i].t), lim, what);
    expect_within_limits(tr.at(0.5 * (knots[i].t + knots[i + 1].t)), lim, what);
  }
  // The blends, where the motion leaves the polyline, are clear of obstacles along their length,
  // by the blends' margin (the lines keep what the polyline keeps).
  for (const PathPiece& p : tr.path().pieces()) {
    if (p.kind != PathPiece::Kind::kArc) continue;
    for (int m = 0; m <= 50; ++m)
      ASSERT_GT(model.clearance_m(p.position(p.length * m / 50.0)), ts.motion.margin_m) << what;
  }
}

TEST(TimeParameterization, ThousandPathsStayWithinTheLimitsAtRestAtBothEndsOnThePath) {
  std::mt19937_64 rng(42);
  const int n = test::scaled(1000);
  int blended = 0, stopped = 0;
  for (int i = 0; i < n; ++i) {
    const test::ZigZagCase c = test::random_zigzag(rng);
    // The zig-zag itself, or what `apfstar plan` times: its shortened and smoothed form.
    std::vector<Joints> path = c.path;
    TimingSettings ts;
    if (i % 2 == 1) {
      PlannerSettings ps;
      path = shorten_path(*c.model, c.path, measure_path(*c.model, c.path, Vec3::Zero()), ps).path;
      ts.motion.margin_m = 0.0;
    }
    ts.speed_scale = (i % 5 == 0) ? 0.5 : (i % 7 == 0 ? 0.1 : 1.0);
    ts.blend_deviation_rad = deg_to_rad(i % 3 == 0 ? 5.0 : 1.0);
    if (i % 4 == 0) ts.motion.margin_m = 0.002;  // blends that keep a clearance
    const TimedPath tp = plan_trajectory(*c.model, path, ts);
    EXPECT_LE(tp.max_deviation_rad, ts.blend_deviation_rad * (1 + 1e-9));
    expect_valid_trajectory(*c.model, path, tp, ts, rng, "case " + std::to_string(i));
    blended += tp.blended_corners;
    stopped += tp.stopped_corners;
    if (HasFailure()) return;
  }
  EXPECT_GT(blended, 10 * stopped);
  std::printf("corners: %d blended, %d stopped\n", blended, stopped);
}

/// The time-optimal motion along one straight segment: accelerate at the path acceleration U,
/// cruise at the path speed V if reached, decelerate.
double straight_optimum_s(const Joints& a, const Joints& b, const JointLimits& lim) {
  const Joints d = (b - a).normalized();
  const double L = (b - a).norm();
  double V = 1e300, U = 1e300;
  for (int j = 0; j < kDof; ++j) {
    if (d[j] == 0) continue;
    V = std::min(V, lim.velocity_rad_s[j] / std::fabs(d[j]));
    U = std::min(U, lim.acceleration_rad_s2[j] / std::fabs(d[j]));
  }
  return L >= V * V / U ? L / V + V / U : 2.0 * std::sqrt(L / U);
}

TEST(TimeParameterization, StraightSegmentsTakeTheAnalyticOptimalTime) {
  std::mt19937_64 rng(43);
  const Robot robot = irb120();
  const JointLimits lim = joint_limits(robot);
  for (int i = 0; i < test::scaled(300); ++i) {
    const Joints a = test::random_joints(robot, rng), b = test::random_joints(robot, rng);
    const Joints c = a + test::uniform_in(rng, 0.001, 1.0) * (b - a);  // short and long motions
    const BlendedPath p(std::vector<Joints>{a, c}, {});
    const Trajectory tr = time_parameterize(p, lim);
    const double best = straight_optimum_s(a, c, lim);
    EXPECT_GE(tr.duration_s(), best * (1 - 1e-9)) << i;  // nothing beats the optimum
    // Lines are bang-bang within the grid: the optimum, but for the limits' 1e-6 margin.
    EXPECT_LE(tr.duration_s(), best * (1 + 3e-6)) << i;
  }
}

TEST(TimeParameterization, TheSpeedScaleSlowsTheSameMotionDown) {
  std::mt19937_64 rng(44);
  for (int i = 0; i < test::scaled(50); ++i) {
    const test::ZigZagCase c = test::random_zigzag(rng);
    TimingSettings full, half;
    half.speed_scale = 0.5;
    const TimedPath a = plan_trajectory(*c.model, c.path, full);
    const TimedPath b = plan_trajectory(*c.model, c.path, half);
    EXPECT_NEAR(b.trajectory.duration_s(), 2.0 * a.trajectory.duration_s(), 1e-9 * a.trajectory.duration_s()) << i;
    const TrajectoryState sa = a.trajectory.at(0.3 * a.trajectory.duration_s());
    const TrajectoryState sb = b.trajectory.at(0.6 * a.trajectory.duration_s());
    EXPECT_NEAR((sa.position_rad - sb.position_rad).norm(), 0.0, 1e-9) << i;
    EXPECT_NEAR((0.5 * sa.velocity_rad_s - sb.velocity_rad_s).norm(), 0.0, 1e-6) << i;
  }
}

TEST(TimeParameterization, BlendedCornersAreFasterThanStoppingAtEachCorner) {
  std::mt19937_64 rng(45);
  for (int i = 0; i < test::scaled(100); ++i) {
    const test::ZigZagCase c = test::random_zigzag(rng);
    TimingSettings stop;
    stop.blend_deviation_rad = 0.0;
    const TimedPath blended = plan_trajectory(*c.model, c.path);
    const TimedPath stopping = plan_trajectory(*c.model, c.path, stop);
    EXPECT_EQ(stopping.blended_corners, 0);
    EXPECT_EQ(stopping.stopped_corners, static_cast<int>(c.path.size()) - 2);
    if (blended.blended_corners > 0) {
      EXPECT_LT(blended.trajectory.duration_s(), stopping.trajectory.duration_s()) << i;
    }
    // Stopping at a corner means being at rest there.
    for (const Trajectory::Knot& k : stopping.trajectory.knots()) {
      for (double s : stopping.trajectory.path().stops()) {
        if (std::fabs(k.s - s) < 1e-12) {
          EXPECT_EQ(k.sdot, 0.0);
        }
      }
    }
  }
}

TEST(TimeParameterization, AFinerGridGainsLittle) {
  std::mt19937_64 rng(46);
  for (int i = 0; i < test::scaled(30); ++i) {
    const test::ZigZagCase c = test::random_zigzag(rng);
    TimingSettings fine;
    fine.grid_step_rad = 0.0025;
    fine.grid_arc_angle_rad = deg_to_rad(0.5);
    const double coarse_s = plan_trajectory(*c.model, c.path).trajectory.duration_s();
    const double fine_s = plan_trajectory(*c.model, c.path, fine).trajectory.duration_s();
    EXPECT_LE(coarse_s, fine_s * 1.01) << i;
    EXPECT_LE(fine_s, coarse_s * (1 + 1e-9)) << i;
  }
}

TEST(TimeParameterization, ZeroLengthPathsAndSampling) {
  const CollisionModel model(irb120(), {});
  const std::vector<Joints> still{Joints::Constant(0.1), Joints::Constant(0.1)};
  const TimedPath tp = plan_trajectory(model, still);
  EXPECT_EQ(tp.trajectory.duration_s(), 0.0);
  const auto samples = tp.trajectory.sample(250);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].position_rad, still[0]);
  // Sample times: k / rate, then the duration itself.
  const std::vector<Joints> move{Joints::Zero(), Joints::Constant(0.3)};
  const Trajectory tr = plan_trajectory(model, move).trajectory;
  const auto s = tr.sample(250);
  const double T = tr.duration_s();
  EXPECT_EQ(s.size(), static_cast<std::size_t>(std::ceil(T * 250 - 1e-9)) + 1);
  for (std::size_t k = 0; k + 1 < s.size(); ++k) EXPECT_EQ(s[k].time_s, static_cast<double>(k) / 250);
  EXPECT_EQ(s.back().time_s, T);
  EXPECT_THROW((void)joint_limits(irb120(), 0.0), std::invalid_argument);
  EXPECT_THROW((void)joint_limits(irb120(), 1.5), std::invalid_argument);
}

TEST(TimeParameterization, LimitsAreTheRobotFilesScaled) {
  const JointLimits l = joint_limits(irb120(), 0.5);
  const double v[] = {250, 250, 250, 320, 320, 420}, a[] = {1000, 1000, 1000, 1500, 1500, 2000};
  for (int j = 0; j < kDof; ++j) {
    EXPECT_NEAR(l.velocity_rad_s[j], deg_to_rad(v[j]) * 0.5, 1e-12);
    EXPECT_NEAR(l.acceleration_rad_s2[j], deg_to_rad(a[j]) * 0.25, 1e-12);
  }
}

// Issue #14: `export --speed 0.001 --rate-hz 100000` grew past 4 GB (it would have needed about
// 70 GB): the sample count is computed first and refused past the cap, before any allocation.
TEST(TimeParameterization, SamplesPastTheCapAreRefusedBeforeAllocating) {
  const std::vector<Joints> move{Joints::Zero(), Joints::Constant(2.0)};
  const BlendedPath path(move, {});
  JointLimits slow;
  slow.velocity_rad_s = Joints::Constant(1e-3);
  slow.acceleration_rad_s2 = Joints::Constant(1e-6);
  const Trajectory tr = time_parameterize(path, slow);
  // The reference: each joint moves 2 rad rest to rest, accelerating to its speed limit,
  // cruising and braking: d / v + v / a.
  const double T = 2.0 / 1e-3 + 1e-3 / 1e-6;
  ASSERT_NEAR(tr.duration_s(), T, 1e-3 * T);
  const double n = trajectory_sample_count(tr.duration_s(), 100000);
  EXPECT_GT(n, 3e8);
  EXPECT_LT(n, 3.001e8);
  try {
    (void)tr.sample(100000);
    FAIL() << "sampled " << n << " states";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("the trajectory would have 3e+08 samples (3e+03 s at 1e+05 Hz), more than the limit of "
                     "1000000: raise the speed scale (--speed) or lower the sample rate (--rate-hz)"),
              std::string::npos)
        << m;
  }
  // At 250 Hz the same trajectory is within the cap, and the count predicted is the count made.
  EXPECT_EQ(static_cast<double>(tr.sample(250).size()), trajectory_sample_count(tr.duration_s(), 250));
}

TEST(TimeParameterization, TheSampleCountPredictedIsTheCountMade) {
  const CollisionModel model(irb120(), {});
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    const std::vector<Joints> move{Joints::Zero(), Joints::NullaryExpr([&] { return u(rng); }),
                                   Joints::NullaryExpr([&] { return u(rng); })};
    const Trajectory tr = plan_trajectory(model, move).trajectory;
    for (const double rate : {1.0, 7.0, 250.0, 1000.0, 12345.0}) {
      EXPECT_EQ(static_cast<double>(tr.sample(rate).size()), trajectory_sample_count(tr.duration_s(), rate))
          << "case " << i << " at " << rate << " Hz";
    }
  }
}

// The lower bound the plan command checks before planning: never above a real trajectory's time.
TEST(TimeParameterization, MinDurationIsALowerBoundOfEveryTrajectory) {
  const CollisionModel model(irb120(), {});
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const JointLimits lim = joint_limits(irb120(), 0.5);
  for (int i = 0; i < 50; ++i) {
    const std::vector<Joints> move{Joints::NullaryExpr([&] { return u(rng); }),
                                   Joints::NullaryExpr([&] { return u(rng); }),
                                   Joints::NullaryExpr([&] { return u(rng); })};
    TimingSettings ts;
    ts.speed_scale = 0.5;
    const double T = plan_trajectory(model, move, ts).trajectory.duration_s();
    const double bound = min_duration_s(lim, move.front(), move.back());
    EXPECT_GT(bound, 0.0);
    EXPECT_LE(bound, T * (1 + 1e-9)) << "case " << i;
  }
  // A single straight joint move at its limits takes exactly the bound.
  const std::vector<Joints> one{Joints::Zero(), (Joints() << 1.0, 0, 0, 0, 0, 0).finished()};
  TimingSettings ts;
  ts.speed_scale = 0.5;
  EXPECT_NEAR(plan_trajectory(model, one, ts).trajectory.duration_s(), min_duration_s(lim, one[0], one[1]), 1e-4);
}

}  // namespace
}  // namespace apfstar
