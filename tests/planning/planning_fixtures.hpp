// Test fixtures of the planner tests: seeded random scenes, an independent sampling planner
// (RRT-Connect) that shows a scene is solvable, and an independent dense path re-check.
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/geometry/distance.hpp"
#include "apfstar/kinematics/forward.hpp"
#include "apfstar/planning/problem.hpp"
#include "apfstar/planning/result.hpp"
#include "test_support.hpp"

namespace apfstar::test {

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// A problem over the IRB120 with joint-space start and goal.
inline Problem make_problem(const Joints& start, const Joints& goal, std::vector<Sphere> spheres,
                            const PlannerSettings& settings = {}) {
  return apfstar::make_problem(std::make_shared<CollisionModel>(irb120(), std::move(spheres)), start, goal, settings);
}

/// Eq. (24): the flange's distance from the target at the path's last configuration.
inline double target_error(const Problem& p, const PlanResult& r) {
  return (p.model->kinematics().flange_position(r.path.back()) - p.goal_position_m).norm();
}

struct SceneOptions {
  int min_spheres = 1;
  int max_spheres = 6;
  double min_radius_m = 0.05;
  double max_radius_m = 0.15;
  /// Start and goal keep at least this clearance (the examples: 0.10 m from the links' axes,
  /// i.e. about 0.04 m from the IRB120's capsule surfaces).
  double endpoint_clearance_m = 0.04;
  /// Fraction of the spheres placed on the robot's straight joint motion from start to goal
  /// (the others anywhere within reach): what makes a scene need planning.
  double on_path_fraction = 0.5;
};

/// A seeded random scene: start and goal uniform within the limits, 1-6 spheres. Spheres near
/// the straight motion are centred at a random point of a random link at a random point of the
/// straight joint motion, moved off it by up to 1.5 radii; the rest uniform in the reach ball.
/// Rejection-sampled until start and goal keep their clearance and no sphere cuts the base.
inline Problem random_scene(std::mt19937_64& rng, const SceneOptions& o = {}, const PlannerSettings& settings = {}) {
  const Robot robot = irb120();
  const CollisionModel bare(robot, {});
  const Capsule column{robot.base_column.start_m, robot.base_column.end_m, robot.base_column.radius_m};
  for (;;) {
    const Joints start = random_joints(robot, rng);
    const Joints goal = random_joints(robot, rng);
    if (!(bare.clearance_m(start) > o.endpoint_clearance_m) || !(bare.clearance_m(goal) > o.endpoint_clearance_m))
      continue;
    const int n = std::uniform_int_distribution<int>(o.min_spheres, o.max_spheres)(rng);
    std::vector<Sphere> spheres;
    LinkGeometry g;
    for (int i = 0; i < n; ++i) {
      Sphere s;
      s.radius_m = uniform(rng, o.min_radius_m, o.max_radius_m);
      if (uniform(rng, 0, 1) < o.on_path_fraction) {
        bare.geometry(Joints(start + uniform(rng, 0.2, 0.8) * (goal - start)), g);
        const int c = std::uniform_int_distribution<int>(0, 2)(rng);
        const Capsule& cap = g.capsules[c];
        const Vec3 p = cap.a_m + uniform(rng, 0, 1) * (cap.b_m - cap.a_m);
        Vec3 dir(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        dir.normalize();
        s.center_m = p + dir * uniform(rng, 0, 1.5) * s.radius_m;
      } else {
        Vec3 v;
        do {
          v = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        } while (v.squaredNorm() > 1.0);
        s.center_m = Vec3(0, 0, 0.29) + 0.65 * v;
      }
      spheres.push_back(s);
    }
    bool ok = true;
    for (const Sphere& s : spheres) ok = ok && capsule_sphere_distance_m(column, s) > 0.02;
    if (!ok) continue;
    Problem p = make_problem(start, goal, spheres, settings);
    if (!(p.model->clearance_m(start) > o.endpoint_clearance_m) ||
        !(p.model->clearance_m(goal) > o.endpoint_clearance_m))
      continue;
    return p;
  }
}

/// Seeded RRT-Connect with certified segments: the independent oracle that a scene is solvable.
/// Returns the path (start .. goal) or nothing within `max_samples`.
inline std::optional<std::vector<Joints>> rrt_connect(const Problem& p, std::uint64_t seed, int max_samples = 4000,
                                                      double max_step_rad = 0.25) {
  const CollisionModel& model = *p.model;
  const Robot& robot = model.robot();
  std::mt19937_64 rng(seed);
  struct Node {
    Joints q;
    int parent;
  };
  std::vector<Node> trees[2] = {{{p.start, -1}}, {{p.goal, -1}}};
  auto nearest = [](const std::vector<Node>& t, const Joints& q) {
    int best = 0;
    double bd = (t[0].q - q).squaredNorm();
    for (std::size_t i = 1; i < t.size(); ++i) {
      const double d = (t[i].q - q).squaredNorm();
      if (d < bd) {
        bd = d;
        best = static_cast<int>(i);
      }
    }
    return best;
  };
  // Extends tree t from its nearest node toward q by steps; returns the last node added and
  // whether q itself was reached. `greedy`: keep stepping (connect); otherwise one step.
  auto extend = [&](std::vector<Node>& t, const Joints& q, bool greedy) -> std::pair<int, bool> {
    int from = nearest(t, q);
    for (;;) {
      const Joints d = q - t[from].q;
      const double len = d.norm();
      const bool last = len <= max_step_rad;
      const Joints next = last ? q : Joints(t[from].q + d * (max_step_rad / len));
      if (!check_segment(model, t[from].q, next).collision_free) return {from, false};
      t.push_back({next, from});
      from = static_cast<int>(t.size()) - 1;
      if (last) return {from, true};
      if (!greedy) return {from, false};
    }
  };
  if (check_segment(model, p.start, p.goal).collision_free) return std::vector<Joints>{p.start, p.goal};
  for (int i = 0; i < max_samples; ++i) {
    const int a = i % 2;
    std::vector<Node>& ta = trees[a];
    std::vector<Node>& tb = trees[1 - a];
    const Joints sample = random_joints(robot, rng);
    const auto [added, reached_sample] = extend(ta, sample, false);
    (void)reached_sample;
    if (added == 0 && ta.size() == 1) continue;
    const Joints target = ta[added].q;
    const auto [bnode, connected] = extend(tb, target, true);
    if (!connected) continue;
    std::vector<Joints> half_a, half_b;
    for (int n = added; n >= 0; n = ta[n].parent) half_a.push_back(ta[n].q);
    for (int n = tb[bnode].parent; n >= 0; n = tb[n].parent) half_b.push_back(tb[n].q);
    // half_a: from the meeting point back to tree a's root; half_b: on to tree b's root.
    std::vector<Joints> path(half_a.rbegin(), half_a.rend());
    path.insert(path.end(), half_b.begin(), half_b.end());
    if (a == 1) std::reverse(path.begin(), path.end());
    return path;
  }
  return std::nullopt;
}

/// Independent of check_segment: every segment sampled so that no joint moves more than
/// `max_joint_step_rad` between samples, each sample's clearance > 0. Returns the index of the
/// first failing segment, or -1.
inline int dense_recheck(const CollisionModel& model, const std::vector<Joints>& path,
                         double max_joint_step_rad = deg_to_rad(0.05)) {
  if (path.size() == 1) return model.clearance_m(path[0]) > 0.0 ? -1 : 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Joints d = path[k + 1] - path[k];
    const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / max_joint_step_rad)));
    for (int i = 0; i <= n; ++i) {
      const Joints q = i == n ? path[k + 1] : Joints(path[k] + (static_cast<double>(i) / n) * d);
      if (!(model.clearance_m(q) > 0.0)) return static_cast<int>(k);
    }
  }
  return -1;
}

