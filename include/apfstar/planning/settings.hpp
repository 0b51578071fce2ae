// Planner settings: one small value type per planner and stage, gathered in PlannerSettings with
// the paper's defaults; and the table of flat keys (a scenario's `planner:` section, `--set
// KEY=VALUE`) that reads and writes them, so that files and the command line share one mechanism.
//
// Which planner reads which part: apf reads `field` and `descent`; apf-joint `field` and
// `descent`; astar `astar`; apf-astar `field`, `descent`, `astar` and `escape`; the OMPL
// baselines `ompl`. Every planner reads `budget`, `seed`, `clearance_margin_m` and
// `goal_tolerance_m`; the stages after planning read `shortening` and `trajectory`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace apfstar {

/// The shared budget: iterations are APF steps plus A* expansions.
struct BudgetSettings {
  /// The paper stops at 500 iterations; the default serves general scenes.
  std::int64_t max_iterations = 200000;
  double time_limit_s = 10.0;
};

/// The potential fields of both APF planners (the paper: k_a = k_j = 20, k_r = 25, d_o = 0.15 m,
/// n = 2).
struct FieldSettings {
  double k_attractive = 20.0;        ///< k_a (Eqs. 7, 18), 1/m^2 units of potential
  double k_joint = 20.0;             ///< k_j (Eq. 18, modified field only), per rad^2
  double k_repulsive = 25.0;         ///< k_r(i) (Eqs. 9, 20), every obstacle
  double influence_m = 0.15;         ///< d_o: surface distance below which a pair repels
  double safe_distance_power = 2.0;  ///< n of the safe-distance factor d(X - X_t)^n (Eq. 20)
  bool repel_self = true;            ///< self-collision pairs repel too (modified field only)
  /// true: repulsion distances from the obstacle surfaces; false: from the obstacle centres, as
  /// Eqs. (9) and (21) print (a shape with no centre, not a sphere, keeps its surface distance).
  bool surface_distances = true;
  /// true: the modified repulsion acts on every link capsule; false: on the flange point only
  /// (Eqs. 20-21, the paper's end effector).
  bool repel_links = true;
};

/// The gradient descent of both APF planners and its stopping rules (docs/planners.md).
struct DescentSettings {
  double step_deg = 2.0;  ///< lambda: gradient step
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
  /// false: no straight-line finish (nor A*'s straight segment to its target); the descent
  /// reaches the goal when the flange is within goal_tolerance_m of it, as the paper's does.
  bool straight_line_finish = true;
  /// true: q -= lambda grad U / |grad U| (a fixed step); false: q -= lambda grad U, the paper's
  /// unnormalised step (lambda in rad per unit of gradient).
  bool normalised_step = true;
  /// Classical APF: true maps the Cartesian force to joint space by the Jacobian transpose; false
  /// steps the flange in Cartesian space, X += lambda F (1 m per rad of lambda), then inverse
  /// kinematics (the solution nearest the current joints), as the paper does.
  bool classical_jacobian = true;
};

/// The joint-space A* (Eqs. 22-23): the `astar` planner, and the hybrid's escapes.
struct AStarLatticeSettings {
  double step_deg = 0.5;  ///< mu: the lattice step
  /// f = g + w h (weighted A*; w = 1 is the paper's plain A*, 0 is Dijkstra).
  double weight = 10.0;
  /// false: the 12 axis moves; true: all 3^6 - 1 lattice neighbours.
  bool full_neighbourhood = false;
  /// Node expansions allowed for one escape toward one virtual target (apf-astar).
  std::int64_t max_expansions = 3000;
};

/// The hybrid's escapes from local minima: the virtual targets (include/apfstar/planning/apf_astar.hpp).
struct EscapeSettings {
  /// The largest joint offset tried (deg); also half and a quarter of it.
  double virtual_target_max_deg = 180.0;
  /// This many more in seeded random directions (half at D/2, half at D).
  std::int64_t virtual_target_random = 0;
  /// A stuck configuration within this joint distance (deg) of a known minimum is that minimum.
  double tabu_radius_deg = 15.0;
  /// After this many failed A* escapes, the complete fallback: a bidirectional search from the
  /// stuck configuration to the goal with the rest of the budget (planning/connect_search.hpp);
  /// 0: never (the paper has none).
  std::int64_t fallback_after_failed_escapes = 3;
};

