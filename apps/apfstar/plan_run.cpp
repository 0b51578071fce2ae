#include "plan_run.hpp"

#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/io/scenario_task.hpp"
#include "apfstar/io/task_report.hpp"

namespace apfstar::cli {

PlanRun plan_scenario(const Scenario& scenario, const std::string& name, const std::vector<SettingOverride>& overrides,
                      bool shorten) {
  PipelineOptions options;
  options.shorten = shorten;
  // A task (targets in sequence, or a TCP) plans leg by leg (pipeline/task.hpp), one move plans
  // once; both give one problem and one pipeline result for the report, exports and view.
  PlanRun run;
  if (is_task(scenario)) {
    const Task task = resolve_task(scenario);
    // The trajectory's sample count is capped (docs/errors.md, E-LIM-13): refused before planning.
    Joints from = task.start;
    for (const TaskTarget& t : task.targets) {
      check_trajectory_size(make_problem(task.model, from, t.candidates.front(), task.settings));
      from = t.candidates.front();
    }
    run.task = run_task(task, options);
    run.tcp = task.tcp;
    run.problem = run.task->problem;
    run.result = run.task->whole;
    run.report = task_report_json(task, *run.task, name);
  } else {
    run.problem = resolve_problem(scenario);
    check_trajectory_size(run.problem);
    run.result = run_pipeline(run.problem, options);
    run.report = report_json(run.problem, run.result, name);
  }
  add_scenario_sources(run.report, scenario, overrides);
  run.success = run.result.success() && (!run.task || run.task->success);
  return run;
}

}  // namespace apfstar::cli
