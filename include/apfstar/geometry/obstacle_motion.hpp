// How an obstacle moves (a scenario's `motion:`, for `apfstar simulate`): a constant velocity
// from t = 0, or a piecewise-linear path of its position through timed waypoints, holding still
// before the first and after the last. The obstacle is translated, never turned; its position is
// its reference point (reference_point below). Static planning (`plan`, `check`) sees every
// obstacle where it is at t = 0. Metres, seconds.
#pragma once

#include <vector>

#include "apfstar/core/types.hpp"

namespace apfstar {

struct MotionWaypoint {
  double t_s = 0.0;
  Vec3 position_m = Vec3::Zero();
};

struct ObstacleMotion {
  /// Used when `waypoints` is empty: the displacement at t is velocity_m_s * t.
  Vec3 velocity_m_s = Vec3::Zero();
  /// Times strictly increasing, from >= 0; the reference point is at position_m at t_s.
  std::vector<MotionWaypoint> waypoints;

  /// Where the reference point is at time t_s, for an obstacle whose reference point is
  /// `reference_m` as written (at rest, t = 0 for a velocity).
  [[nodiscard]] Vec3 position_m(double t_s, const Vec3& reference_m) const;
  /// The largest speed of the motion (m/s): |velocity|, or the fastest waypoint segment.
  [[nodiscard]] double max_speed_m_s() const;
};

}  // namespace apfstar
