// The shortening stage of the pipeline (pipeline/pipeline.hpp): the shortcut pass then the
// smoothing pass on a planner's certified path, with the clearance rule that both keep.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/planning/path_metrics.hpp"
#include "apfstar/planning/settings.hpp"
#include "apfstar/trajectory/shortcut.hpp"
#include "apfstar/trajectory/smoothing.hpp"

namespace apfstar {

struct ShortenedPath {
  std::vector<Joints> path;  ///< the final path (the input when nothing could be done)
  /// The clearance new segments kept: min(shortcut_clearance_m, the input's smallest certified
  /// clearance), at least clearance_margin_m; 0 when that is below twice the contact tolerance.
  double clearance_kept_m = 0.0;
  ShortcutResult shortcut;
  SmoothingResult smoothing;
};

/// shortcut_path (shortcut_attempts, `seed`) then smooth_path (smoothing_deviation_deg; 0 skips
/// it), both keeping ShortenedPath::clearance_kept_m. `measured`: measure_path of `path` in
/// `model` (its min_clearance_m, infinite without obstacles, and its path_length_m are used).
[[nodiscard]] ShortenedPath shorten_path(const CollisionModel& model, std::span<const Joints> path,
                                         const PathMetrics& measured, const ShorteningSettings& settings,
                                         std::uint64_t seed, double clearance_margin_m);
/// As above with a planner's settings (their shortening part, seed and clearance margin).
[[nodiscard]] ShortenedPath shorten_path(const CollisionModel& model, std::span<const Joints> path,
                                         const PathMetrics& measured, const PlannerSettings& settings);

/// The clearance rule of ShortenedPath::clearance_kept_m.
[[nodiscard]] double clearance_to_keep_m(double input_clearance_m, const ShorteningSettings& settings,
                                         double clearance_margin_m, const MotionCheckSettings& checks = {});

}  // namespace apfstar
