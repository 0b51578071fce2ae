#include "apfstar/planning/path_metrics.hpp"

#include <cmath>

namespace apfstar {

double flange_path_length_m(const ForwardKinematics& fk, std::span<const Joints> path) {
  constexpr double kMaxJointStep = kPi / 720.0;  // 0.25 deg
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Joints d = path[k + 1] - path[k];
    const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / kMaxJointStep)));
    Vec3 prev = fk.flange_position(path[k]);
    for (int i = 1; i <= n; ++i) {
      const Vec3 p = fk.flange_position(i == n ? path[k + 1] : Joints(path[k] + (double(i) / n) * d));
      length += (p - prev).norm();
      prev = p;
    }
  }
  return length;
}

PathMetrics measure_path(const CollisionModel& model, std::span<const Joints> path, const Vec3& goal_position_m) {
  PathMetrics m;
  m.waypoints = static_cast<int>(path.size());
  if (path.empty()) return m;
  m.path_length_m = flange_path_length_m(model.kinematics(), path);
  for (std::size_t k = 0; k + 1 < path.size(); ++k) m.joint_path_length_rad += (path[k + 1] - path[k]).norm();
  m.target_error_m = (model.kinematics().flange_position(path.back()) - goal_position_m).norm();
  const PathCheck check = check_path(model, path);
  m.collision_free = check.collision_free;
  m.min_clearance_m = check.min_clearance_m;
  m.within_limits = true;
  for (const Joints& q : path) m.within_limits = m.within_limits && model.robot().within_limits(q, 1e-9);
  return m;
}

}  // namespace apfstar
