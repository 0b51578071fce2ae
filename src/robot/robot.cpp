#include "apfstar/robot/robot.hpp"

#include <algorithm>
#include <cmath>

namespace apfstar {
namespace {

/// Distance of `x` from the line through `p` along the unit vector `u`.
double line_distance_m(const Vec3& x, const Vec3& p, const Vec3& u) {
  const Vec3 w = x - p;
  return (w - w.dot(u) * u).norm();
}

/// DH: along the chain from joint j's axis, d_{j+1} runs along the axis itself and adds
/// nothing; every later link adds at most its length; then the capsule's own offset.
double dh_motion_bound_m(const Robot& robot, const LinkCapsule& c, int j) {
  double r = std::fabs(robot.joints[j].a_m);
  for (int m = j + 1; m < c.frame; ++m) r += std::hypot(robot.joints[m].a_m, robot.joints[m].d_m);
  return r + std::max(c.start_m.norm(), c.end_m.norm());
}

/// Chain: joint j's axis is fixed in frame j+1 (through the child origin, along axis_j). A point
/// of frame f is reached from that origin through the link origins j+2..f, each a fixed vector
/// in its parent frame, so by the triangle inequality its distance from the axis is at most the
/// first origin's (constant) distance from the axis plus the later origins' lengths plus the
/// point's distance from frame f's link origin.
double chain_motion_bound_m(const JointChain& chain, const LinkCapsule& c, int j) {
  // A point given in frame 6 sits at tip.apply(x) in joint 6's child frame.
  const auto in_link = [&](const Vec3& x) { return c.frame == kDof ? chain.tip.apply(x) : x; };
  const Vec3 axis = chain.joints[j].axis;
  if (c.frame == j + 1) {
    // Capsule on the joint's own child link: exact over the segment (distance to a line is
    // convex, so its maximum is at an end point).
    return std::max(line_distance_m(in_link(c.start_m), Vec3::Zero(), axis),
                    line_distance_m(in_link(c.end_m), Vec3::Zero(), axis));
  }
  double r = line_distance_m(chain.joints[j + 1].origin.origin_m, Vec3::Zero(), axis);
  for (int m = j + 2; m < c.frame; ++m) r += chain.joints[m].origin.origin_m.norm();
  return r + std::max(in_link(c.start_m).norm(), in_link(c.end_m).norm());
}

}  // namespace

double joint_motion_bound_m(const Robot& robot, const LinkCapsule& c, int j) {
  if (c.frame <= j) return 0.0;
  return robot.chain ? chain_motion_bound_m(*robot.chain, c, j) : dh_motion_bound_m(robot, c, j);
}

Joints Robot::lower_limits() const {
  Joints q;
  for (int i = 0; i < kDof; ++i) q[i] = joints[i].min_rad;
  return q;
}

Joints Robot::upper_limits() const {
  Joints q;
  for (int i = 0; i < kDof; ++i) q[i] = joints[i].max_rad;
  return q;
}

int Robot::first_joint_outside_limits(const Joints& q, double tolerance_rad) const {
  for (int i = 0; i < kDof; ++i) {
    // Written so that NaN counts as outside.
    if (!(q[i] >= joints[i].min_rad - tolerance_rad && q[i] <= joints[i].max_rad + tolerance_rad)) {
      return i;
    }
  }
  return -1;
}

bool Robot::within_limits(const Joints& q, double tolerance_rad) const {
  return first_joint_outside_limits(q, tolerance_rad) < 0;
}

Robot irb120() {
  Robot r;
  r.name = "irb120";
  // Table 1 of the paper; joint names as ABB numbers its axes.
  // d, a, alpha, offset, min, max (degrees for angles).
  struct Row {
    double d, a, alpha_deg, offset_deg, min_deg, max_deg, vmax_deg_s, amax_deg_s2;
  };
  // Maximum speeds: ABB's product specification (250, 250, 250, 320, 320, 420 deg/s).
  // Accelerations: see docs/paper-notes.md ("Joint acceleration limits").
  const Row rows[kDof] = {
      {0.290, 0.00, -90.0, 0.0, -165.0, 165.0, 250.0, 1000.0},
      {0.000, 0.27, 0.0, -90.0, -110.0, 110.0, 250.0, 1000.0},
      {0.000, 0.07, -90.0, 0.0, -110.0, 70.0, 250.0, 1000.0},
      {0.302, 0.00, 90.0, 0.0, -160.0, 160.0, 320.0, 1500.0},
      {0.000, 0.00, -90.0, 0.0, -120.0, 120.0, 320.0, 1500.0},
      {0.072, 0.00, 0.0, -180.0, -400.0, 400.0, 420.0, 2000.0},
  };
  for (int i = 0; i < kDof; ++i) {
    DhJoint& j = r.joints[i];
    j.name = "joint_" + std::to_string(i + 1);
    j.d_m = rows[i].d;
    j.a_m = rows[i].a;
    j.alpha_rad = deg_to_rad(rows[i].alpha_deg);
    j.offset_rad = deg_to_rad(rows[i].offset_deg);
    j.min_rad = deg_to_rad(rows[i].min_deg);
    j.max_rad = deg_to_rad(rows[i].max_deg);
    j.max_velocity_rad_s = deg_to_rad(rows[i].vmax_deg_s);
    j.max_acceleration_rad_s2 = deg_to_rad(rows[i].amax_deg_s2);
  }
  // The paper's three cylinders (Fig. 3) as capsules; radii in docs/paper-notes.md.
  // Upper arm: joint 2 axis (frame 1 origin = (-a2, 0, 0) in frame 2) to joint 3 axis.
  r.capsules.push_back({"upper_arm", 2, Vec3(-0.27, 0, 0), Vec3(0, 0, 0), 0.065});
  // Forearm: elbow (frame 3 origin) along z3 to the wrist centre (d4 = 0.302).
  r.capsules.push_back({"forearm", 3, Vec3(0, 0, 0), Vec3(0, 0, 0.302), 0.055});
  // Wrist and flange: wrist centre (d6 = 0.072 behind the flange) to the flange.
  r.capsules.push_back({"wrist", 6, Vec3(0, 0, -0.072), Vec3(0, 0, 0), 0.045});
  // Eq. (6): of the three, only upper arm and wrist are not directly joined.
  r.self_collision_pairs.push_back({0, 2});
  // The base column up to the shoulder axis (d1 = 0.29); obstacles may not intersect it.
  r.base_column = {"base", 0, Vec3(0, 0, 0), Vec3(0, 0, 0.29), 0.09};
  return r;
}

}  // namespace apfstar
