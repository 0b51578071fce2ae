// The paper's hybrid (Fig. 5): the modified APF until a local minimum, then A* in joint space
// from the stuck configuration theta_int toward a virtual target theta_tar, then the modified APF
// again; repeated within the budget.
//
// The paper gives no rule for theta_tar. Ours (docs/planners.md, "Virtual targets", says why):
// candidates around the stuck configuration theta_s
//   - single-joint offsets theta_s +- Delta e_j, every joint, both signs,
//   - the arm raised or lowered: joints 2 and 3 together (all four sign pairs),
//   - those four combined with a swing of joint 1 (both signs),
// for Delta in {D/4, D/2, D} (D = virtual_target_max_deg, 180 deg), plus virtual_target_random
// seeded random directions (default none), clamped into the limits, kept when collision-free.
// They are tried in tiers:
//   1. sees the goal (certified straight segment to it) and is reached from theta_s by a
//      certified straight segment; shortest joint detour |theta_s - q| + |q - theta_goal| first;
//   2. reached straight from theta_s and lower in potential than the minimum; lowest first;
//   3. sees the goal, A* must find the way; shortest detour first;
//   4. the rest, lowest potential first.
// Segment checks are lazy and cached. Candidates within tabu_radius_deg of another known
// minimum or of a target an earlier search could not reach are skipped. When the APF falls back
// into a known minimum (within tabu_radius_deg of one), that minimum's next candidate is tried.
// When a minimum has no candidate left, A* toward the goal itself with the whole remaining
// budget is the last resort.
#pragma once

#include <random>
#include <vector>

#include "apfstar/planning/astar.hpp"
#include "apfstar/planning/budget.hpp"
#include "apfstar/planning/potential.hpp"
#include "apfstar/planning/problem.hpp"

namespace apfstar {

struct VirtualTarget {
  Joints q = Joints::Zero();
  double clearance_m = 0.0;
  double detour_rad = 0.0;  ///< |theta_s - q| + |q - theta_goal| (Euclidean, joint space)
  double potential = 0.0;   ///< U(q) of the modified field
  enum class Sight { kUnknown, kClear, kBlocked };
  Sight goal_sight = Sight::kUnknown;  ///< is the straight segment q -> goal certified free?
  Sight direct = Sight::kUnknown;      ///< ... and the segment from the minimum to q?
  bool tried = false;
};

/// The candidates of the rule above around `stuck` (deterministic; untried, sight unknown).
[[nodiscard]] std::vector<VirtualTarget> virtual_target_candidates(const Problem& problem,
                                                                   const JointPotential& potential, const Joints& stuck,
                                                                   std::mt19937_64& rng);

/// A local minimum met during planning, with its candidates.
struct KnownMinimum {
  Joints q = Joints::Zero();
  double potential = 0.0;  ///< U(q)
  std::vector<VirtualTarget> candidates;
};

/// What the hybrid remembers between escapes: the minima met, and the virtual targets that A*
/// could not reach (skipped afterwards from any minimum: a region that one search could not
/// enter is rarely entered by the next).
struct EscapeMemory {
  std::vector<KnownMinimum> minima;
  std::vector<Joints> failed_targets;

  /// Index of the nearest known minimum within radius_rad (Euclidean, joint space) of q, other
  /// than `except`, or -1.
  [[nodiscard]] int find_minimum(const Joints& q, double radius_rad, int except = -1) const;
  [[nodiscard]] bool near_failed_target(const Joints& q, double radius_rad) const;
};

/// The next untried candidate of memory.minima[minimum] by the tiers above (marking it tried),
/// or -1. Checks the goal sights lazily; with a budget, skips the checks once its time is spent.
[[nodiscard]] int next_virtual_target(const Problem& problem, EscapeMemory& memory, int minimum,
                                      PlanBudget* budget = nullptr);

}  // namespace apfstar
