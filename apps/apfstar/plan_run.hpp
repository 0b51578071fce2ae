// One scenario planned as `apfstar plan` plans it, without the files: the problem, the pipeline's
// result (a task's legs too) and the report JSON (report_file.hpp, task_report.hpp), for the
// `plan` command and the server's POST /api/plan.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apfstar/io/report_file.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/pipeline/pipeline.hpp"
#include "apfstar/pipeline/task.hpp"

namespace apfstar::cli {

struct PlanRun {
  Problem problem;
  PipelineResult result;           ///< a task's: the whole path (TaskResult::whole)
  std::optional<TaskResult> task;  ///< the legs, when the scenario is a task (io/scenario_task.hpp)
  Frame tcp;                       ///< the task's tool centre point in the flange frame
  nlohmann::json report;           ///< report.json, the scenario's sources (and `overrides`) embedded
  bool success = false;            ///< the goal (every target) reached
};

/// Resolves and plans `scenario` (named `name` in the report): a task (targets, a TCP, a pose
/// goal) leg by leg, else one move; `shorten` false measures the planner's own path (--raw).
/// Raises InputError for a scenario that does not resolve.
[[nodiscard]] PlanRun plan_scenario(const Scenario& scenario, const std::string& name,
                                    const std::vector<SettingOverride>& overrides, bool shorten);

}  // namespace apfstar::cli
