// `apf-astar`: the modified APF with A* escapes toward virtual targets (Fig. 5).
#include "apfstar/planning/apf_astar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "apfstar/kinematics/workspace.hpp"
#include "apfstar/planning/apf.hpp"
#include "apfstar/planning/connect_search.hpp"
#include "apfstar/planning/planner.hpp"
#include "planner_common.hpp"

namespace apfstar {
namespace {

/// Uniform in [-1, 1) from the generator, portably (std distributions differ between libraries).
double signed_unit(std::mt19937_64& rng) { return 2.0 * unit_uniform(rng()) - 1.0; }

}  // namespace

std::vector<VirtualTarget> virtual_target_candidates(const Problem& problem, const JointPotential& potential,
                                                     const Joints& stuck, std::mt19937_64& rng) {
  const CollisionModel& model = *problem.model;
  const Robot& robot = model.robot();
  const PlannerSettings& s = problem.settings;
  const double d_max = deg_to_rad(s.escape.virtual_target_max_deg);
  const double floor_m = s.clearance_margin_m + MotionCheckSettings{}.contact_tolerance_m;

  std::vector<Joints> raw;
  for (const double delta : {0.25 * d_max, 0.5 * d_max, d_max}) {
    for (int j = 0; j < kDof; ++j) {
      for (const double sign : {1.0, -1.0}) {
        Joints q = stuck;
        q[j] += sign * delta;
        raw.push_back(q);
      }
    }
    for (const double s2 : {1.0, -1.0}) {
      for (const double s3 : {1.0, -1.0}) {
        Joints arm = stuck;
        arm[1] += s2 * delta;
        arm[2] += s3 * delta;
        raw.push_back(arm);
        for (const double s1 : {1.0, -1.0}) {
          Joints swing = arm;
          swing[0] += s1 * delta;
          raw.push_back(swing);
        }
      }
    }
  }
  for (std::int64_t k = 0; k < s.escape.virtual_target_random; ++k) {
    Joints d;
    for (int j = 0; j < kDof; ++j) d[j] = signed_unit(rng);
    const double n = d.norm();
    if (!(n > 0.0)) continue;
    raw.push_back(stuck + (k % 2 == 0 ? 0.5 * d_max : d_max) / n * d);
  }

  std::vector<VirtualTarget> out;
  out.reserve(raw.size());
  for (Joints q : raw) {
    for (int j = 0; j < kDof; ++j) q[j] = std::clamp(q[j], robot.joints[j].min_rad, robot.joints[j].max_rad);
    if ((q - stuck).norm() < 0.125 * d_max) continue;  // clamped back onto the stuck point
    bool duplicate = false;
    for (const VirtualTarget& v : out) duplicate = duplicate || (v.q - q).cwiseAbs().maxCoeff() < 1e-9;
    if (duplicate) continue;
    const double clearance = model.clearance_m(q);
    if (!(clearance > floor_m)) continue;
    VirtualTarget v;
    v.q = q;
    v.clearance_m = clearance;
    v.detour_rad = (q - stuck).norm() + (problem.goal - q).norm();
    v.potential = potential.value(q);
    out.push_back(v);
  }
  return out;
}

int EscapeMemory::find_minimum(const Joints& q, double radius_rad, int except) const {
  int best = -1;
  double best_d = radius_rad;
  for (std::size_t i = 0; i < minima.size(); ++i) {
    if (static_cast<int>(i) == except) continue;
    const double d = (minima[i].q - q).norm();
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

bool EscapeMemory::near_failed_target(const Joints& q, double radius_rad) const {
  for (const Joints& t : failed_targets) {
    if ((t - q).norm() <= radius_rad) return true;
  }
  return false;
}

int next_virtual_target(const Problem& problem, EscapeMemory& memory, int minimum, PlanBudget* budget) {
  const PlannerSettings& s = problem.settings;
  KnownMinimum& km = memory.minima[minimum];
  auto& c = km.candidates;
  const MotionCheckSettings motion = motion_settings(s);
  const double tabu = deg_to_rad(s.escape.tabu_radius_deg);
  const CollisionModel& model = *problem.model;
  using Sight = VirtualTarget::Sight;
  // The segment checks below are no iterations: once the time is spent they are skipped (the
  // search toward whichever target is chosen then ends at once, out of time).
  auto sight = [&](VirtualTarget& v) {
    if (v.goal_sight == Sight::kUnknown) {
      if (budget && budget->out_of_time()) return false;
      v.goal_sight = check_segment(model, v.q, problem.goal, motion).collision_free ? Sight::kClear : Sight::kBlocked;
    }
    return v.goal_sight == Sight::kClear;
  };
  auto direct = [&](VirtualTarget& v) {
    if (v.direct == Sight::kUnknown) {
      if (budget && budget->out_of_time()) return false;
      v.direct = check_segment(model, km.q, v.q, motion).collision_free ? Sight::kClear : Sight::kBlocked;
    }
    return v.direct == Sight::kClear;
  };
  auto take = [&](int i) {
    c[i].tried = true;
    return i;
  };
  std::vector<int> order(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) order[i] = static_cast<int>(i);

  auto usable = [&](VirtualTarget& v) {
    if (v.tried) return false;
    if (memory.near_failed_target(v.q, tabu) || memory.find_minimum(v.q, tabu, minimum) >= 0) {
      v.tried = true;  // a region already known to trap the descent or to defeat the search
      return false;
    }
    return true;
  };
  auto by_detour = [&](int a, int b) { return c[a].detour_rad < c[b].detour_rad; };
  auto by_potential = [&](int a, int b) { return c[a].potential < c[b].potential; };

  // Tier 1: sees the goal and is reached by a straight segment; shortest detour first.
  std::stable_sort(order.begin(), order.end(), by_detour);
  for (const int i : order) {
    if (usable(c[i]) && sight(c[i]) && direct(c[i])) return take(i);
  }
  // Tier 2: reached by a straight segment and lower than the minimum: the descent from there
  // ends in a lower minimum (progress); lowest potential first.
  std::stable_sort(order.begin(), order.end(), by_potential);
  for (const int i : order) {
    if (usable(c[i]) && c[i].potential < km.potential && direct(c[i])) return take(i);
  }
  // Tier 3: sees the goal, A* must find the way there; shortest detour first.
  std::stable_sort(order.begin(), order.end(), by_detour);
  for (const int i : order) {
    if (usable(c[i]) && sight(c[i])) return take(i);
  }
  // Tier 4: the rest, lowest potential first.
  std::stable_sort(order.begin(), order.end(), by_potential);
  for (const int i : order) {
    if (usable(c[i])) return take(i);
  }
  return -1;
}

PlanResult plan_apf_astar(const Problem& problem) {
  const PlannerSettings& s = problem.settings;
  PlanBudget budget(s.budget.max_iterations, s.budget.time_limit_s);
  if (auto bad = detail::check_endpoints(problem, "apf-astar", true)) return *bad;
  const ModifiedApf apf(problem);
  JointAStar astar(*problem.model);
  const AStarSettings escape = astar_settings(s);
  const double tabu = deg_to_rad(s.escape.tabu_radius_deg);

  PlanResult r;
  r.planner = "apf-astar";
  r.path.push_back(problem.start);
  EscapeMemory memory;
  std::mt19937_64 rng(s.seed);
  int targets_tried = 0;
  bool last_resort_used = false;
  std::string last_failure = "no candidate left";  // how the last escape attempt ended
  std::int64_t failed_escapes = 0;
  const std::int64_t fallback_after = s.escape.fallback_after_failed_escapes;

  auto done = [&](PlanStatus status, std::string message) {
    r.status = status;
    r.message = std::move(message);
    detail::finish(r, budget);
    return r;
  };
  auto where = [&] {
    return detail::where_text(budget.iterations(), detail::target_distance_m(problem, r.path.back()));
  };
  auto escape_summary = [&] {
    return "the A* escape toward " + std::to_string(targets_tried) + " virtual target" +
           (targets_tried == 1 ? "" : "s");
  };

  for (;;) {
    const DescentStop stop = apf.descend(r.path, budget);
    if (stop.kind == DescentStop::Kind::kGoal) {
      std::string m =
          std::string(s.descent.straight_line_finish ? "reached the goal configuration" : "reached the target") +
          " after " + std::to_string(budget.iterations()) + " iterations";
      if (r.local_minima > 0) {
        m += ", escaping " + std::to_string(r.local_minima) + " local minim" + (r.local_minima == 1 ? "um" : "a") +
             " by A* toward " + std::to_string(targets_tried) + " virtual target" + (targets_tried == 1 ? "" : "s");
      }
      return done(PlanStatus::kReached, m);
    }
    if (stop.kind == DescentStop::Kind::kBudget) {
      return done(detail::budget_status(budget),
                  std::string(budget.time_spent() ? "ran out of time " : "ran out of iterations ") + where() +
                      (targets_tried > 0 ? " (" + escape_summary() + " so far)" : ""));
    }
    // A local minimum, or a blocked step: escape.
    ++r.local_minima;
    const Joints stuck = r.path.back();
    const std::string stuck_text = stop.kind == DescentStop::Kind::kBlocked
                                       ? "blocked (" + problem.model->describe(stop.blocking) + ") "
                                       : "stopped in a local minimum ";
    int m = memory.find_minimum(stuck, tabu);
    if (m < 0) {
      memory.minima.push_back(
          {stuck, apf.potential().value(stuck), virtual_target_candidates(problem, apf.potential(), stuck, rng)});
      m = static_cast<int>(memory.minima.size()) - 1;
    }
    bool escaped = false;
    while (!escaped) {
      const int c = fallback_after > 0 && failed_escapes >= fallback_after
                        ? -1
                        : next_virtual_target(problem, memory, m, &budget);
      if (c < 0 && fallback_after > 0) {
        // The complete fallback, with all that is left (planning/connect_search.hpp).
        ConnectSearchSettings cs;
        cs.motion = motion_settings(s);
        const std::string failed = std::to_string(failed_escapes) + " failed escape" + (failed_escapes == 1 ? "" : "s");
        // Rooted at the start, not at the minimum: a minimum is often deep in a pocket that the
        // start's side of the scene avoids; the hybrid's path so far is replaced.
        std::vector<Joints> fallback = {problem.start};
        if (connect_search(*problem.model, problem.start, problem.goal, cs, rng, budget, fallback)) {
          r.path = std::move(fallback);
          return done(PlanStatus::kReached,
                      "reached the goal configuration after " + std::to_string(budget.iterations()) +
                          " iterations by the bidirectional fallback from the start, after " + failed);
        }
        return done(detail::budget_status(budget), stuck_text + where() + "; " + escape_summary() + " and the " +
                                                       "bidirectional fallback after " + failed + " ran out of " +
                                                       (budget.time_spent() ? "time" : "iterations"));
      }
      AStarSettings a = escape;
      Joints target;
      if (c >= 0) {
        target = memory.minima[m].candidates[c].q;
      } else if (!last_resort_used) {
        last_resort_used = true;  // A* to the goal itself, with all that is left
        target = problem.goal;
        a.max_expansions = budget.remaining();
      } else {
        return done(PlanStatus::kLocalMinimum,
                    stuck_text + where() + "; " + escape_summary() + " found no way out (" + last_failure + ")");
      }
      ++targets_tried;
      const AStarOutcome o = astar.search(stuck, target, a, budget, r.path);
      switch (o.status) {
        case AStarOutcome::Status::kReached:
          escaped = true;
          ++r.astar_escapes;
          break;
        case AStarOutcome::Status::kBudget:
          return done(detail::budget_status(budget), stuck_text + where() + "; " + escape_summary() + " ran out of " +
                                                         (budget.time_spent() ? "time" : "iterations"));
        case AStarOutcome::Status::kExhausted:
          ++failed_escapes;
          last_failure = "the last target was unreachable on the lattice";
          memory.failed_targets.push_back(target);
          break;
        case AStarOutcome::Status::kExpansionLimit:
          ++failed_escapes;
          last_failure = "the last search ran out of expansions";
          memory.failed_targets.push_back(target);
          if (budget.exhausted()) {
            return done(detail::budget_status(budget), stuck_text + where() + "; " + escape_summary() + " ran out of " +
                                                           (budget.time_spent() ? "time" : "iterations"));
          }
          break;
      }
    }
    if (r.path.back() == problem.goal) {
      return done(PlanStatus::kReached, "reached the goal configuration after " + std::to_string(budget.iterations()) +
                                            " iterations by A* from a local minimum (last resort)");
    }
  }
}

}  // namespace apfstar
