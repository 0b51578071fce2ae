#include "apfstar/trajectory/shortcut.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "apfstar/planning/path_metrics.hpp"
#include "apfstar/trajectory/blended_path.hpp"
#include "path_passes.hpp"

namespace apfstar {
namespace passes {

ShortcutResult shortcut_phases(const CollisionModel& model, std::span<const Joints> path,
                               const ShortcutSettings& settings, double step_rad, bool lazy, bool& lazy_failed) {
  lazy_failed = false;
  ShortcutResult out;
  out.path.assign(path.begin(), path.end());
  const ForwardKinematics& fk = model.kinematics();
  MeasuredPath p;
  p.q = out.path;
  p.measure(fk, step_rad);
  std::vector<double> mj, mf;

  std::mt19937_64 rng(settings.seed);
  for (int attempt = 0; attempt < settings.random_attempts && p.q.size() >= 3; ++attempt) {
    const double total = p.joint_sum.back();
    double sa = unit(rng) * total, sb = unit(rng) * total;
    if (sa > sb) std::swap(sa, sb);
    // i: the last waypoint at or before sa; j: the first at or after sb.
    auto below = [&](double s) {
      const auto it = std::upper_bound(p.joint_sum.begin(), p.joint_sum.end(), s);
      return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - p.joint_sum.begin()) - 1));
    };
    std::size_t i = std::min(below(sa), p.q.size() - 2);
    std::size_t j = std::min(below(sb), p.q.size() - 2) + 1;
    // Snap to waypoints within kSnapRad.
    bool a_inside = true, b_inside = true;
    if (sa - p.joint_sum[i] < kSnapRad)
      a_inside = false;
    else if (p.joint_sum[i + 1] - sa < kSnapRad) {
      ++i;
      a_inside = false;
    }
    if (p.joint_sum[j] - sb < kSnapRad)
      b_inside = false;
    else if (sb - p.joint_sum[j - 1] < kSnapRad) {
      --j;
      b_inside = false;
    }
    if (j < i + 2) continue;  // no waypoint strictly between: nothing to cut
    std::vector<Joints> pts{p.q[i]};
    if (a_inside) {
      const double t = (sa - p.joint_sum[i]) / p.joint[i];
      pts.push_back(p.q[i] + t * (p.q[i + 1] - p.q[i]));
    }
    if (b_inside) {
      const double t = (sb - p.joint_sum[j - 1]) / p.joint[j - 1];
      pts.push_back(p.q[j - 1] + t * (p.q[j] - p.q[j - 1]));
    }
    pts.push_back(p.q[j]);
    const double old_joint = p.joint_sum[j] - p.joint_sum[i], old_flange = p.flange_sum[j] - p.flange_sum[i];
    if (!try_chain(model, pts, old_joint, old_flange, settings.motion, step_rad, !lazy, mj, mf, out.segment_checks)) {
      continue;
    }
    p.splice(i, j, std::vector<Joints>(pts.begin() + 1, pts.end() - 1), mj, mf, lazy);
    ++out.random_accepted;
  }

  if (settings.greedy) {
    MeasuredPath g;
    g.q = {p.q[0]};
    std::size_t i = 0;
    const std::size_t n = p.q.size();
    while (i + 1 < n) {
      std::size_t next = i + 1;
      for (std::size_t j = n - 1; j >= i + 2; --j) {
        const std::vector<Joints> pts{p.q[i], p.q[j]};
        if (try_chain(model, pts, p.joint_sum[j] - p.joint_sum[i], p.flange_sum[j] - p.flange_sum[i], settings.motion,
                      step_rad, true, mj, mf, out.segment_checks)) {
          next = j;
          ++out.greedy_accepted;
          break;
        }
      }
      g.q.push_back(p.q[next]);
      g.pending.push_back(next == i + 1 ? p.pending[i] : 0);
      i = next;
    }
    p.q = std::move(g.q);
    p.pending = std::move(g.pending);
  }
  // The lazily accepted segments that remain.
  for (std::size_t k = 0; k + 1 < p.q.size(); ++k) {
    if (!p.pending[k]) continue;
    ++out.segment_checks;
    if (!check_segment(model, p.q[k], p.q[k + 1], settings.motion).collision_free) {
      lazy_failed = true;
      break;
    }
  }
  out.path = std::move(p.q);
  return out;
}

ShortcutResult shortcut_verified(const CollisionModel& model, std::span<const Joints> path,
                                 const ShortcutSettings& settings, double input_flange_m, bool input_certified,
                                 double& output_flange_m) {
  ShortcutResult out;
  out.path.assign(path.begin(), path.end());
  const ForwardKinematics& fk = model.kinematics();
  auto input_flange = [&] { return input_flange_m >= 0.0 ? input_flange_m : flange_path_length_m(fk, path); };
  output_flange_m = -1.0;
  if (path.size() < 3) return out;
  // The input must be certified (margin 0), so that every segment of the output is.
  MotionCheckSettings input_checks = settings.motion;
  input_checks.margin_m = 0.0;
  for (std::size_t k = 0; k + 1 < path.size() && !input_certified; ++k) {
    ++out.segment_checks;
    if (!check_segment(model, path[k], path[k + 1], input_checks).collision_free) return out;
  }
  // Decide on coarse flange lengths, verify with the metric; in the rare case that the coarse
  // decisions added up to a longer path, decide on the metric itself, and failing that (rounding)
  // keep the input.
  for (const double step : {kCoarseStepRad, 0.0}) {
    bool lazy_failed = false;
    ShortcutResult r = shortcut_phases(model, path, settings, step, true, lazy_failed);
    if (lazy_failed) {
      const int checks = r.segment_checks;
      r = shortcut_phases(model, path, settings, step, false, lazy_failed);
      r.segment_checks += checks;
      ++out.reruns;
    }
    r.reruns += out.reruns;
    r.segment_checks += out.segment_checks;
    if (r.random_accepted == 0 && r.greedy_accepted == 0) return r;  // the input, unchanged
    const double f = flange_path_length_m(fk, r.path);
    if (f <= input_flange()) {
      output_flange_m = f;
      return r;
    }
    out.segment_checks = r.segment_checks;
    out.reruns = r.reruns + 1;
  }
  return out;
}

}  // namespace passes

ShortcutResult shortcut_path(const CollisionModel& model, std::span<const Joints> path,
                             const ShortcutSettings& settings) {
  double ignored = 0.0;
  return passes::shortcut_verified(model, path, settings, -1.0, false, ignored);
}

}  // namespace apfstar
