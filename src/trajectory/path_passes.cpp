#include "path_passes.hpp"

#include <algorithm>
#include <cmath>

#include "apfstar/planning/path_metrics.hpp"

namespace apfstar::passes {

double flange_length(const ForwardKinematics& fk, const Joints& a, const Joints& b, double step_rad) {
  if (step_rad <= 0.0) {
    const Joints pair[2] = {a, b};
    return flange_path_length_m(fk, pair);
  }
  const Joints d = b - a;
  const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / step_rad)));
  double length = 0.0;
  Vec3 prev = fk.flange_position(a);
  for (int i = 1; i <= n; ++i) {
    const Vec3 q = fk.flange_position(i == n ? b : Joints(a + (double(i) / n) * d));
    length += (q - prev).norm();
    prev = q;
  }
  return length;
}

double flange_length_lower_bound(const ForwardKinematics& fk, const Joints& a, const Joints& b, double step_rad,
                                 int chords) {
  const Joints d = b - a;
  const double s = step_rad > 0.0 ? step_rad : kPi / 720.0;  // flange_path_length_m's 0.25 deg
  const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / s)));
  const int m = std::min(n, chords);
  double length = 0.0;
  Vec3 prev = fk.flange_position(a);
  for (int i = 1; i <= m; ++i) {
    const int k = static_cast<int>((static_cast<long long>(i) * n) / m);  // sample index, k = n at i = m
    const Vec3 q = fk.flange_position(k == n ? b : Joints(a + (double(k) / n) * d));
    length += (q - prev).norm();
    prev = q;
  }
  return length;
}

bool try_chain(const CollisionModel& model, const std::vector<Joints>& pts, double old_joint, double old_flange,
               const MotionCheckSettings& motion, double step_rad, bool certify, std::vector<double>& joint,
               std::vector<double>& flange, int& checks) {
  const ForwardKinematics& fk = model.kinematics();
  const std::size_t n = pts.size() - 1;
  joint.assign(n, 0.0);
  flange.assign(n, 0.0);
  double new_joint = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    joint[k] = (pts[k + 1] - pts[k]).norm();
    new_joint += joint[k];
  }
  if (!(new_joint < old_joint - 1e-12)) return false;
  // Cheap early rejections. A shortcut in joint space often lengthens the flange's path: chords of
  // a subset of the samples bound the sampled length from below (eight on the longest segment).
  std::size_t longest = 0;
  for (std::size_t k = 1; k < n; ++k) longest = joint[k] > joint[longest] ? k : longest;
  double bound = 0.0;
  for (std::size_t k = 0; k < n; ++k) bound += (fk.flange_position(pts[k + 1]) - fk.flange_position(pts[k])).norm();
  if (bound > old_flange) return false;
  bound += flange_length_lower_bound(fk, pts[longest], pts[longest + 1], step_rad, 8) -
           (fk.flange_position(pts[longest + 1]) - fk.flange_position(pts[longest])).norm();
  if (bound > old_flange) return false;
  // And it may collide: the clearance at a few points along each new segment (rejecting is
  // always safe; only check_segment certifies).
  const double spacing = 0.1;
  const int max_levels = 4;
  for (std::size_t k = 0; k < n; ++k) {
    const int levels = std::clamp(static_cast<int>(std::ceil(std::log2(joint[k] / spacing + 1.0))), 1, max_levels);
    for (int level = 1; level <= levels; ++level) {  // midpoint first, then quarters, eighths...
      const int parts = 1 << level;
      for (int m = 1; m < parts; m += 2) {
        const Joints q = pts[k] + (static_cast<double>(m) / parts) * (pts[k + 1] - pts[k]);
        if (!(model.clearance_m(q) > motion.margin_m + motion.contact_tolerance_m)) return false;
      }
    }
  }
  // The flange's length (coarse) before the certification, which costs more.
  double new_flange = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    flange[k] = flange_length(fk, pts[k], pts[k + 1], step_rad);
    new_flange += flange[k];
  }
  if (!(new_flange <= old_flange)) return false;
  if (!certify) return true;
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return joint[a] > joint[b]; });
  for (const std::size_t k : order) {
    ++checks;
    if (!check_segment(model, pts[k], pts[k + 1], motion).collision_free) return false;
  }
  return true;
}

}  // namespace apfstar::passes
