// What the shortcut and smoothing passes share (private to src/trajectory): the coarse flange
// length they decide on, the measured path they edit, and the certified chain they try.
#pragma once

#include <random>
#include <span>
#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/trajectory/shortcut.hpp"
#include "apfstar/trajectory/smoothing.hpp"

namespace apfstar::passes {

/// Points closer than this (rad) along a segment are the segment's end itself.
inline constexpr double kSnapRad = 1e-9;

/// Our own mapping of the generator's 64 bits to [0, 1): 53 bits, platform-independent.
inline double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// The passes decide on the flange's length sampled at most 4 deg per joint (16 times cheaper than
/// the reported metric's 0.25 deg), then verify their result with the metric itself.
inline constexpr double kCoarseStepRad = kPi / 45.0;

/// The flange's sampled length along the straight joint segment a-b: chords between samples at
/// most `step_rad` apart in every joint (flange_path_length_m's rule with another step).
[[nodiscard]] double flange_length(const ForwardKinematics& fk, const Joints& a, const Joints& b, double step_rad);

/// A lower bound of flange_length(fk, a, b, step_rad) from `chords` of its samples: a subset of the
/// sample points, ends included, so by the triangle inequality its chord sum is no longer.
[[nodiscard]] double flange_length_lower_bound(const ForwardKinematics& fk, const Joints& a, const Joints& b,
                                               double step_rad, int chords);

/// A path with the joint and flange length of each segment, and their prefix sums.
struct MeasuredPath {
  std::vector<Joints> q;
  std::vector<char> pending;                  // per segment: not certified yet (lazy random shortcuts)
  std::vector<double> joint, flange;          // per segment
  std::vector<double> joint_sum, flange_sum;  // prefix: [k] = total of segments 0..k-1

  void measure(const ForwardKinematics& fk, double step_rad) {
    pending.assign(q.size() - 1, 0);
    joint.assign(q.size() - 1, 0.0);
    flange.assign(q.size() - 1, 0.0);
    for (std::size_t k = 0; k + 1 < q.size(); ++k) {
      joint[k] = (q[k + 1] - q[k]).norm();
      flange[k] = flange_length(fk, q[k], q[k + 1], step_rad);
    }
    sums();
  }
  void sums() {
    joint_sum.assign(q.size(), 0.0);
    flange_sum.assign(q.size(), 0.0);
    for (std::size_t k = 0; k + 1 < q.size(); ++k) {
      joint_sum[k + 1] = joint_sum[k] + joint[k];
      flange_sum[k + 1] = flange_sum[k] + flange[k];
    }
  }
  /// Replaces the waypoints strictly between i and j by `mid` (whose segments have the lengths
  /// given, i to mid[0] first).
  void splice(std::size_t i, std::size_t j, const std::vector<Joints>& mid, const std::vector<double>& mid_joint,
              const std::vector<double>& mid_flange, bool mid_pending) {
    pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(i), pending.begin() + static_cast<std::ptrdiff_t>(j));
    pending.insert(pending.begin() + static_cast<std::ptrdiff_t>(i), mid_joint.size(), mid_pending ? 1 : 0);
    q.erase(q.begin() + static_cast<std::ptrdiff_t>(i + 1), q.begin() + static_cast<std::ptrdiff_t>(j));
    q.insert(q.begin() + static_cast<std::ptrdiff_t>(i + 1), mid.begin(), mid.end());
    joint.erase(joint.begin() + static_cast<std::ptrdiff_t>(i), joint.begin() + static_cast<std::ptrdiff_t>(j));
    joint.insert(joint.begin() + static_cast<std::ptrdiff_t>(i), mid_joint.begin(), mid_joint.end());
    flange.erase(flange.begin() + static_cast<std::ptrdiff_t>(i), flange.begin() + static_cast<std::ptrdiff_t>(j));
    flange.insert(flange.begin() + static_cast<std::ptrdiff_t>(i), mid_flange.begin(), mid_flange.end());
    sums();
  }
};

/// Certifies the chain pts[0] -> pts[1] -> ... and measures it; false when a segment fails or the
/// chain is not shorter than (old_joint, old_flange). The longest segment is checked first.
/// `certify` false (lazy): everything but check_segment, with denser clearance samples; the caller
/// certifies the segments that survive.
bool try_chain(const CollisionModel& model, const std::vector<Joints>& pts, double old_joint, double old_flange,
               const MotionCheckSettings& motion, double step_rad, bool certify, std::vector<double>& joint,
               std::vector<double>& flange, int& checks);

/// Both shortcut phases, deciding on flange lengths sampled with `step_rad` (0: the metric's own).
/// `lazy`: random shortcuts are accepted on everything but check_segment (most are cut away again
/// by later shortcuts or the greedy pass); the segments of the result that came from them are
/// certified at the end, and if one fails `lazy_failed` is set (the caller reruns eagerly).
ShortcutResult shortcut_phases(const CollisionModel& model, std::span<const Joints> path,
                               const ShortcutSettings& settings, double step_rad, bool lazy, bool& lazy_failed);

/// The shortcut pass with its input's flange length (flange_path_length_m) when known (< 0: not).
ShortcutResult shortcut_verified(const CollisionModel& model, std::span<const Joints> path,
                                 const ShortcutSettings& settings, double input_flange_m, bool input_certified,
                                 double& output_flange_m);

/// The smoothing pass with its input's flange length (flange_path_length_m) when known (< 0: not).
/// `verified_flange_m`: set to the result's flange_path_length_m when it was computed and found no
/// longer than the input's, else -1.
SmoothingResult smooth_verified(const CollisionModel& model, std::span<const Joints> path,
                                const SmoothingSettings& settings, double input_flange_m, double& verified_flange_m);

}  // namespace apfstar::passes
