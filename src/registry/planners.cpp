#include "apfstar/registry/planners.hpp"

#include "apfstar/baselines/ompl_planner.hpp"
#include "apfstar/planning/planner.hpp"

namespace apfstar {

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"apf-astar", "apf", "apf-joint", "astar"};
    for (const std::string& o : ompl_planner_names()) n.push_back(o);
    return n;
  }();
  return names;
}

PlanResult plan(const Problem& problem) {
  const std::string& name = problem.settings.name;
  if (name == "apf") return plan_apf(problem);
  if (name == "apf-joint") return plan_apf_joint(problem);
  if (name == "astar") return plan_astar(problem);
  if (name == "apf-astar") return plan_apf_astar(problem);
  if (is_ompl_planner(name)) return plan_ompl(problem);
  PlanResult r;
  r.planner = name;
  r.status = PlanStatus::kNoPath;
  r.path = {problem.start};
  r.message = "unknown planner '" + name + "'";
  return r;
}

}  // namespace apfstar
