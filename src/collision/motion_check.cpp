#include "apfstar/collision/motion_check.hpp"

#include <algorithm>
#include <cmath>

#include "apfstar/geometry/distance.hpp"

namespace apfstar {

SegmentCheck check_segment(const CollisionModel& model, const Joints& a, const Joints& b,
                           const MotionCheckSettings& settings) {
  const auto& caps = model.capsules();
  const auto& pairs = model.self_pairs();
  const Joints delta = b - a;
  const Joints abs_delta = delta.cwiseAbs();

  // Rates (metres per unit t) of each capsule against static obstacles, and of each pair.
  std::array<double, kMaxCapsules> capsule_rate{};
  for (std::size_t i = 0; i < caps.size(); ++i) {
    double r = 0;
    for (int j = 0; j < kDof; ++j) r += caps[i].motion_bound_m[j] * abs_delta[j];
    capsule_rate[i] = r;
  }
  std::array<double, 64> pair_rate{};
  const std::size_t n_pairs = std::min<std::size_t>(pairs.size(), pair_rate.size());
  for (std::size_t k = 0; k < n_pairs; ++k) {
    const ModelCapsule& p = caps[pairs[k][0]];
    const ModelCapsule& q = caps[pairs[k][1]];
    const int rigid = std::min(p.moving ? p.link.frame : 0, q.moving ? q.link.frame : 0);
    double r = 0;
    for (int j = rigid; j < kDof; ++j) r += (p.motion_bound_m[j] + q.motion_bound_m[j]) * abs_delta[j];
    pair_rate[k] = r;
  }

  const double floor_m = settings.margin_m + settings.contact_tolerance_m;
  SegmentCheck out;
  LinkGeometry g;
  double t = 0.0;
  while (true) {
    const Joints q = t >= 1.0 ? b : Joints(a + t * delta);
    model.geometry(q, g);
    ++out.evaluations;
    double dt = std::numeric_limits<double>::infinity();
    double here = std::numeric_limits<double>::infinity();
    bool contact = false;
    // Metres per unit t at which the pair's distance can shrink.
    const auto rate = [&](const PairIndex& p) {
      if (p.kind == ClosestPair::Kind::kObstacle) return capsule_rate[p.capsule];
      const auto k = static_cast<std::size_t>(p.self_pair);
      return k < n_pairs ? pair_rate[k] : capsule_rate[p.capsule] + capsule_rate[p.other];
    };
    // A pair matters while it can lower `here`, shorten the step or touch: a limit that falls
    // as the visits go (PairLimit::kTightening).
    const auto limit = [&](const PairIndex& p) {
      const double r = rate(p);
      return std::max({here, floor_m, r > 0 ? settings.margin_m + dt * r : here});
    };
    model.for_each_pair<PairLimit::kTightening>(g, limit, [&](const PairIndex& p, double d) {
      here = std::min(here, d);
      if (d <= floor_m) contact = true;
      const double r = rate(p);
      if (r > 0) dt = std::min(dt, (d - settings.margin_m) / r);
    });
    out.min_clearance_m = std::min(out.min_clearance_m, here);
    if (contact) {
      out.collision_free = false;
      out.stop_t = std::min(t, 1.0);
      out.stop_pair = model.closest(g);
      return out;
    }
    if (t >= 1.0) break;
    if (out.evaluations >= settings.max_evaluations) {
      out.collision_free = false;
      out.budget_exhausted = true;
      out.stop_t = t;
      out.stop_pair = model.closest(g);
      return out;
    }
    t += dt;  // dt > 0 here: every distance exceeds margin + tolerance
  }
  out.collision_free = true;
  out.stop_t = 1.0;
  return out;
}

PathCheck check_path(const CollisionModel& model, std::span<const Joints> path, const MotionCheckSettings& settings) {
  PathCheck out;
  if (path.empty()) return out;
  if (path.size() == 1) {
    const SegmentCheck s = check_segment(model, path[0], path[0], settings);
    out.collision_free = s.collision_free;
    out.min_clearance_m = s.min_clearance_m;
    if (!s.collision_free) {
      out.first_colliding_segment = 0;
      out.first_failure = s;
    }
    return out;
  }
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const SegmentCheck s = check_segment(model, path[k], path[k + 1], settings);
    out.min_clearance_m = std::min(out.min_clearance_m, s.min_clearance_m);
    if (!s.collision_free) {
      out.collision_free = false;
      out.first_colliding_segment = static_cast<int>(k);
      out.first_failure = s;
      return out;
    }
  }
  out.collision_free = true;
  return out;
}

}  // namespace apfstar
