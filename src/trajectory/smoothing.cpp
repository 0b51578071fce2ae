#include "apfstar/trajectory/smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "apfstar/planning/path_metrics.hpp"
#include "apfstar/trajectory/blended_path.hpp"
#include "path_passes.hpp"

namespace apfstar {
namespace passes {

SmoothingResult smooth_verified(const CollisionModel& model, std::span<const Joints> path,
                                const SmoothingSettings& settings, double input_flange_m, double& verified_flange_m) {
  verified_flange_m = -1.0;
  SmoothingResult out;
  out.path.assign(path.begin(), path.end());
  const std::size_t n = path.size();
  if (n < 3 || !(settings.deviation_rad > 0.0)) return out;
  const ForwardKinematics& fk = model.kinematics();

  struct Corner {
    bool blended = false;
    std::vector<Joints> chain;  // A, arc points, B
    double saving_m = 0.0;
  };
  std::vector<Corner> corners(n);  // index = waypoint; ends unused
  std::vector<double> mj, mf;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    double delta = settings.deviation_rad;
    for (int h = 0; h <= settings.max_halvings; ++h, delta *= 0.5) {
      const PathPiece arc = corner_blend(path[i - 1], path[i], path[i + 1], delta);
      if (arc.kind != PathPiece::Kind::kArc) break;  // straight or a reversal: nothing to smooth
      const int m = std::max(1, static_cast<int>(std::ceil(arc.angle() / std::max(settings.chord_angle_rad, 1e-6))));
      std::vector<Joints> chain;
      for (int k = 0; k <= m; ++k) chain.push_back(arc.position(arc.length * k / m));
      const Joints& a = chain.front();
      const Joints& b = chain.back();
      const double old_joint = (path[i] - a).norm() + (b - path[i]).norm();
      const double old_flange =
          flange_length(fk, a, path[i], kCoarseStepRad) + flange_length(fk, path[i], b, kCoarseStepRad);
      if (try_chain(model, chain, old_joint, old_flange, settings.motion, kCoarseStepRad, true, mj, mf,
                    out.segment_checks)) {
        double nf = 0.0;
        for (double f : mf) nf += f;
        corners[i] = {true, std::move(chain), old_flange - nf};
        break;
      }
    }
  }

  const double input_joint = [&] {
    double s = 0.0;
    for (std::size_t k = 0; k + 1 < n; ++k) s += (path[k + 1] - path[k]).norm();
    return s;
  }();
  const double input_flange = input_flange_m >= 0.0 ? input_flange_m : flange_path_length_m(fk, path);
  for (;;) {
    // Assemble: each leg from the previous corner's exit (or waypoint) to the next corner's entry.
    std::vector<Joints> result{path[0]};
    std::vector<std::size_t> owner{0};     // for each point: the corner whose chain it ends, or 0
    std::vector<std::ptrdiff_t> input{0};  // for each point: its index in the input, or -1
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Corner& next = corners[i + 1];
      const bool last = i + 2 == n;
      const bool blend = !last && next.blended;
      const Joints to = blend ? next.chain.front() : path[i + 1];
      if ((to - result.back()).norm() >= 1e-12 || last) {
        result.push_back(to);
        owner.push_back(0);
        input.push_back(blend ? -1 : static_cast<std::ptrdiff_t>(i + 1));
      }
      if (blend) {
        for (std::size_t k = 1; k < next.chain.size(); ++k) {
          result.push_back(next.chain[k]);
          owner.push_back(i + 1);
          input.push_back(-1);
        }
      }
    }
    result.back() = path[n - 1];
    // Re-certify every new segment of the assembled path (segments of the input are certified);
    // a failure un-smooths the corner it belongs to.
    std::size_t failed_corner = 0;
    bool failed = false;
    MotionCheckSettings leg_checks = settings.motion;
    leg_checks.margin_m = 0.0;
    for (std::size_t k = 0; k + 1 < result.size() && !failed; ++k) {
      if (input[k] >= 0 && input[k + 1] == input[k] + 1) continue;  // a segment of the input
      if (owner[k + 1] != 0 && (owner[k] == owner[k + 1] || corners[owner[k + 1]].chain[0] == result[k])) {
        continue;  // a chord of a corner's chain, certified when the corner was decided
      }
      // A leg (ending at a corner's entry or a waypoint) is a piece of an input segment, so it
      // keeps that segment's clearance: certified with margin 0, as check_path does. A chord
      // starting at the previous corner's exit is new and keeps the margin.
      const bool leg = owner[k + 1] == 0;
      ++out.segment_checks;
      if (!check_segment(model, result[k], result[k + 1], leg ? leg_checks : settings.motion).collision_free) {
        failed = true;
        failed_corner = owner[k + 1] != 0 ? owner[k + 1] : owner[k];
        if (failed_corner == 0) {  // a leg ending at a corner's entry
          for (std::size_t c = 1; c + 1 < n && failed_corner == 0; ++c) {
            if (corners[c].blended && corners[c].chain.front() == result[k + 1]) failed_corner = c;
          }
        }
      }
    }
    if (failed) {
      if (failed_corner == 0) {  // cannot attribute it (should not happen): keep the input
        out.path.assign(path.begin(), path.end());
        out.smoothed_corners = 0;
        out.kept_corners = static_cast<int>(n - 2);
        return out;
      }
      corners[failed_corner].blended = false;
      continue;
    }
    double joint = 0.0;
    for (std::size_t k = 0; k + 1 < result.size(); ++k) joint += (result[k + 1] - result[k]).norm();
    const double flange = flange_path_length_m(fk, result);
    if (flange > input_flange || joint > input_joint) {
      // Splitting the legs changed the flange's sampling: give up the smallest saving.
      std::size_t worst = 0;
      for (std::size_t c = 1; c + 1 < n; ++c) {
        if (corners[c].blended && (worst == 0 || corners[c].saving_m < corners[worst].saving_m)) worst = c;
      }
      if (worst == 0) {
        out.path.assign(path.begin(), path.end());
        return out;
      }
      corners[worst].blended = false;
      continue;
    }
    out.path = std::move(result);
    verified_flange_m = flange;
    break;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) (corners[i].blended ? out.smoothed_corners : out.kept_corners)++;
  return out;
}

}  // namespace passes

SmoothingResult smooth_path(const CollisionModel& model, std::span<const Joints> path,
                            const SmoothingSettings& settings) {
  double ignored = 0.0;
  return passes::smooth_verified(model, path, settings, -1.0, ignored);
}

}  // namespace apfstar
