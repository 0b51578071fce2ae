#include "apfstar/trajectory/shortening.hpp"

#include <algorithm>

#include "path_passes.hpp"

namespace apfstar {

double clearance_to_keep_m(double input_clearance_m, const ShorteningSettings& settings, double clearance_margin_m,
                           const MotionCheckSettings& checks) {
  double keep = std::min(settings.shortcut_clearance_m, input_clearance_m);
  keep = std::max(keep, clearance_margin_m);
  return keep > 2.0 * checks.contact_tolerance_m ? keep : 0.0;
}

ShortenedPath shorten_path(const CollisionModel& model, std::span<const Joints> path, const PathMetrics& measured,
                           const ShorteningSettings& settings, std::uint64_t seed, double clearance_margin_m) {
  ShortenedPath out;
  out.clearance_kept_m = clearance_to_keep_m(measured.min_clearance_m, settings, clearance_margin_m);
  ShortcutSettings sc;
  sc.random_attempts = static_cast<int>(std::clamp<std::int64_t>(settings.shortcut_attempts, 0, 1 << 30));
  sc.seed = seed;
  sc.motion.margin_m = out.clearance_kept_m;
  SmoothingSettings sm;
  sm.deviation_rad = deg_to_rad(settings.smoothing_deviation_deg);
  sm.motion = sc.motion;
  const bool smoothing = settings.smoothing_deviation_deg > 0.0 && sm.deviation_rad > 0.0;
  // measure_path certified the input with check_path (margin 0), the check the passes require.
  if (measured.collision_free && path.size() >= 3) {
    // Coarse decisions throughout, one verification of the result against the input's length.
    bool lazy_failed = false;
    out.shortcut = passes::shortcut_phases(model, path, sc, passes::kCoarseStepRad, true, lazy_failed);
    if (lazy_failed) {
      const int checks = out.shortcut.segment_checks;
      out.shortcut = passes::shortcut_phases(model, path, sc, passes::kCoarseStepRad, false, lazy_failed);
      out.shortcut.segment_checks += checks;
      out.shortcut.reruns = 1;
    }
    out.path = out.shortcut.path;
    double verified = -1.0;
    if (smoothing) {
      out.smoothing = passes::smooth_verified(model, out.path, sm, measured.path_length_m, verified);
      out.path = out.smoothing.path;
    }
    const bool changed =
        out.shortcut.random_accepted + out.shortcut.greedy_accepted + out.smoothing.smoothed_corners > 0;
    if (!changed || verified >= 0.0 || flange_path_length_m(model.kinematics(), out.path) <= measured.path_length_m) {
      return out;
    }
  }
  // Each pass verified on its own (or an input to check).
  double flange_m = -1.0;
  const int reruns = out.shortcut.reruns + (measured.collision_free && path.size() >= 3 ? 1 : 0);
  out.shortcut = passes::shortcut_verified(model, path, sc, measured.path_length_m, false, flange_m);
  out.shortcut.reruns += reruns;
  out.path = out.shortcut.path;
  out.smoothing = {};
  if (smoothing) {
    double verified = -1.0;
    out.smoothing =
        passes::smooth_verified(model, out.path, sm, flange_m >= 0.0 ? flange_m : measured.path_length_m, verified);
    out.path = out.smoothing.path;
  }
  return out;
}

ShortenedPath shorten_path(const CollisionModel& model, std::span<const Joints> path, const PathMetrics& measured,
                           const PlannerSettings& settings) {
  return shorten_path(model, path, measured, settings.shortening, settings.seed, settings.clearance_margin_m);
}

}  // namespace apfstar
