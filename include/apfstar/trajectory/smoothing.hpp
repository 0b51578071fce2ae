// The smoothing pass over certified joint paths: each corner replaced by a certified sampled arc
// (docs/trajectories.md). It keeps the contract stated at the top of shortcut.hpp.
#pragma once

#include <span>
#include <vector>

#include "apfstar/collision/motion_check.hpp"

namespace apfstar {

struct SmoothingSettings {
  /// delta: how far the smoothed path may pass from each corner (joint space, rad; see
  /// blended_path.hpp). 0 turns smoothing off.
  double deviation_rad = deg_to_rad(5.0);
  /// Each arc is sampled into chords turning by at most this angle.
  double chord_angle_rad = deg_to_rad(3.0);
  /// Where a corner's chords are not certified or not shorter, delta is halved up to this many
  /// times; then the corner is kept as it was.
  int max_halvings = 4;
  MotionCheckSettings motion;
};

struct SmoothingResult {
  std::vector<Joints> path;
  int smoothed_corners = 0;  ///< corners replaced by a sampled arc
  int kept_corners = 0;      ///< corners left as they were (certification or length failed)
  int segment_checks = 0;
};

/// The smoothing pass: every corner is replaced by the sampled circular blend of BlendedPath
/// (chords, not the arc, form the new path: each chord and each remaining straight piece is
/// certified by check_segment). A corner is smoothed when its chords are certified and shorter
/// (joint length; flange length sampled at 4 deg); corners whose blend fails are kept (after the
/// halvings). The result is verified with flange_path_length_m: while it is longer than the input
/// (coarse decisions, or the legs' changed sampling), the corner with the smallest saving is kept
/// too.
[[nodiscard]] SmoothingResult smooth_path(const CollisionModel& model, std::span<const Joints> path,
                                          const SmoothingSettings& settings = {});

}  // namespace apfstar
