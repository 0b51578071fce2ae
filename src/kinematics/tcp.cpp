#include "apfstar/kinematics/tcp.hpp"

#include <algorithm>
#include <cmath>

#include "apfstar/kinematics/inverse.hpp"
#include "ik_search.hpp"

namespace apfstar {

Frame tcp_pose(const ForwardKinematics& fk, const Frame& tcp, const Joints& q) {
  const Frame f = fk.flange(q);
  return {f.rotation * tcp.rotation, f.apply(tcp.origin_m)};
}

Frame flange_pose_for_tcp(const Frame& tcp_target, const Frame& tcp) {
  Frame f;
  f.rotation = tcp_target.rotation * tcp.rotation.transpose();
  f.origin_m = tcp_target.origin_m - f.rotation * tcp.origin_m;
  return f;
}

std::vector<Joints> solve_tcp_pose(const Robot& robot, const Frame& tcp, const Frame& tcp_target,
                                   const Joints& reference) {
  return solve_pose(robot, flange_pose_for_tcp(tcp_target, tcp), reference);
}

std::vector<Joints> solve_tcp_position(const Robot& robot, const Frame& tcp, const Vec3& position_m,
                                       const Joints& reference) {
  if (tcp.origin_m.norm() == 0.0) return solve_position(robot, position_m, reference);
  const Mat3 ref_rotation = ForwardKinematics(robot).flange(reference).rotation;
  const auto try_rotation = [&](const Mat3& flange_rotation) {
    const Frame flange{flange_rotation, position_m - flange_rotation * tcp.origin_m};
    return solve_pose(robot, flange, reference);
  };
  std::vector<Joints> sols = try_rotation(ref_rotation);
  if (!sols.empty()) return sols;
  for (const Vec3& dir : ik_search::coarse_directions()) {
    const Mat3 onto = Eigen::Quaterniond::FromTwoVectors(ref_rotation.col(2), dir).toRotationMatrix();
    sols = try_rotation(onto * ref_rotation);
    if (!sols.empty()) return sols;
  }
  return {};
}

double tcp_path_length_m(const ForwardKinematics& fk, const Frame& tcp, const std::vector<Joints>& path) {
  constexpr double kMaxJointStep = kPi / 720.0;  // 0.25 deg, as flange_path_length_m
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Joints d = path[k + 1] - path[k];
    const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / kMaxJointStep)));
    Vec3 prev = tcp_pose(fk, tcp, path[k]).origin_m;
    for (int i = 1; i <= n; ++i) {
      const Vec3 p = tcp_pose(fk, tcp, i == n ? path[k + 1] : Joints(path[k] + (double(i) / n) * d)).origin_m;
      length += (p - prev).norm();
      prev = p;
    }
  }
  return length;
}

double rotation_angle_rad(const Mat3& a, const Mat3& b) { return Eigen::AngleAxisd(Mat3(a.transpose() * b)).angle(); }

}  // namespace apfstar
