// Seeded scene generator for the benchmarks (`apfstar scenes`, `apfstar bench`): IRB120
// scenarios of six kinds, each with a definition that its scenes satisfy (tests check them).
//
// Every scene (docs/benchmarks.md, "Scene kinds"):
//   - start and goal: flange positions drawn in a ring in front of and beside the robot
//     (distance from the base axis in [0.25, 0.55] m, azimuth within +-120 deg, height
//     [0.10, 0.70] m), turned into configurations by the house's IK rule (solve_position: the
//     start from home, the goal from the start; the first solution keeping the clearance), so
//     both are reachable and within the joint limits. The flange travels at least
//     min_flange_travel_m. The file stores the configurations themselves (`joints`, radians,
//     17 digits: exact), so what is planned is what was generated.
//   - obstacles: spheres whose surface keeps base_gap_m from the base column, with centres at
//     z >= 0 and within 0.75 m of the shoulder; start and goal keep endpoint_clearance_m from
//     every obstacle and from themselves (near-goal: the goal keeps near_goal_clearance_m).
// Kinds (q(t) = start + t (goal - start) is the straight joint-space motion):
//   open       1-3 spheres (r 0.05-0.12 m) placed near the straight motion but off it: the
//              straight motion is certified free with open_path_clearance_m of margin.
//   trap       like the paper's Experiment II: a sphere (r 0.08-0.13 m) on the forearm or wrist
//              at q(t), t in [0.35, 0.65], its centre within half its radius of the link's axis,
//              and with probability 0.7 a second one beside it (surface gap 0.03-0.15 m): the
//              straight motion collides (where the potential fields meet the obstacles head-on).
//   near-goal  like the paper's Table 5: a sphere (r 0.04-0.08 m) whose surface is
//              near_goal_min_m..near_goal_max_m from the goal's flange position (inside the
//              repulsion range d_o = 0.15 m), plus 0-1 sphere near the straight motion.
//   narrow     a passage: two spheres (r 0.08-0.12 m) on opposite sides of the wrist's position
//              at q(t), t in [0.35, 0.65], across its direction of motion, their surfaces
//              narrow_gap_min_m..narrow_gap_max_m apart, centred on the wrist's way.
//   clutter    clutter_min..clutter_max spheres (r 0.04-0.09 m), half near the straight motion
//              (centre within 1.5 radii of a link at some q(t)), half anywhere within reach.
//   cell       a robot cell of exact shapes (GeneratedScene::cell, no spheres): the floor (z = 0);
//              a table top (a 2 cm slab 0.25-0.40 m deep, 0.6-1.0 m wide, its top at
//              cell_table_min_m..cell_table_max_m, its near edge 0.22-0.32 m from the base axis,
//              at an azimuth within +-60 deg) with 1-3 fixtures on it (cuboids of 4-10 cm edges,
//              turned about z); a fence behind the robot and, half the time, one beside it
//              (cuboids 2 cm x 1.4 m x 1.2 m, 0.55-0.70 m from the base axis); a pillar (a
//              cylinder of r 0.04-0.07 m, 1.2 m high, 0.60-0.75 m from the base axis); and half
//              the time a ring part lying on the table (a closed torus mesh of 576 triangles).
//              Start and goal are drawn in the ring above, clear of the cell, and the straight
//              motion between them collides with the cell (as in trap); the scene is
//              solvable by construction: start -> raised(start) -> raised(goal) -> goal, where
//              raised(q) keeps q's joint 1 and puts the others at home (0), is three straight
//              joint motions certified with cell_path_clearance_m of margin (a path the planners'
//              default clearance margin allows).
// Deterministic: scene i of a kind depends on (seed, kind, i) only, through a 64-bit Mersenne
// twister and our own uniform mapping (no std:: distributions, whose output is
// implementation-defined), so `--kind all` and `--kind trap` give the same trap scenes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "apfstar/geometry/obstacle.hpp"

namespace apfstar {

enum class SceneKind { kOpen, kTrap, kNearGoal, kNarrow, kClutter, kCell };

/// Every kind, in the order above.
[[nodiscard]] const std::vector<SceneKind>& all_scene_kinds();
/// "open", "trap", "near-goal", "narrow", "clutter", "cell".
[[nodiscard]] const char* to_string(SceneKind kind);
/// The kind named `name`, or nothing.
[[nodiscard]] std::optional<SceneKind> parse_scene_kind(const std::string& name);

/// The numbers of the definitions above.
struct SceneRules {
  double endpoint_clearance_m = 0.03;
  double base_gap_m = 0.02;
  double min_flange_travel_m = 0.25;
  double open_path_clearance_m = 0.05;
  double influence_m = 0.15;  ///< d_o, the paper's repulsion range (near-goal's bound)
  double near_goal_min_m = 0.06;
  double near_goal_max_m = 0.13;
  double near_goal_clearance_m = 0.01;
  double narrow_gap_min_m = 0.14;
  double narrow_gap_max_m = 0.22;
  int clutter_min = 5;
  int clutter_max = 8;
  double cell_table_min_m = 0.08;
  double cell_table_max_m = 0.22;
  double cell_path_clearance_m = 0.005;
};

struct GeneratedScene {
  std::string name;  ///< "<kind>-<index>", e.g. "trap-007"
  SceneKind kind = SceneKind::kOpen;
  std::uint64_t seed = 0;
  int index = 0;
  Joints start = Joints::Zero();
  Joints goal = Joints::Zero();
  std::vector<Sphere> obstacles;  ///< the sphere kinds' obstacles
  std::vector<Obstacle> cell;     ///< the cell kind's exact shapes, written after the spheres
};

/// Scene `index` of `kind` for `seed` (the IRB120). Never fails for the built-in rules (it
/// rejection-samples; a scene that cannot be made in 10,000 tries raises std::runtime_error).
[[nodiscard]] GeneratedScene generate_scene(SceneKind kind, std::uint64_t seed, int index,
                                            const SceneRules& rules = {});

/// Scenes 0..count-1 of each of `kinds`, kind by kind; names are padded to the same width.
[[nodiscard]] std::vector<GeneratedScene> generate_scenes(const std::vector<SceneKind>& kinds, int count,
                                                          std::uint64_t seed, const SceneRules& rules = {});

/// One obstacle as a scenario file writes it (docs/file-formats.md): JSON text, which YAML also
/// reads ({"name": ..., "cuboid": {"center": ..., "size": ..., "orientation": ...}}, a sphere's
/// {"center", "radius"}, a mesh in place); numbers round-trip exactly.
[[nodiscard]] std::string obstacle_json(const Obstacle& obstacle);

/// The scenario file of a scene (INTERFACE.md's format, with `kind` and `description`), YAML
/// with comments (the flange positions) or JSON; numbers round-trip exactly.
[[nodiscard]] std::string scene_yaml(const GeneratedScene& scene);
[[nodiscard]] std::string scene_json(const GeneratedScene& scene);

}  // namespace apfstar
