// What every planner returns: a named status, the path and its measurements. The CLI report,
// the benchmarks and the viewer all read this one struct.
#pragma once

#include <string>
#include <vector>

#include "apfstar/core/types.hpp"

namespace apfstar {

enum class PlanStatus {
  kReached,          ///< the path ends at the goal and every segment is certified free
  kLocalMinimum,     ///< a potential-field planner stopped in a local minimum (no escape)
  kIterationBudget,  ///< max_iterations spent
  kTimeBudget,       ///< time_limit_s spent
  kNoPath,           ///< a search exhausted its space without reaching the goal
  kBlocked,          ///< the next step would collide and the planner has no way around
};

[[nodiscard]] const char* to_string(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::string planner;
  /// Joint waypoints, start first; every straight segment between neighbours is certified
  /// collision-free (also for failures: it is the partial path reached).
  std::vector<Joints> path;
  std::int64_t iterations = 0;   ///< APF steps plus A* expansions
  int local_minima = 0;          ///< detected (and, for apf-astar, escaped) local minima
  int astar_escapes = 0;         ///< apf-astar: A* searches that reached their virtual target
  double planning_time_s = 0.0;  ///< planning alone
  std::string message;           ///< one sentence: what happened, where and why it stopped

  [[nodiscard]] bool success() const { return status == PlanStatus::kReached; }
};

}  // namespace apfstar
