// Controller and ROS formats of a plan (`apfstar export`, `apfstar plan --export`): an ABB RAPID
// module, the timed trajectory as CSV, and as a ROS trajectory_msgs/JointTrajectory in JSON; and
// readers of all three, for round trips. Formats and rules: docs/trajectories.md.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/pipeline/pipeline.hpp"
#include "apfstar/trajectory/time_parameterization.hpp"

namespace apfstar {

enum class ExportFormat { kRapid, kTrajectoryCsv, kTrajectoryJson };

/// "rapid", "trajectory-csv", "trajectory-json".
[[nodiscard]] const char* to_string(ExportFormat format);
/// The file `plan --export` writes beside report.json: program.mod, trajectory.csv,
/// trajectory.json.
[[nodiscard]] const char* export_file_name(ExportFormat format);
[[nodiscard]] std::optional<ExportFormat> parse_export_format(const std::string& name);
/// A comma-separated list ("rapid,trajectory-csv"); raises InputError naming `option` for an
/// unknown, repeated or empty entry.
[[nodiscard]] std::vector<ExportFormat> parse_export_formats(const std::string& list, const std::string& option);

// ---- Trajectory CSV: header t,q1..q6,v1..v6,a1..a6 (s, rad, rad/s, rad/s^2), one row per sample,
// every number in its shortest form that reads back exactly.

[[nodiscard]] std::string trajectory_csv(std::span<const TrajectoryState> samples);
/// Raises InputError naming `name`, the line and the column.
[[nodiscard]] std::vector<TrajectoryState> read_trajectory_csv(const std::string& text, const std::string& name);

// ---- ROS JointTrajectory (trajectory_msgs/msg/JointTrajectory) as JSON: header {stamp, frame_id},
// joint_names, points [{positions, velocities, accelerations, effort: [], time_from_start {sec,
// nanosec}}]. Times are rounded to the nanosecond.

[[nodiscard]] nlohmann::json joint_trajectory_json(std::span<const TrajectoryState> samples, const Robot& robot);

struct JointTrajectoryFile {
  std::vector<std::string> joint_names;
  std::vector<TrajectoryState> points;  ///< time_s = sec + nanosec 1e-9
};
/// Raises InputError naming `name` and the key.
[[nodiscard]] JointTrajectoryFile read_joint_trajectory_json(const std::string& text, const std::string& name);

// ---- ABB RAPID module.

/// The zone data RAPID predefines for fly-by points (z0 .. z200), with their TCP radius (mm).
struct RapidZone {
  const char* name;
  double radius_mm;
};
[[nodiscard]] const std::vector<RapidZone>& rapid_zones();

/// A waypoint that must be a target of its own, a fine point, named: a task's target (the
/// waypoint at its leg's end_index, pipeline/task.hpp).
struct RapidStop {
  int waypoint = 0;
  std::string name;  ///< the task target's name ("" for none): the jointtarget is t_K_NAME
};

/// A linear move of a task (an approach or retreat, pipeline/linear_move.hpp): the TCP moves in a
/// straight line from waypoint `from` to waypoint `to`; written as one MoveL to a robtarget.
struct RapidLine {
  int from = 0, to = 0;
};

struct RapidSettings {
  std::string module_name = "apfstar_path";
  /// "auto" (a predefined zone per fly-by target, below), "fine" (stop at every target: every
  /// motion is exactly the certified straight joint motion), or a predefined zone name (z0..z200).
  std::string zone = "auto";
  /// Decimals of the joint values in degrees (4: 0.0001 deg).
  int decimals = 4;
  /// The clearance the path keeps (m); the motions between targets keep it less 0.1 mm.
  double clearance_m = 0.0;
  /// v_tcp of the module's speed data (mm/s), e.g. the timed trajectory's peak flange speed.
  double v_tcp_mm_s = 1000.0;
  /// Comment lines written at the top of the module (without the leading '!').
  std::vector<std::string> comments;
  /// Waypoints kept as fine, named targets (a task's targets, in order); the decimation never
  /// jumps over one.
  std::vector<RapidStop> stops;
  /// The task's linear moves (their ends are fine targets) and the TCP of their robtargets (the
  /// module's tooldata t_apfstar); without lines every motion is a MoveAbsJ with tool0.
  std::vector<RapidLine> lines;
  Frame tcp;
};

struct RapidTarget {
  Joints joints_rad = Joints::Zero();  ///< exactly the values written (degrees, rounded) in radians
  std::string zone;                    ///< "fine" or a predefined zone name
  int waypoint = 0;                    ///< index of the path waypoint it stands for
  double clearance_m = 0.0;            ///< smallest clearance met certifying the motion into it
  std::string name;                    ///< the jointtarget's name; "" for jt_K
  /// Reached by MoveL (a linear move's end): the robtarget's TCP pose in the base frame (m) and
  /// ABB's confdata of the joints there.
  bool linear = false;
  Frame tcp_pose;
  std::array<int, 4> confdata{};
};

struct RapidProgram {
  std::string module_name;
  std::vector<RapidTarget> targets;
  double v_tcp_mm_s = 0.0;
  std::vector<std::string> comments;
  int waypoints = 0;         ///< of the path it was decimated from
  std::optional<Frame> tcp;  ///< the tooldata of a task with linear moves
};

/// Decimates `path` to few targets: each waypoint is rounded to the written decimals, and greedy
/// keeps from each target the farthest later waypoint such that the straight joint motion between
/// the two rounded configurations is certified by check_segment with margin max(0, clearance_m -
/// 1e-4 m) + 2e-5 m + (the single-precision rounding of RAPID's num, 2^-24 of each value, times
/// the model's closing rate): the path keeps clearance_m, its rounded waypoints move the links by
/// a few micrometres, so consecutive waypoints always pass. First and last targets are the path's
/// ends (rounded). Zones: "fine" on the first and last targets; with "auto", each fly-by target
/// gets the largest predefined zone whose radius is at most a quarter of the smaller clearance of
/// its two motions and a quarter of the shorter of its two flange moves. Raises InputError when
/// rounded neighbours cannot be certified (the path passes within the rounding of an obstacle).
[[nodiscard]] RapidProgram rapid_program(const CollisionModel& model, std::span<const Joints> path,
                                         const RapidSettings& settings);

/// MODULE ... ENDMODULE: comments, a speeddata, one CONST jointtarget per target (degrees, 9E9 for
/// the external axes), and PROC main() with one MoveAbsJ per target; a task's linear moves are a
/// CONST robtarget each (mm, quaternion, confdata) and a MoveL with PERS tooldata t_apfstar.
[[nodiscard]] std::string rapid_module(const RapidProgram& program, int decimals = 4);

/// A MoveL of a module: its robtarget as written (position in m).
struct RapidLinearMove {
  std::string name;
  Vec3 position_m = Vec3::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  std::array<int, 4> confdata{};
  std::string zone;
  int order = 0;  ///< its place among main()'s moves (MoveAbsJ and MoveL), from 0
};

struct RapidModuleFile {
  std::string module_name;
  std::vector<Joints> targets_rad;  ///< in the order of main()'s MoveAbsJ
  std::vector<std::string> zones;   ///< of each MoveAbsJ
  std::vector<std::string> speeds;
  std::vector<RapidLinearMove> linear;  ///< main()'s MoveL, in order
};
/// Reads what rapid_module writes (and checks its structure: MODULE/ENDMODULE, PROC main, every
/// moved-to target declared, 9E9 external axes, `fine` last); raises InputError naming the line.
[[nodiscard]] RapidModuleFile read_rapid_module(const std::string& text, const std::string& name);

/// The joint value written for q (radians) with `decimals` decimals in degrees, read back in
/// radians.
[[nodiscard]] double rapid_rounded_rad(double q_rad, int decimals = 4);

// ---- All three from a timed path: what plan --export and export write.

struct ExportSource {
  const CollisionModel* model = nullptr;
  std::vector<Joints> path;  ///< the path the trajectory follows
  Trajectory trajectory;
  TimingSettings timing;
  double clearance_m = 0.0;               ///< kept by the RAPID targets' motions
  std::string planner, scenario, report;  ///< for the RAPID module's comments
  std::string zone = "auto";
  std::vector<RapidStop> stops;  ///< a task's targets (RapidSettings::stops)
  std::vector<RapidLine> lines;  ///< a task's linear moves (RapidSettings::lines)
  Frame tcp;
};

[[nodiscard]] std::string export_text(ExportFormat format, const ExportSource& source);

/// The export source of a successful, timed pipeline run (result.trajectory set): its final path
/// and trajectory, the clearance its blends kept, and where it came from.
[[nodiscard]] ExportSource export_source(const Problem& problem, const PipelineResult& result,
                                         const std::string& scenario_file, const std::string& report_file);

/// What `apfstar export` needs from a report.json: the final path, the timing settings that
/// reproduce its trajectory, and where it came from. Raises InputError naming the file and key
/// when the file is not a report, the plan did not succeed, or it has no `trajectory` object.
struct PlanReport {
  std::vector<Joints> path;
  TimingSettings timing;
  std::string planner;
  std::string scenario;          ///< the scenario file as `plan` was given it
  nlohmann::json document;       ///< the whole report (for scenario_of_report)
  std::vector<RapidStop> stops;  ///< a task's targets: its `legs`' end_index and name
  std::vector<RapidLine> lines;  ///< its approaches and retreats
  Frame tcp;                     ///< its `tcp`
};
[[nodiscard]] PlanReport read_plan_report(const std::string& file);

}  // namespace apfstar
