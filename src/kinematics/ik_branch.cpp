#include "apfstar/kinematics/ik_branch.hpp"

#include <cmath>

#include "apfstar/kinematics/forward.hpp"
#include "apfstar/kinematics/inverse.hpp"

namespace apfstar {

int ik_branch(const Robot& robot, const Joints& q) {
  if (robot.chain || !ClosedFormIk::create(robot)) return -1;
  const auto& j = robot.joints;
  const double theta1 = q[0] + j[0].offset_rad;
  const double theta3 = q[2] + j[2].offset_rad;
  const double theta5 = q[4] + j[4].offset_rad;
  // The wrist centre is frame 4's origin (a4 = a5 = d5 = 0); in the base it is
  // Rotz(theta1) (A, B, .): A is its component along joint 1's heading.
  const Vec3 c = ForwardKinematics(robot).frames(q)[4].origin_m;
  const double a = c.x() * std::cos(theta1) + c.y() * std::sin(theta1);
  const double s_alpha3 = std::sin(j[2].alpha_rad) >= 0 ? 1.0 : -1.0;
  const double phi = std::atan2(-s_alpha3 * j[3].d_m, j[2].a_m);
  const bool back = a < 0;
  const bool elbow = std::sin(theta3 + phi) < 0;
  const bool flipped = std::sin(theta5) < 0;
  return (back ? 4 : 0) + (elbow ? 2 : 0) + (flipped ? 1 : 0);
}

Confdata abb_confdata(const Robot& robot, const Joints& q) {
  const auto quadrant = [](double q_rad) { return static_cast<int>(std::floor(q_rad / (kPi / 2) + 1e-12)); };
  return {quadrant(q[0]), quadrant(q[3]), quadrant(q[5]), ik_branch(robot, q)};
}

}  // namespace apfstar
