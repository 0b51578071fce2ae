// Time-optimal parameterization of a blended joint path under joint velocity and acceleration
// limits, by reachability analysis in the manner of TOPP-RA (Pham & Pham 2018) on the path model
// of Kunz & Stilman's TOTG (lines joined by circular blends). docs/trajectories.md.
//
// Along the path q(s) (s: joint-space arc length, blended_path.hpp) the motion is s(t); with
// x = sdot^2 and u = sddot, joint velocity is q'(s) sdot and joint acceleration q'(s) u + q''(s) x.
// The path is cut into a grid s_0 = 0 < s_1 < ... < s_N = L: every piece boundary (hence every
// stop) is a grid point; a line is one interval; an arc is cut into intervals at most
// `grid_step_rad` long and turning at most `grid_arc_angle_rad`. u is constant on each arc
// interval, so x is linear in s there. The constraints of interval i hold on the whole interval,
// not only at its ends:
//   velocity       |q'_j(s)| sdot <= v_j            at every s (x is linear: both ends suffice;
//                                                   on arcs max |q'_j| over the interval is used)
//   acceleration   |q'_j(s) u + q''_j(s) x(s)| <= a_j  at every s (lines: q'' = 0, exact; arcs:
//                                                   every corner of the box of q'_j, q''_j over the
//                                                   interval and x at both ends)
// Backward pass: the controllable sets K_i = [0, x_max_i] (K_N = {0}: the motion ends at rest;
// sharp corners, where the direction jumps, get K = {0}); forward pass from x_0 = 0, taking at each
// interval the largest u that keeps x_{i+1} in K_{i+1}. On a line, whose constraints do not depend
// on x, the controllable sets at its ends are exact and the motion between them is then made
// bang-bang (accelerate at the limit, cruise at the speed limit if reached, decelerate): exactly
// time-optimal. On arcs this is the time-optimal profile on the grid; the grid costs a little
// time, never a limit. Limits are applied with a relative margin of 1e-6 so rounding never
// crosses them.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/trajectory/blended_path.hpp"

namespace apfstar {

/// Caps on the sizes that follow from the input, each checked before anything of that size is
/// allocated and refused with an InputError that gives the number and how to lower it
/// (docs/errors.md, "Absurd sizes"). A sample is ~150 bytes in memory, ~350 in trajectory.csv.
inline constexpr double kMaxTrajectorySamples = 1e6;
inline constexpr std::size_t kMaxTrajectoryWaypoints = 1'000'000;
inline constexpr double kMaxTrajectoryGridIntervals = 2e6;

/// The number of samples sample(rate_hz) returns for a trajectory of `duration_s` (a double: it
/// may be far beyond any integer type).
[[nodiscard]] double trajectory_sample_count(double duration_s, double rate_hz);
/// Throws InputError when a trajectory of `duration_s` sampled at `rate_hz` would have more than
/// kMaxTrajectorySamples samples; `at_least`: the duration is a lower bound (before planning).
void check_trajectory_samples(double duration_s, double rate_hz, bool at_least = false);

/// Per-joint limits (rad/s, rad/s^2), all positive.
struct JointLimits {
  Joints velocity_rad_s = Joints::Ones();
  Joints acceleration_rad_s2 = Joints::Ones();
};

/// A lower bound of the duration of any motion from `from` to `to` within `limits`: each joint
/// must cover its own distance, at best accelerating, cruising and braking at its limits.
[[nodiscard]] double min_duration_s(const JointLimits& limits, const Joints& from, const Joints& to);

/// The robot's limits (robot file: max_velocity, max_acceleration) at a speed scale k in (0, 1]:
/// velocities times k, accelerations times k^2, so that the trajectory is the full-speed one
/// played back k times slower (its duration is divided by k).
[[nodiscard]] JointLimits joint_limits(const Robot& robot, double speed_scale = 1.0);

struct TimingSettings {
  /// The speed scale k of joint_limits (0, 1].
  double speed_scale = 1.0;
  /// Samples per second of sample() (the exported trajectory).
  double sample_rate_hz = 250.0;
  /// delta of the corner blends (rad): how far the motion may leave the polyline at a corner.
  /// Each blend is certified collision-free as an arc (certify_piece); where it is not, delta is
  /// halved up to 6 times, then the corner is sharp and the motion stops there. 0: stop at every
  /// corner.
  double blend_deviation_rad = deg_to_rad(1.0);
  /// Grid spacing along arcs (rad) and the most an arc may turn between grid points (rad).
  double grid_step_rad = 0.01;
  double grid_arc_angle_rad = deg_to_rad(2.0);
  /// The clearance checks of the blends (margin_m: the clearance the arcs keep).
  MotionCheckSettings motion;
};

/// The state of a timed trajectory at one instant.
struct TrajectoryState {
  double time_s = 0.0;
  Joints position_rad = Joints::Zero();
  Joints velocity_rad_s = Joints::Zero();
  Joints acceleration_rad_s2 = Joints::Zero();
};

/// s(t) as a sequence of constant-sddot intervals over a blended path.
class Trajectory {
 public:
  struct Knot {
    double s = 0.0;     ///< path parameter (rad)
    double sdot = 0.0;  ///< ds/dt (rad/s) at the knot
    double t = 0.0;     ///< time (s) at the knot
    double u = 0.0;     ///< sddot on the interval that starts here (rad/s^2); 0 at the last knot
    int piece = 0;      ///< the path piece of the interval that starts here
  };

