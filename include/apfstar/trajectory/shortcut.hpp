// The shortcut pass over certified joint paths (docs/trajectories.md states every rule); the
// smoothing pass is smoothing.hpp, and the stage that runs both on a planner's path shortening.hpp.
//
// Both passes (this one and smoothing.hpp's) take a path whose every straight joint segment is
// certified collision-free (check_segment) and return one that is again certified segment by segment (every segment of
// the output was itself passed to check_segment with the given settings, so check_path on the
// output agrees), starts and ends at the same configurations (bit for bit), and is never longer
// than its input in joint space (sum of Euclidean steps) nor in end-effector length as measured
// by flange_path_length_m (both up to floating-point summation order, < 1e-12).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "apfstar/collision/motion_check.hpp"

namespace apfstar {

struct ShortcutSettings {
  /// Random shortcuts tried first: two points drawn uniformly by joint arc length along the path
  /// (inside segments, not only at waypoints), joined by a straight segment.
  int random_attempts = 100;
  /// Seed of the random shortcuts' generator (a 64-bit Mersenne twister with our own mapping to
  /// [0, 1), so a seed gives the same path on every platform).
  std::uint64_t seed = 1;
  /// Then greedy: from each waypoint, the farthest later waypoint that can be joined directly.
  bool greedy = true;
  /// The checks that certify every new segment (margin_m: the clearance new segments keep; use 0
  /// or more than twice the contact tolerance, so that a margin-0 check agrees). The input is
  /// checked with margin 0: a path that is not certified is returned as given.
  MotionCheckSettings motion;
};

struct ShortcutResult {
  std::vector<Joints> path;
  int random_accepted = 0;  ///< random shortcuts that were certified and shorter
  int greedy_accepted = 0;  ///< greedy jumps over at least one waypoint
  int segment_checks = 0;   ///< check_segment calls made
  int reruns = 0;           ///< times the pass was redone (see shortcut_path)
};

/// The shortcut pass. A replacement is accepted when neither length grows (the joint length
/// exactly; the flange length sampled at 4 deg per joint, 16 times cheaper than the metric, after
/// cheap lower bounds from a few of its chords), the clearance at up to 15 points along each new
/// segment exceeds the margin, and every new segment is certified by check_segment. Random
/// shortcuts are certified lazily: most are cut away again by later ones or by the greedy pass,
/// so only the segments of the result that came from them are certified, at the end; if one
/// fails, the pass is redone certifying each shortcut when it is made. The result is verified
/// with flange_path_length_m itself; if the coarse decisions added up to a longer path, the pass
/// is redone deciding on the metric, and failing that the input is kept. Each redo counts in
/// `reruns`. Paths of fewer than three waypoints are returned as given. Deterministic for a seed.
[[nodiscard]] ShortcutResult shortcut_path(const CollisionModel& model, std::span<const Joints> path,
                                           const ShortcutSettings& settings = {});

}  // namespace apfstar
