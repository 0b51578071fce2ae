// report.json and path.csv (INTERFACE.md), written atomically; and reading a path back from
// either, for `apfstar check --path` and `apfstar view`.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apfstar/io/scenario_file.hpp"
#include "apfstar/pipeline/pipeline.hpp"
#include "apfstar/planning/path_metrics.hpp"
#include "apfstar/planning/problem.hpp"
#include "apfstar/planning/result.hpp"
#include "apfstar/trajectory/time_parameterization.hpp"

namespace apfstar {

/// The report's JSON object: every field of INTERFACE.md's report.json table, plus `status`,
/// `start_joints`, `goal_position`, `scenario` and `waypoints`.
[[nodiscard]] nlohmann::json report_json(const Problem& problem, const PlanResult& result, const PathMetrics& metrics,
                                         const std::string& scenario_file);

/// The report of a pipeline run (pipeline/pipeline.hpp): as above for the planner's result, then
/// `path`, `path_length_m`, `joint_path_length_rad`, `waypoints`, `min_clearance_m` and
/// `target_error_m` those of the final path; `raw` holds the planner's path and the same
/// measurements of it (`raw_path_length_m` is raw.path_length_m); `shortening` says what the
/// shortening stage did; `stage_times_s` each stage's wall time; `success` is result.success();
/// and, for a timed plan, `trajectory_duration_s` and the `trajectory` object (docs/trajectories.md):
/// the timing settings that reproduce it (`speed_scale`, `sample_rate_hz`, `blend_deviation_rad`
/// (and _deg), `blend_clearance_m`), the limits applied, what became of the corners, the sample
/// count, and the time the parameterization took (`time_s`).
[[nodiscard]] nlohmann::json report_json(const Problem& problem, const PipelineResult& result,
                                         const std::string& scenario_file);

/// The timing settings a report's `trajectory` object names (for `apfstar export`); raises
/// InputError naming `file` and the key when the object is missing or malformed.
[[nodiscard]] TimingSettings timing_settings_from_report(const nlohmann::json& report, const std::string& file);

/// A planner setting given on the command line (--planner, --seed, --set KEY=VALUE, ...): KEY and
/// VALUE as apply_planner_setting takes them.
struct SettingOverride {
  std::string key;
  std::string value;
};

/// Adds `scenario_sources` (every file the scenario was read from, `file` and `text`, the scenario
/// first) and `scenario_settings` (the overrides, in the order applied): with them a report folder
/// can be copied anywhere and still be checked, viewed and exported.
void add_scenario_sources(nlohmann::json& report, const Scenario& scenario,
                          const std::vector<SettingOverride>& overrides);

/// The scenario a report was planned in: its embedded `scenario_sources` with `scenario_settings`
/// applied; for a report without them (written before they existed), the file its `scenario`
/// names, as written or else beside the report. Raises InputError naming `report_file`.
[[nodiscard]] Scenario scenario_of_report(const nlohmann::json& report, const std::string& report_file);

/// The report in `text` when it is one (a JSON object with a `path`), parsed with every key
/// given once (a key given twice is an InputError naming it and its line); nullopt when the text
/// is not JSON or not a report (a scenario, a path.csv).
[[nodiscard]] std::optional<nlohmann::json> parse_report_json(const std::string& text, const std::string& file);

/// A scenario file, or a report.json standing for the scenario it carries (scenario_of_report).
[[nodiscard]] Scenario load_scenario_or_report(const std::string& file);

/// "q1,...,q6" header then one row per waypoint, radians, round-trip exact (17 digits).
[[nodiscard]] std::string path_csv(const std::vector<Joints>& path);

/// Reads a path from a `path.csv` or a `report.json` (decided by the content, not the name).
/// Raises InputError naming the file, the line or key, and what is wrong.
[[nodiscard]] std::vector<Joints> read_path_file(const std::string& file);

}  // namespace apfstar