  Trajectory() = default;
  Trajectory(BlendedPath path, std::vector<Knot> knots);

  [[nodiscard]] double duration_s() const { return knots_.empty() ? 0.0 : knots_.back().t; }
  [[nodiscard]] const BlendedPath& path() const { return path_; }
  [[nodiscard]] const std::vector<Knot>& knots() const { return knots_; }

  /// The exact state at time t (clamped to [0, duration]): within an interval, s = s_i +
  /// sdot_i tau + u_i tau^2 / 2. Right-continuous in the acceleration; at t >= duration the
  /// robot is at rest at the path's end (velocity and acceleration 0).
  [[nodiscard]] TrajectoryState at(double t_s) const;
  /// States at t = k / rate_hz for k = 0, 1, ... below the duration, then at the duration itself
  /// (so the last sample is the path's end, at rest, and no gap exceeds 1 / rate_hz). More than
  /// kMaxTrajectorySamples samples are refused (InputError) before any is made.
  [[nodiscard]] std::vector<TrajectoryState> sample(double rate_hz) const;

 private:
  BlendedPath path_;
  std::vector<Knot> knots_;
};

/// The time-optimal trajectory along `path` within `limits` (settings: the grid). A path of zero
/// length gives a trajectory of duration 0. A grid of more than kMaxTrajectoryGridIntervals
/// intervals is refused (InputError) before it is built.
[[nodiscard]] Trajectory time_parameterize(const BlendedPath& path, const JointLimits& limits,
                                           const TimingSettings& settings = {});

/// What plan_trajectory did to the corners.
struct TimedPath {
  Trajectory trajectory;
  int blended_corners = 0;         ///< corners passed on a certified blend
  int stopped_corners = 0;         ///< corners where the motion stops (blend not certified, or reversal)
  double max_deviation_rad = 0.0;  ///< the largest blend deviation from a corner used
};

/// Blends every corner of a certified polyline within settings.blend_deviation_rad (each blend
/// certified by certify_piece, else halved, else sharp), then time_parameterize with
/// joint_limits(robot, settings.speed_scale). A path of more than kMaxTrajectoryWaypoints
/// waypoints is refused (InputError) before any work.
[[nodiscard]] TimedPath plan_trajectory(const CollisionModel& model, std::span<const Joints> path,
                                        const TimingSettings& settings = {});
/// The same, stopping at every corner whose configuration is one of `stop_at` (a task's targets,
/// pipeline/task.hpp): those corners stay sharp. A stop where the path runs straight on (the
/// joint motion collinear within 1e-9 rad) is passed without stopping, as any straight corner.
[[nodiscard]] TimedPath plan_trajectory(const CollisionModel& model, std::span<const Joints> path,
                                        const TimingSettings& settings, std::span<const Joints> stop_at);

}  // namespace apfstar
