#include "apfstar/planning/result.hpp"

namespace apfstar {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kReached:
      return "reached";
    case PlanStatus::kLocalMinimum:
      return "local_minimum";
    case PlanStatus::kIterationBudget:
      return "iteration_budget";
    case PlanStatus::kTimeBudget:
      return "time_budget";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kBlocked:
      return "blocked";
  }
  return "unknown";
}

}  // namespace apfstar
