// Scenario files (YAML or JSON; the format is docs/file-formats.md):
// robot, start, goal, obstacles, an optional tool and the planner section. Reading validates
// everything that can be judged without kinematics; resolve_problem() (io/scenario_problem.hpp)
// does the rest.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/planning/settings.hpp"

namespace apfstar {

/// A start or goal as written: joints, or a flange position (with an optional orientation).
struct ConfigSpec {
  enum class Kind { kJoints, kPosition };
  Kind kind = Kind::kJoints;
  Joints joints = Joints::Zero();
  Vec3 position_m = Vec3::Zero();
  std::optional<Eigen::Quaterniond> orientation;
  std::string where;  ///< "FILE: goal (line 3)" for messages
};

/// One entry of a scenario's `targets:` (a task: the targets in sequence, docs/file-formats.md):
/// joints, a position or a pose, of the tool centre point when the tool gives one (else the flange).
struct TargetSpec {
  ConfigSpec config;
  std::string name;                ///< optional
  std::optional<int> goal_branch;  ///< pins the IK branch (0..7, kinematics/ik_branch.hpp)
  /// `approach: {distance_m}` / `retreat: {distance_m}`: the last (the next leg's first) metres
  /// move the TCP in a straight line along the tool's z axis (pipeline/linear_move.hpp).
  std::optional<double> approach_m, retreat_m;
  int index = 0;  ///< its place in `targets`, from 0

  /// "target 2 ('pick')" (or "target 2"), for messages and reports.
  [[nodiscard]] std::string label() const;
};

/// One input file as it was read: its name as opened and its whole text.
struct SourceFile {
  std::string file;
  std::string text;
};

/// Where the robot stands in the cell (`robot_base`): its base frame's origin and orientation in
/// the cell's frame, x_cell = position_m + orientation * x_base.
struct BasePose {
  Vec3 position_m = Vec3::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// A scenario as read. The file gives positions in the cell's frame; reading turns every one of
/// them (start, goal, obstacles, floor) into the robot's base frame, the frame the planners,
/// the reports and the exports speak in. Without `robot_base` the two frames are one.
struct Scenario {
  std::string file;
  std::string robot_name;
  Robot robot;
  ConfigSpec start;
  ConfigSpec goal;  ///< for a task, its last target (what a single-goal reader sees)
  /// A task (`targets:` instead of `goal:`): the targets in order; empty for a single goal.
  std::vector<TargetSpec> targets;
  /// The `goal`'s `goal_branch` (a single goal), pinning its IK branch.
  std::optional<int> goal_branch;
  /// In the file's order, then the floor when `floor` turns it on. The paper's boxes and point
  /// sets are already their bounding spheres (Eq. 3, Welzl).
  std::vector<Obstacle> obstacles;
  std::vector<std::string> obstacle_where;
  std::optional<ToolCapsule> tool;
  /// The robot's base in the cell; none: the base frame is the cell's frame.
  std::optional<BasePose> robot_base;
  /// The tool centre point in the flange frame (`tool.tcp`); targets and reports speak of it.
  std::optional<Frame> tcp;
  PlannerSettings planner;
  std::string kind;  ///< optional free label (the scene generator writes its kind)
  std::string description;
  /// Every file the scenario was read from, the scenario first, then its robot file (and a URDF's
  /// collision YAML): what a report embeds so that it can be checked, viewed and exported from
  /// any folder (parse_scenario_sources reads them back).
  std::vector<SourceFile> sources;
};

/// Reads and validates a scenario file; raises InputError naming file, key and line.
[[nodiscard]] Scenario load_scenario(const std::string& file);
[[nodiscard]] Scenario parse_scenario_text(const std::string& text, const std::string& name);
/// The scenario from the files a previous read recorded (Scenario::sources, the scenario first):
/// the same scenario, without touching the disk. Raises InputError as load_scenario does.
[[nodiscard]] Scenario parse_scenario_sources(const std::vector<SourceFile>& sources);

/// Applies one `planner` key given as text (the command line's --set KEY=VALUE), with the same
/// checks as the file; `where` names the source in errors.
void apply_planner_setting(PlannerSettings& settings, const std::string& key, const std::string& value,
                           const std::string& where);

}  // namespace apfstar
