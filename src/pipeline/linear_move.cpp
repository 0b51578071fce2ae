#include "apfstar/pipeline/linear_move.hpp"

#include <cmath>
#include <sstream>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/core/number_text.hpp"
#include "apfstar/kinematics/tcp.hpp"

namespace apfstar {
namespace {

std::string fmt(double v) { return number_text(v, 4); }

}  // namespace

LinearMove linear_move(const CollisionModel& model, const Frame& tcp, const Joints& q_from, const Vec3& offset_m,
                       double clearance_m) {
  const Robot& robot = model.robot();
  const Frame start = tcp_pose(model.kinematics(), tcp, q_from);
  const double length = offset_m.norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / kLinearStepM - 1e-9)));  // 0.06 m: 60 steps
  LinearMove out;
  out.path.reserve(static_cast<std::size_t>(n) + 1);
  out.path.push_back(q_from);
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    const Frame pose{start.rotation, start.origin_m + s * offset_m};
    const std::vector<Joints> sols = solve_tcp_pose(robot, tcp, pose, out.path.back());
    const std::string at = " at " + fmt(s * length) + " m of " + fmt(length) + " m from the line's start";
    if (sols.empty()) {
      out.error = "the straight line leaves the workspace" + at;
      return out;
    }
    const Joints& q = sols.front();  // the closest to the sample before
    const Joints step = (q - out.path.back()).cwiseAbs();
    int j = 0;
    if (step.maxCoeff(&j) > kLinearMaxJointStepRad) {
      out.error = "the straight line crosses a singularity" + at + " (joint " + std::to_string(j + 1) + " turns " +
                  fmt(rad_to_deg(step[j])) + " deg within " + fmt(1e3 * length / n) + " mm)";
      return out;
    }
    out.path.push_back(q);
  }
  MotionCheckSettings motion;
  motion.margin_m = clearance_m;
  const PathCheck check = check_path(model, out.path, motion);
  if (!check.collision_free) {
    const double s = (check.first_colliding_segment + check.first_failure.stop_t) / n;
    out.error = "the straight line collides at " + fmt(s * length) + " m of " + fmt(length) +
                " m from the line's start: " + model.describe(check.first_failure.stop_pair) + " come within " +
                fmt(clearance_m) + " m (the clearance margin)";
  }
  return out;
}

}  // namespace apfstar
