#include "apfstar/geometry/obstacle_motion.hpp"

#include <algorithm>

namespace apfstar {

Vec3 ObstacleMotion::position_m(double t_s, const Vec3& reference_m) const {
  if (waypoints.empty()) return reference_m + velocity_m_s * std::max(t_s, 0.0);
  if (t_s <= waypoints.front().t_s) return waypoints.front().position_m;
  if (t_s >= waypoints.back().t_s) return waypoints.back().position_m;
  const auto next = std::upper_bound(waypoints.begin(), waypoints.end(), t_s,
                                     [](double t, const MotionWaypoint& w) { return t < w.t_s; });
  const MotionWaypoint& b = *next;
  const MotionWaypoint& a = *(next - 1);
  const double u = (t_s - a.t_s) / (b.t_s - a.t_s);
  return a.position_m + u * (b.position_m - a.position_m);
}

double ObstacleMotion::max_speed_m_s() const {
  if (waypoints.empty()) return velocity_m_s.norm();
  double fastest = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const double dt = waypoints[i].t_s - waypoints[i - 1].t_s;
    fastest = std::max(fastest, (waypoints[i].position_m - waypoints[i - 1].position_m).norm() / dt);
  }
  return fastest;
}

}  // namespace apfstar
