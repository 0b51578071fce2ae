// Planner settings: one struct with the paper's defaults, and a table describing every key so
// that the scenario file's `planner` section and the command line are read by one mechanism.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace apfstar {

struct PlannerSettings {
  std::string name = "apf-astar";

  // Potential fields (Eqs. 7-21); the paper's values.
  double k_attractive = 20.0;       ///< k_a
  double k_joint = 20.0;            ///< k_j (modified APF only)
  double k_repulsive = 25.0;        ///< k_r(i), every obstacle
  double influence_m = 0.15;        ///< d_o: repulsion acts below this distance
  double safe_distance_power = 2.0; ///< n of the safe-distance factor d(X - X_t)^n (Eq. 20)
  double step_deg = 2.0;            ///< lambda: gradient step
  double astar_step_deg = 0.5;      ///< mu: A* joint step

  // Budget. The paper stops at 500 iterations; the defaults serve general scenes.
  std::int64_t max_iterations = 200000;
  double time_limit_s = 10.0;

  std::uint64_t seed = 1;
  /// Keep at least this much clearance on every returned segment (0: touching is the limit).
  /// 5 mm by default, a margin for a real cell (docs/planners.md, "Safety defaults"); the paper's
  /// scenarios set 0, the paper's.
  double clearance_margin_m = 0.005;
  /// The path counts as reaching the goal when the flange is within this distance of it.
  double goal_tolerance_m = 1e-6;

  // Planner design constants (docs/planners.md explains each rule and its default).
  /// The modified field also repels the robot's self-collision pairs (1) or not (0).
  std::int64_t repel_self = 1;
  /// Local-minimum rule: window W of APF steps...
  std::int64_t local_minimum_window = 10;
  /// ...stuck when the net joint displacement over W steps is below this fraction of W*lambda...
  double local_minimum_progress = 0.25;
  /// ...or when the potential fell by less than this fraction of its value over W steps.
  double local_minimum_decrease = 1e-3;
  /// Straight-line finish: try a certified segment to the goal every this many iterations...
  std::int64_t goal_check_every = 10;
  /// ...and at every iteration within this joint distance (max norm, deg) of the goal.
  double goal_check_radius_deg = 10.0;
  /// A*: f = g + w h (weighted A*; w = 1 is the paper's plain A*, 0 is Dijkstra).
  double astar_weight = 10.0;
  /// A*: 0 = the 12 axis moves, 1 = all 3^6 - 1 lattice neighbours.
  std::int64_t astar_full_neighbourhood = 0;
  /// A*: node expansions allowed for one escape toward one virtual target.
  std::int64_t astar_max_expansions = 3000;
  /// Virtual targets: the largest joint offset tried (deg); also half and a quarter of it.
  double virtual_target_max_deg = 180.0;
  /// Virtual targets: this many more in seeded random directions (half at D/2, half at D).
  std::int64_t virtual_target_random = 0;
  /// A stuck configuration within this joint distance (deg) of a known minimum is that minimum.
  double tabu_radius_deg = 15.0;

  // OMPL baselines (include/apfstar/baselines/ompl_planner.hpp).
  /// OMPL's path simplification of the found path: 1 on, 0 off.
  std::int64_t ompl_simplify = 1;
  /// Extension distance of rrt-connect and rrt-star in joint space (rad); 0: OMPL's default.
  double ompl_range_rad = 0.0;
  /// 1: prm, rrt-star and bit-star stop at their first path; 0: they refine it until time_limit_s.
  std::int64_t ompl_first_solution = 0;

  // Shortening, smoothing and timing of the found path (include/apfstar/trajectory/).
  /// Random shortcuts tried before the greedy pass (0: greedy only).
  std::int64_t shortcut_attempts = 100;
  /// New segments and blends keep min(this, the planner path's clearance) from obstacles (m).
  double shortcut_clearance_m = 0.01;
  /// Smoothing: how far the path may pass from each corner (deg, joint space); 0: off.
  double smoothing_deviation_deg = 5.0;
  /// Trajectory: how far the motion may leave the path at a corner (deg); 0: stop at every corner.
  double blend_deviation_deg = 1.0;
  /// Trajectory speed scale in (0, 1]: velocity limits times it, acceleration limits times its square.
  /// A quarter of full speed by default: a safe first run on a real cell (docs/planners.md).
  double speed_scale = 0.25;
  /// Trajectory samples per second (trajectory.csv, trajectory.json).
  double sample_rate_hz = 250.0;
};

/// One settable key: its name, where it lives in PlannerSettings, its range and meaning.
struct SettingKey {
  enum class Kind { kText, kReal, kInteger };
  const char* key;
  Kind kind;
  double min_value;
  double max_value;
  const char* help;
  std::string PlannerSettings::*text = nullptr;
  double PlannerSettings::*real = nullptr;
  std::int64_t PlannerSettings::*integer = nullptr;
  std::uint64_t PlannerSettings::*unsigned_integer = nullptr;
};

/// Every key of the scenario's `planner` section.
[[nodiscard]] const std::vector<SettingKey>& planner_setting_keys();

}  // namespace apfstar
