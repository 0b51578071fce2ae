// Why a position or a pose has no IK solution within the limits: the messages of
// describe_unreachable and describe_unreachable_pose (inverse.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "apfstar/kinematics/inverse.hpp"
#include "ik_search.hpp"

namespace apfstar {

using ik_search::fine_directions;
using ik_search::reach_bounds;
using ik_search::ReachBounds;

namespace {

/// A number with 3 decimals, as long as it takes (never cut).
std::string fixed3(double v) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << v;
  return s.str();
}

std::string point_text(const Vec3& p) {
  std::ostringstream s;
  s << '(' << fixed3(p.x()) << ", " << fixed3(p.y()) << ", " << fixed3(p.z()) << ')';
  return s.str();
}

/// The rotation angle between two orientations, in radians.
double rotation_between(const Mat3& a, const Mat3& b) { return Eigen::AngleAxisd(Mat3(a.transpose() * b)).angle(); }

}  // namespace

std::string describe_unreachable(const Robot& robot, const Vec3& position_m) {
  const Vec3& p = position_m;
  const auto& j = robot.joints;
  double reach = 0, inner = 0, dist = 0;
  std::string where = "from the shoulder";
  if (ClosedFormIk::create(robot)) {
    const ReachBounds b = reach_bounds(robot, p);
    dist = b.distance;
    reach = b.reach;
    inner = b.inner;
  } else {
    // No closed form: a crude bound, the length of the chain beyond joint 1's origin.
    dist = (p - Vec3(0, 0, j[0].d_m)).norm();
    for (int i = 0; i < kDof; ++i) reach += std::hypot(j[i].a_m, i == 0 ? 0.0 : j[i].d_m);
    where = "from the base at the height of joint 2";
    if (robot.chain) {
      // From joint 1's child origin (fixed: joint 1 turns about it), the link origins' lengths.
      const auto& c = *robot.chain;
      dist = (p - c.joints[0].origin.origin_m).norm();
      reach = c.tip.origin_m.norm();
      for (int i = 1; i < kDof; ++i) reach += c.joints[i].origin.origin_m.norm();
      where = "from the origin of joint 1";
    }
  }
  // Built as a string, never in a fixed buffer: a huge coordinate must not cut off the reason.
  if (!p.allFinite()) {
    std::ostringstream s;
    s << "position (" << p.x() << ", " << p.y() << ", " << p.z() << ") is not a finite point";
    return s.str();
  }
  std::string head = "position ";
  head += point_text(p);
  head += " is " + fixed3(dist) + " m " + where;
  if (dist > reach) return head + ", beyond the arm's reach of " + fixed3(reach) + " m";
  if (dist < inner) {
    return head + ", inside the inner void of radius " + fixed3(inner) + " m that the arm cannot reach";
  }
  if (solve_position(robot, p, Joints::Zero()).empty()) {
    return head + ", within the arm's reach of " + fixed3(reach) +
           " m, but outside the joint limits: no configuration within the limits of the six joints reaches it";
  }
  return head + " and reachable within the joint limits";
}

double nearest_orientation_deg(const Robot& robot, const Frame& flange_pose, const Joints& reference) {
  const Vec3& p = flange_pose.origin_m;
  const Mat3& want = flange_pose.rotation;
  double best = kPi;  // radians; stays above pi when nothing reaches the position
  bool found = false;
  const ForwardKinematics fk(robot);
  for (const Joints& q : solve_position(robot, p, reference)) {
    best = std::min(best, rotation_between(fk.flange(q).rotation, want));
    found = true;
  }
  if (!found) return std::numeric_limits<double>::infinity();
  if (best < 1e-9) return 0.0;
  const auto ik = ClosedFormIk::create(robot);
  if (!ik) return rad_to_deg(best);
  // Tilt the flange axis toward each of 4096 directions by the shortest rotation (its angle is
  // the angle between the axes): the smallest tilt the closed form reaches within the limits.
  IkSolutionSet set;
  const Vec3 z = want.col(2);
  const auto reaches = [&](const Mat3& rotation) {
    ik->solve(Frame{rotation, p}, set, reference[0], reference[3]);
    return set.count > 0;
  };
  std::optional<Vec3> toward;
  for (const Vec3& dir : fine_directions()) {
    const double tilt = std::acos(std::clamp(z.dot(dir), -1.0, 1.0));
    if (tilt >= best) continue;
    if (reaches(Eigen::Quaterniond::FromTwoVectors(z, dir).toRotationMatrix() * want)) {
      best = tilt;
      toward = dir;
    }
  }
  if (toward && z.cross(*toward).norm() > 1e-12) {
    // Refine along that arc: the reachable tilt stays an upper bound of the nearest one.
    const Vec3 axis = z.cross(*toward).normalized();
    double lo = 0.0;
    for (int k = 0; k < 40 && best - lo > 1e-6; ++k) {
      const double mid = 0.5 * (lo + best);
      if (reaches(Eigen::AngleAxisd(mid, axis).toRotationMatrix() * want)) {
        best = mid;
      } else {
        lo = mid;
      }
    }
  }
  return rad_to_deg(best);
}

std::string describe_unreachable_pose(const Robot& robot, const Frame& flange_pose, const Joints& reference) {
  const Vec3& p = flange_pose.origin_m;
  const double off_deg = nearest_orientation_deg(robot, flange_pose, reference);
  if (!std::isfinite(off_deg)) return describe_unreachable(robot, p);
  std::ostringstream deg;
  deg.precision(off_deg < 1 ? 2 : 3);
  deg << off_deg;
  std::ostringstream m;
  m << "the orientation cannot be reached at position " << point_text(p)
    << ": the position is reachable within the joint limits, but not with this flange orientation; the nearest "
       "orientation reachable there is "
    << deg.str() << " deg away";
  return m.str();
}

}  // namespace apfstar
