// Certified motion checks: a straight joint-space segment is proven collision-free or reported
// colliding, with no resolution parameter (conservative advancement).
//
// From every checked configuration q(t) = a + t (b - a), each pair's signed distance d can shrink
// by at most rate * dt over a step dt, where rate bounds the pair's relative motion per unit t:
// sum over joints of |b_j - a_j| times the capsule's largest possible distance from joint j's
// axis (ModelCapsule::motion_bound_m). Joints that move both capsules of a self-collision pair
// rigidly are left out. The step to the next check is min over pairs of (d - margin) / rate, so
// no obstacle, however thin, fits between two checks.
#pragma once

#include <span>
#include <vector>

#include "apfstar/collision/collision_model.hpp"

namespace apfstar {

struct MotionCheckSettings {
  /// Distances at or below this count as contact (certification needs a step of finite size).
  double contact_tolerance_m = 1e-5;
  /// Extra clearance to keep (0: touching is the only failure).
  double margin_m = 0.0;
  /// A segment needing more clearance evaluations than this is reported as not certified.
  int max_evaluations = 1'000'000;
};

struct SegmentCheck {
  bool collision_free = false;
  /// The smallest clearance seen at the checked configurations (the true minimum is at least
  /// margin + contact tolerance when collision_free).
  double min_clearance_m = std::numeric_limits<double>::infinity();
  /// Where the check stopped: the first configuration found within contact, t in [0, 1].
  double stop_t = 1.0;
  ClosestPair stop_pair;  ///< the pair in contact there (when not free)
  int evaluations = 0;
  bool budget_exhausted = false;
};

[[nodiscard]] SegmentCheck check_segment(const CollisionModel& model, const Joints& a, const Joints& b,
                                         const MotionCheckSettings& settings = {});

struct PathCheck {
  bool collision_free = false;
  double min_clearance_m = std::numeric_limits<double>::infinity();
  int first_colliding_segment = -1;  ///< segment k joins path[k] and path[k+1]
  SegmentCheck first_failure;
};

/// Every segment of a path; a one-point path is checked as a configuration.
[[nodiscard]] PathCheck check_path(const CollisionModel& model, std::span<const Joints> path,
                                   const MotionCheckSettings& settings = {});

}  // namespace apfstar
