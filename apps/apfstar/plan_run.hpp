// One scenario planned as `apfstar plan` plans it, without the files: the problem, the pipeline's
// result and the report JSON (report_file.hpp), for the `plan` command and the server's
// POST /api/plan.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apfstar/io/report_file.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/pipeline/pipeline.hpp"

namespace apfstar::cli {

struct PlanRun {
  Problem problem;
  PipelineResult result;
  nlohmann::json report;  ///< report.json, the scenario's sources (and `overrides`) embedded
  bool success = false;
};

/// Resolves and plans `scenario` (named `name` in the report); `shorten` false measures the
/// planner's own path (--raw). Raises InputError for a scenario that does not resolve.
[[nodiscard]] PlanRun plan_scenario(const Scenario& scenario, const std::string& name,
                                    const std::vector<SettingOverride>& overrides, bool shorten);

}  // namespace apfstar::cli
