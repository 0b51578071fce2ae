// The hybrid's complete fallback (issue 17, part 4): a seeded bidirectional RRT-Connect in joint
// space over the same certified motion check (check_segment), from a configuration where the
// escapes failed to the goal configuration. Probabilistically complete: on a solvable scene it
// finds a path with probability tending to 1 as the budget grows. One budget iteration per
// extension step (each a certified segment of at most step_rad).
#pragma once

#include <random>
#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/planning/budget.hpp"

namespace apfstar {

struct ConnectSearchSettings {
  double step_rad = 0.5;  ///< the longest extension step (joint space, Euclidean)
  MotionCheckSettings motion;
};

/// Searches from `from` to `goal` (both certified free). On success appends the path (without
/// `from`, ending exactly at `goal`) to `path` and returns true; false when the budget is spent.
bool connect_search(const CollisionModel& model, const Joints& from, const Joints& goal,
                    const ConnectSearchSettings& settings, std::mt19937_64& rng, PlanBudget& budget,
                    std::vector<Joints>& path);

}  // namespace apfstar