/// OMPL's baselines (include/apfstar/baselines/ompl_planner.hpp).
struct OmplSettings {
  bool simplify = true;    ///< OMPL's path simplification of the found path
  double range_rad = 0.0;  ///< extension distance of rrt-connect and rrt-star; 0: OMPL's default
  /// true: prm, rrt-star and bit-star stop at their first path; false: they refine it until the
  /// time limit.
  bool first_solution = false;
};

/// Shortening and smoothing of the found path (include/apfstar/trajectory/shortening.hpp).
struct ShorteningSettings {
  /// Random shortcuts tried before the greedy pass (0: greedy only).
  std::int64_t shortcut_attempts = 100;
  /// New segments and blends keep min(this, the planner path's clearance) from obstacles (m).
  double shortcut_clearance_m = 0.01;
  /// Smoothing: how far the path may pass from each corner (deg, joint space); 0: off.
  double smoothing_deviation_deg = 5.0;
};

/// Timing of the final path (include/apfstar/trajectory/time_parameterization.hpp).
struct TrajectorySettings {
  /// How far the motion may leave the path at a corner (deg); 0: stop at every corner.
  double blend_deviation_deg = 1.0;
  /// In (0, 1]: velocity limits times it, acceleration limits times its square. A quarter of
  /// full speed by default: a safe first run on a real cell (docs/planners.md).
  double speed_scale = 0.25;
  double sample_rate_hz = 250.0;  ///< trajectory samples per second (trajectory.csv, .json)
};

/// The two method variants (docs/planners.md, "Variants"): `robust` (default) is our method,
/// `paper` the paper as printed (its slips corrected only where it cannot run otherwise).
inline constexpr const char* kVariantRobust = "robust";
inline constexpr const char* kVariantPaper = "paper";

struct PlannerSettings {
  std::string name = "apf-astar";  ///< one of registry/planners.hpp's planner_names()
  /// `robust` or `paper`: setting it sets every departure switch to that variant's value
  /// (apply_variant); switches given explicitly afterwards override it.
  std::string variant = kVariantRobust;
  std::uint64_t seed = 1;  ///< of every random choice (planners, shortcuts)
  /// Keep at least this much clearance on every returned segment (0: touching is the limit).
  /// 5 mm by default, a margin for a real cell (docs/planners.md, "Safety defaults"); the paper's
  /// scenarios set 0, the paper's.
  double clearance_margin_m = 0.005;
  /// The path counts as reaching the goal when the flange is within this distance of it.
  double goal_tolerance_m = 1e-6;

  BudgetSettings budget;
  FieldSettings field;
  DescentSettings descent;
  AStarLatticeSettings astar;
  EscapeSettings escape;
  OmplSettings ompl;
  ShorteningSettings shortening;
  TrajectorySettings trajectory;
};

/// One settable key: its flat name (as the scenario's `planner:` section and `--set` spell it),
/// the value it reaches inside PlannerSettings, its range and meaning. Exactly one accessor is set.
struct SettingKey {
  enum class Kind { kText, kReal, kInteger, kUnsigned, kBool };
  const char* key;
  Kind kind;
  double min_value;
  double max_value;
  const char* help;
  std::string& (*text)(PlannerSettings&) = nullptr;
  double& (*real)(PlannerSettings&) = nullptr;
  std::int64_t& (*integer)(PlannerSettings&) = nullptr;
  std::uint64_t& (*unsigned_integer)(PlannerSettings&) = nullptr;
  /// A switch: 0 or 1 in files (as before it was a bool), also true or false.
  bool& (*boolean)(PlannerSettings&) = nullptr;
};

/// Sets `variant` and every setting in which the robust method departs from the paper to that
/// variant's value: surface_distances, repel_links, repel_self, normalised_step,
/// classical_jacobian, straight_line_finish (robust 1, paper 0), astar_full_neighbourhood (robust 0,
/// paper 1), astar_weight (robust 10, paper 1) and fallback_after_failed_escapes (robust 3, paper 0). Returns false
/// (nothing changed) for an unknown variant.
bool apply_variant(PlannerSettings& settings, const std::string& variant);

/// Every key of the scenario's `planner` section.
[[nodiscard]] const std::vector<SettingKey>& planner_setting_keys();

}  // namespace apfstar
