#include "plan_run.hpp"

#include "apfstar/io/scenario_problem.hpp"

namespace apfstar::cli {

PlanRun plan_scenario(const Scenario& scenario, const std::string& name, const std::vector<SettingOverride>& overrides,
                      bool shorten) {
  PlanRun run;
  run.problem = resolve_problem(scenario);
  // The trajectory's sample count is capped (docs/errors.md, E-LIM-13): refused before planning.
  check_trajectory_size(run.problem);
  PipelineOptions options;
  options.shorten = shorten;
  run.result = run_pipeline(run.problem, options);
  run.report = report_json(run.problem, run.result, name);
  add_scenario_sources(run.report, scenario, overrides);
  run.success = run.result.success();
  return run;
}

}  // namespace apfstar::cli
