#include "apfstar/planning/settings.hpp"

namespace apfstar {
namespace {

// The member a key reaches, as a function pointer (a captureless lambda converts to one).
#define APFSTAR_MEMBER(path) [](PlannerSettings& s) -> decltype(auto) { return (s.path); }

}  // namespace

bool apply_variant(PlannerSettings& s, const std::string& variant) {
  const bool robust = variant == kVariantRobust;
  if (!robust && variant != kVariantPaper) return false;
  const PlannerSettings defaults;  // the robust values are the defaults
  s.variant = variant;
  s.field.surface_distances = robust;
  s.field.repel_links = robust;
  s.field.repel_self = robust;
  s.descent.normalised_step = robust;
  s.descent.classical_jacobian = robust;
  s.descent.straight_line_finish = robust;
  s.astar.full_neighbourhood = !robust;
  s.astar.weight = robust ? defaults.astar.weight : 1.0;
  s.escape.fallback_after_failed_escapes = robust ? defaults.escape.fallback_after_failed_escapes : 0;
  return true;
}

const std::vector<SettingKey>& planner_setting_keys() {
  using K = SettingKey::Kind;
  constexpr double kBig = 1e12;
  // The iteration budgets bound what a planner keeps (a waypoint per APF step, a node per A*
  // expansion): at 10^7 a path holds at most 480 MB of joint values (docs/errors.md, E-LIM-09).
  constexpr double kMaxIterations = 1e7;
  static const std::vector<SettingKey> keys = [] {
    std::vector<SettingKey> k;
    const auto real = [&](const char* key, double& (*m)(PlannerSettings&), double lo, double hi, const char* help) {
      SettingKey s{key, K::kReal, lo, hi, help};
      s.real = m;
      k.push_back(s);
    };
    const auto integer = [&](const char* key, std::int64_t& (*m)(PlannerSettings&), double lo, double hi,
                             const char* help) {
      SettingKey s{key, K::kInteger, lo, hi, help};
      s.integer = m;
      k.push_back(s);
    };
    const auto boolean = [&](const char* key, bool& (*m)(PlannerSettings&), const char* help) {
      SettingKey s{key, K::kBool, 0, 1, help};
      s.boolean = m;
      k.push_back(s);
    };
    SettingKey name{"name", K::kText, 0, 0, "planner name"};
    name.text = APFSTAR_MEMBER(name);
    k.push_back(name);
    real("k_attractive", APFSTAR_MEMBER(field.k_attractive), 0, kBig, "k_a, attractive gain (Eqs. 7, 18)");
    real("k_joint", APFSTAR_MEMBER(field.k_joint), 0, kBig, "k_j, joint-space attractive gain (Eq. 18)");
    real("k_repulsive", APFSTAR_MEMBER(field.k_repulsive), 0, kBig, "k_r, repulsive gain (Eqs. 9, 20)");
    real("influence_m", APFSTAR_MEMBER(field.influence_m), 1e-6, 10, "d_o, range of the repulsion (m)");
    real("safe_distance_power", APFSTAR_MEMBER(field.safe_distance_power), 0, 8,
         "n, power of the safe-distance factor (Eq. 20)");
    real("step_deg", APFSTAR_MEMBER(descent.step_deg), 1e-4, 45, "lambda, APF step (deg)");
    real("astar_step_deg", APFSTAR_MEMBER(astar.step_deg), 1e-3, 45, "mu, A* joint step (deg)");
    integer("max_iterations", APFSTAR_MEMBER(budget.max_iterations), 1, kMaxIterations,
            "iteration budget (APF steps + A* expansions)");
    real("time_limit_s", APFSTAR_MEMBER(budget.time_limit_s), 1e-6, 86400, "wall-time budget (s)");
    SettingKey seed{"seed", K::kUnsigned, 0, 9.007199254740992e15, "seed of the planner's random choices"};
    seed.unsigned_integer = APFSTAR_MEMBER(seed);
    k.push_back(seed);
    real("clearance_margin_m", APFSTAR_MEMBER(clearance_margin_m), 0, 1, "clearance every returned segment keeps (m)");
    real("goal_tolerance_m", APFSTAR_MEMBER(goal_tolerance_m), 1e-12, 1,
         "distance to the goal position that counts as reached (m)");
    SettingKey variant{"variant", K::kText, 0, 0,
                       "robust (default) or paper: sets every departure switch to that variant's value "
                       "(docs/planners.md, \"Variants\"); switches given after it override"};
    variant.text = APFSTAR_MEMBER(variant);
    k.push_back(variant);
    boolean("repel_self", APFSTAR_MEMBER(field.repel_self),
            "1: the modified field also repels the robot's self-collision pairs; 0: obstacles only");
    boolean("surface_distances", APFSTAR_MEMBER(field.surface_distances),
            "1: repulsion distances from obstacle surfaces; 0: from obstacle centres (Eqs. 9, 21, the paper)");
    boolean("repel_links", APFSTAR_MEMBER(field.repel_links),
            "1: the modified repulsion acts on every link capsule; 0: on the flange only (Eq. 20, the paper)");
    boolean("normalised_step", APFSTAR_MEMBER(descent.normalised_step),
            "1: fixed step lambda grad U / |grad U|; 0: the paper's unnormalised step lambda grad U");
    boolean("classical_jacobian", APFSTAR_MEMBER(descent.classical_jacobian),
            "classical apf: 1 Jacobian-transpose joint step; 0 Cartesian step then inverse kinematics (the paper)");
    boolean("straight_line_finish", APFSTAR_MEMBER(descent.straight_line_finish),
            "1: try certified straight segments to the goal (and to A*'s target); 0: none (the paper)");
    integer("local_minimum_window", APFSTAR_MEMBER(descent.local_minimum_window), 2, 64,
            "W: APF steps over which the local-minimum rule judges progress");
    real("local_minimum_progress", APFSTAR_MEMBER(descent.local_minimum_progress), 0, 1,
         "stuck when the net joint displacement over W steps is below this fraction of W*lambda");
    real("local_minimum_decrease", APFSTAR_MEMBER(descent.local_minimum_decrease), 0, 1,
         "stuck when the potential fell by less than this fraction of itself over W steps");
    integer("goal_check_every", APFSTAR_MEMBER(descent.goal_check_every), 0, 1e9,
            "try a certified straight segment to the goal every N iterations (0: only when close)");
    real("goal_check_radius_deg", APFSTAR_MEMBER(descent.goal_check_radius_deg), 0, 1000,
         "try the straight segment to the goal at every iteration within this joint distance (max norm, deg)");
    real("astar_weight", APFSTAR_MEMBER(astar.weight), 0, 1000,
         "w of f = g + w h: 1 is plain A* (optimal), w > 1 costs at most w times the optimum, 0 is Dijkstra");
    boolean("astar_full_neighbourhood", APFSTAR_MEMBER(astar.full_neighbourhood),
            "A* neighbours: 0 = the 12 single-joint moves of +-mu, 1 = all 3^6 - 1 lattice neighbours");
    integer("astar_max_expansions", APFSTAR_MEMBER(astar.max_expansions), 1, kMaxIterations,
            "A* node expansions allowed for one escape toward one virtual target");
    real("virtual_target_max_deg", APFSTAR_MEMBER(escape.virtual_target_max_deg), 0.1, 360,
         "largest joint offset of a virtual target (deg); half and a quarter of it are tried too");
    integer("virtual_target_random", APFSTAR_MEMBER(escape.virtual_target_random), 0, 10000,
            "virtual targets in seeded random joint directions, besides the fixed set (half at D/2, half at D)");
    real("tabu_radius_deg", APFSTAR_MEMBER(escape.tabu_radius_deg), 0, 360,
         "a local minimum within this joint distance (deg) of a known one is the same minimum");
    integer("fallback_after_failed_escapes", APFSTAR_MEMBER(escape.fallback_after_failed_escapes), 0, 1e6,
            "apf-astar: after this many failed A* escapes, a bidirectional search to the goal (0: never)");
    boolean("ompl_simplify", APFSTAR_MEMBER(ompl.simplify),
            "OMPL baselines: 1 simplifies the found path (OMPL's PathSimplifier), 0 keeps it as found");
    real("ompl_range_rad", APFSTAR_MEMBER(ompl.range_rad), 0, 100,
         "OMPL baselines: extension distance of rrt-connect and rrt-star (rad); 0: OMPL's default");
    boolean("ompl_first_solution", APFSTAR_MEMBER(ompl.first_solution),
            "OMPL baselines: 1 stops prm, rrt-star and bit-star at their first path; 0 refines until time_limit_s");
    integer("shortcut_attempts", APFSTAR_MEMBER(shortening.shortcut_attempts), 0, 1e7,
            "random shortcuts tried on the found path before the greedy pass (docs/trajectories.md)");
    real("shortcut_clearance_m", APFSTAR_MEMBER(shortening.shortcut_clearance_m), 0, 1,
         "new segments and blends keep min(this, the planner path's clearance) from obstacles (m)");
    real("smoothing_deviation_deg", APFSTAR_MEMBER(shortening.smoothing_deviation_deg), 0, 90,
         "smoothing: how far the path may pass from each corner (deg, joint space); 0: no smoothing");
    real("blend_deviation_deg", APFSTAR_MEMBER(trajectory.blend_deviation_deg), 0, 90,
         "trajectory: how far the motion may leave the path at a corner (deg); 0: stop at every corner");
    real("speed_scale", APFSTAR_MEMBER(trajectory.speed_scale), 1e-3, 1,
         "trajectory speed scale: velocity limits times it, acceleration limits times its square");
    real("sample_rate_hz", APFSTAR_MEMBER(trajectory.sample_rate_hz), 1, 100000, "trajectory samples per second");
    return k;
  }();
  return keys;
}

#undef APFSTAR_MEMBER

}  // namespace apfstar