/// The arm at `q` with its forearm and wrist inside a cage of small spheres 0.5 mm from them, in
/// many directions around each, so that nearly every step of 0.5 deg or more collides (the
/// upper arm is left out: every configuration passes its shoulder end, so caging it would leave
/// no valid goal anywhere).
inline Problem boxed_in(const Joints& q, const PlannerSettings& settings) {
  const Robot robot = irb120();
  const CollisionModel bare(robot, {});
  LinkGeometry g;
  bare.geometry(q, g);
  std::vector<Sphere> cage;
  const double r = 0.02;
  for (const int c : {1, 2}) {
    const Capsule& cap = g.capsules[c];
    const Vec3 axis = (cap.b_m - cap.a_m).normalized();
    Vec3 side = axis.unitOrthogonal();
    for (int k = 0; k <= 4; ++k) {
      const Vec3 p = cap.a_m + (k / 4.0) * (cap.b_m - cap.a_m);
      for (int a = 0; a < 8; ++a) {
        const Vec3 dir = Eigen::AngleAxisd(a * kPi / 4, axis) * side;
        cage.push_back({p + dir * (cap.radius_m + r + 0.0005), r});
      }
    }
    cage.push_back({cap.a_m - axis * (cap.radius_m + r + 0.0005), r});
    cage.push_back({cap.b_m + axis * (cap.radius_m + r + 0.0005), r});
  }
  // Keep the spheres clear of every capsule (those near a joint touch the next link too).
  std::erase_if(cage, [&](const Sphere& s) { return !(CollisionModel(robot, {s}).clearance_m(q) > 0.0002); });
  Problem p;
  p.model = std::make_shared<CollisionModel>(robot, cage);
  p.start = q;
  p.goal = q;
  p.goal[0] += deg_to_rad(90);
  p.goal_position_m = p.model->kinematics().flange_position(p.goal);
  p.settings = settings;
  return p;
}

/// A collision-free goal (clearance above 1 cm) far outside the cage of boxed_in(q, ...): joint 1
/// at least 60 deg from q's, drawn from `rng`.
inline Joints goal_outside_cage(const Problem& cage, const Joints& q, std::mt19937_64& rng) {
  Joints outside;
  do {
    outside = random_joints(cage.model->robot(), rng);
  } while (!(cage.model->clearance_m(outside) > 0.01) || std::abs(outside[0] - q[0]) < deg_to_rad(60));
  return outside;
}

}  // namespace apfstar::test
