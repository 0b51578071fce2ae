// The collision model of the paper's Eqs. (3)-(6), links as capsules, and the obstacles of a
// robot cell with their exact shapes (geometry/obstacle.hpp): the paper's spheres, cuboids,
// cylinders, capsules and half-spaces. The one place that turns a configuration into link
// geometry for distance queries.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "apfstar/geometry/distance.hpp"
#include "apfstar/geometry/obstacle.hpp"
#include "apfstar/geometry/shapes.hpp"
#include "apfstar/kinematics/forward.hpp"

namespace apfstar {

/// Capsules per robot at most (links, base column, tool), so the hot path needs no heap.
inline constexpr int kMaxCapsules = 12;

/// A capsule fixed on the flange (frame 6), along its z axis from `offset_m` to `offset_m +
/// length_m`: the tool of a scenario.
struct ToolCapsule {
  double length_m = 0.0;
  double radius_m = 0.0;
  double offset_m = 0.0;
};

/// What the pair loop needs of a placed capsule beyond its ends, computed once per placement
/// instead of once per pair: its axis and squared length, and a bounding sphere for rejecting
/// far pairs without their exact distance.
/// Left uninitialized on construction (geometry() fills it): the planners build a LinkGeometry
/// per configuration, millions of times.
struct CapsuleBounds {
  Vec3 axis_m;        ///< b_m - a_m
  double length2_m2;  ///< |axis_m|^2
  Vec3 centre_m;
  double reach_m;  ///< half the length plus the radius: the capsule lies in this sphere
};

/// The robot's capsules in the base frame at one configuration.
struct LinkGeometry {
  FrameSet frames;
  std::array<Capsule, kMaxCapsules> capsules;
  std::array<CapsuleBounds, kMaxCapsules> bounds;
};

/// What a clearance value refers to.
struct ClosestPair {
  enum class Kind { kNone, kObstacle, kSelf };
  Kind kind = Kind::kNone;
  int capsule = -1;                                             ///< index into CollisionModel::capsules()
  int other = -1;                                               ///< obstacle index (kObstacle) or capsule index (kSelf)
  double distance_m = std::numeric_limits<double>::infinity();  ///< signed surface distance
  Vec3 on_capsule_m = Vec3::Zero();                             ///< closest point of the capsule's axis
  /// The obstacle's surface point nearest to on_capsule_m, or the other capsule's axis point.
  Vec3 on_other_m = Vec3::Zero();
};

/// How a caller's limit in CollisionModel::for_each_pair behaves, which decides how the loop runs
/// from CollisionModel::kWideFrom obstacles on.
enum class PairLimit { kFixed, kTightening };

/// One pair of Eqs. (5)-(6) as CollisionModel::for_each_pair reports it.
struct PairIndex {
  ClosestPair::Kind kind = ClosestPair::Kind::kNone;
  int capsule = -1;    ///< the first capsule
  int other = -1;      ///< obstacle index (kObstacle) or the second capsule (kSelf)
  int self_pair = -1;  ///< index into CollisionModel::self_pairs() (kSelf only)
};

/// A named capsule of the model: where it is fixed and which joints move it.
struct ModelCapsule {
  LinkCapsule link;
  bool moving = true;  ///< false for the base column (frame 0)
  /// motion_bound_m[j]: an upper bound, valid in every configuration, of how far any point of the
  /// capsule moves per radian of joint j (its largest possible distance to joint j's axis).
  std::array<double, kDof> motion_bound_m{};
  /// Half the length plus the radius: the capsule lies within this distance of its midpoint.
  double reach_m = 0.0;
};

class CollisionModel {
 public:
  /// Robot capsules + its base column + the optional tool, and the obstacles.
  CollisionModel(const Robot& robot, std::vector<Obstacle> obstacles, std::optional<ToolCapsule> tool = std::nullopt);
  /// The same with spheres only (the paper's obstacles), unnamed.
  CollisionModel(const Robot& robot, const std::vector<Sphere>& obstacles,
                 std::optional<ToolCapsule> tool = std::nullopt);
  /// Spheres written in place; also what `{}` (no obstacles) picks.
  CollisionModel(const Robot& robot, std::initializer_list<Sphere> obstacles,
                 std::optional<ToolCapsule> tool = std::nullopt)
      : CollisionModel(robot, std::vector<Sphere>(obstacles), tool) {}

  [[nodiscard]] const Robot& robot() const { return robot_; }
  [[nodiscard]] const ForwardKinematics& kinematics() const { return fk_; }
  /// Every obstacle, in the scenario's order: PairIndex::other and ClosestPair::other index it.
  [[nodiscard]] const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  /// The exact distance, closest points and normal from a placed capsule to obstacle `index`.
  [[nodiscard]] CellDistance obstacle_distance(const Capsule& c, int index) const {
    return capsule_obstacle_distance(c, obstacles_[static_cast<std::size_t>(index)].shape);
  }
  [[nodiscard]] const std::vector<ModelCapsule>& capsules() const { return capsules_; }
  /// Moving capsules checked against obstacles (Eq. 5).
  [[nodiscard]] const std::vector<int>& obstacle_capsules() const { return obstacle_capsules_; }
  /// Capsule pairs checked for self-collision (Eq. 6), including the base column's.
  [[nodiscard]] const std::vector<std::array<int, 2>>& self_pairs() const { return self_pairs_; }

  /// FK and every capsule in the base frame; allocates nothing.
  void geometry(const Joints& q, LinkGeometry& out) const;

  /// The smallest signed distance over all link-obstacle pairs and self-collision pairs, and
  /// that pair. Positive = free.
  [[nodiscard]] ClosestPair closest(const LinkGeometry& g) const;
  [[nodiscard]] ClosestPair closest(const Joints& q) const;
  /// Value only (the fast path of the planners' validity checks).
  [[nodiscard]] double clearance_m(const Joints& q) const;
  /// The same, placing the capsules in the caller's scratch: a loop over many configurations
  /// saves constructing a LinkGeometry (its frames and capsules initialize) on every call.
  [[nodiscard]] double clearance_m(const Joints& q, LinkGeometry& scratch) const;
  [[nodiscard]] bool in_collision(const Joints& q) const { return !(clearance_m(q) > 0.0); }

  /// The one loop over every self pair (Eq. 6), then every link-obstacle pair (Eq. 5), that the
  /// clearance, the closest pair, the certified motion check and the repulsive potential share.
  /// visit(pair, distance_m) is called for each pair that may lie closer than limit(pair): a pair
  /// whose bounding spheres, or (link-obstacle) squared axis distance, alone prove it at least
  /// kPairSlack_m beyond the limit is skipped, so a caller must ignore distances >= its limit
  /// itself. limit() may tighten as visits go on. The self pairs come first because a folded arm
  /// is often closer to itself than to anything else, and a tight limit early lets the bounding
  /// spheres reject most obstacle pairs before their division.
  /// kLimit = PairLimit::kTightening says the limit falls as the visits go (the clearance, the
  /// closest pair, the certified motion check): then the bounding-sphere test is kept at every
  /// obstacle count.
  template <PairLimit kLimit = PairLimit::kFixed, class Limit, class Visit>
  void for_each_pair(const LinkGeometry& g, Limit&& limit, Visit&& visit) const;
  /// Rounding in the exact distances is far below this, so a skipped pair is never one whose
  /// computed distance would have come out below the limit.
  static constexpr double kPairSlack_m = 1e-9;
  /// From this many obstacles on, a fixed limit's pair loop computes each capsule's distances to
  /// them in one vectorized call, without the bounding-sphere test. collision_fcl_bench compares
  /// the two passes among spheres crowding the arm (one run, portable build): under a fixed 0.3 m
  /// limit, as the repulsive potential's influence distance, the vectorized one is 1.3x faster at
  /// 32 spheres and 3.9x at 128; under a tightening limit it is 1.2x slower, so a tightening limit
  /// never takes it.
  static constexpr std::size_t kWideFrom = 16;

  /// "link 'forearm' and obstacle 2 ('table')" / "links 'upper_arm' and 'wrist'".
  [[nodiscard]] std::string describe(const ClosestPair& pair) const;

 private:
  /// The link-obstacle part of for_each_pair from kWideFrom obstacles on: each capsule's squared
  /// distances to a chunk of spheres from one vectorized call, then the same per-pair test.
  template <class Limit, class Visit>
  void wide_obstacle_pairs(const LinkGeometry& g, Limit& limit, Visit& visit) const;
  /// The link-obstacle pairs of the shapes other than spheres: a bounding-sphere test, then the
  /// exact kernel; half-spaces directly (their distance costs two dot products).
  template <class Limit, class Visit>
  void cell_pairs(const LinkGeometry& g, Limit& limit, Visit& visit) const;

  /// A bounded obstacle other than a sphere, with the sphere that encloses it: one list per
  /// shape, so that the pair loop calls each kernel directly.
  template <class Shape>
  struct Bounded {
    int index;  ///< into obstacles_
    Shape shape;
    Vec3 centre_m;
    double reach_m;
  };
  struct PlaneEntry {
    int index;
    HalfSpace plane;
  };
  template <class Shape, class Limit, class Visit, class Kernel>
  void bounded_pairs(int capsule, const LinkGeometry& g, const std::vector<Bounded<Shape>>& list, Limit& limit,
                     Visit& visit, Kernel&& kernel) const;

  Robot robot_;
  ForwardKinematics fk_;
  std::vector<Obstacle> obstacles_;
  std::vector<Sphere> spheres_;     ///< the sphere obstacles, in order
  std::vector<int> sphere_index_;   ///< spheres_[k] is obstacles_[sphere_index_[k]]
  SphereColumns obstacle_columns_;  ///< spheres_ as columns, for the vectorized pair loop
  std::vector<Bounded<Cuboid>> cuboids_;
  std::vector<Bounded<Cylinder>> cylinders_;
  std::vector<Bounded<Capsule>> capsule_obstacles_;
  std::vector<Bounded<const MeshObstacle*>> meshes_;  ///< owned by obstacles_' MeshShapes
  std::vector<PlaneEntry> planes_;
  std::vector<ModelCapsule> capsules_;
  std::vector<int> obstacle_capsules_;
  std::vector<std::array<int, 2>> self_pairs_;
  std::array<Capsule, kMaxCapsules> static_world_{};  ///< capsules that never move, in the base frame
  std::array<CapsuleBounds, kMaxCapsules> static_bounds_{};
};

namespace detail {
/// True when the points at squared distance axis2_m2 apart cannot come closer than limit_m once
/// reach_m is taken off: sqrt(axis2) - reach >= limit + slack.
[[nodiscard]] inline bool beyond_limit(double axis2_m2, double reach_m, double limit_m) noexcept {
  const double r = limit_m + reach_m + CollisionModel::kPairSlack_m;
  return !(r > 0.0) || axis2_m2 >= r * r;
}
}  // namespace detail

template <class Limit, class Visit>
void CollisionModel::wide_obstacle_pairs(const LinkGeometry& g, Limit& limit, Visit& visit) const {
  constexpr std::size_t kChunk = 32;
  double axis2_m2[kChunk];
  const SphereColumns& s = obstacle_columns_;
  for (const int i : obstacle_capsules_) {
    const Capsule& c = g.capsules[i];
    const CapsuleAxis axis(c, g.bounds[i].axis_m, g.bounds[i].length2_m2);
    for (std::size_t first = 0; first < s.size(); first += kChunk) {
      const std::size_t count = std::min(kChunk, s.size() - first);
      capsule_sphere_axis2_m2(axis, s, first, count, axis2_m2);
      for (std::size_t k = 0; k < count; ++k) {
        const std::size_t o = first + k;
        const PairIndex pair{ClosestPair::Kind::kObstacle, i, sphere_index_[o], -1};
        if (detail::beyond_limit(axis2_m2[k], c.radius_m + s.radius_m[o], limit(pair))) continue;
        visit(pair, std::sqrt(axis2_m2[k]) - c.radius_m - s.radius_m[o]);
      }
    }
  }
}

template <PairLimit kLimit, class Limit, class Visit>
void CollisionModel::for_each_pair(const LinkGeometry& g, Limit&& limit, Visit&& visit) const {
  for (std::size_t k = 0; k < self_pairs_.size(); ++k) {
    const int i = self_pairs_[k][0], j = self_pairs_[k][1];
    const PairIndex pair{ClosestPair::Kind::kSelf, i, j, static_cast<int>(k)};
    const double centres2 = (g.bounds[i].centre_m - g.bounds[j].centre_m).squaredNorm();
    if (detail::beyond_limit(centres2, g.bounds[i].reach_m + g.bounds[j].reach_m, limit(pair))) continue;
    visit(pair, capsule_capsule_distance_m(g.capsules[i], g.capsules[j]));
  }
  if (kLimit == PairLimit::kFixed && spheres_.size() >= kWideFrom) {
    wide_obstacle_pairs(g, limit, visit);
  } else {
    for (const int i : obstacle_capsules_) {
      const Capsule& c = g.capsules[i];
      const CapsuleBounds& b = g.bounds[i];
      for (std::size_t o = 0; o < spheres_.size(); ++o) {
        const Sphere& s = spheres_[o];
        const PairIndex pair{ClosestPair::Kind::kObstacle, i, sphere_index_[o], -1};
        const double lim = limit(pair);
        if (detail::beyond_limit((b.centre_m - s.center_m).squaredNorm(), b.reach_m + s.radius_m, lim)) continue;
        // capsule_sphere_distance_m with the capsule's axis precomputed: the same value.
        const double u = detail::closest_parameter(c.a_m, b.axis_m, b.length2_m2, s.center_m);
        const double axis2 = ((c.a_m + u * b.axis_m) - s.center_m).squaredNorm();
        const double radii = c.radius_m + s.radius_m;
        if (detail::beyond_limit(axis2, radii, lim)) continue;
        visit(pair, std::sqrt(axis2) - c.radius_m - s.radius_m);
      }
    }
  }
  if (!planes_.empty() || !cuboids_.empty() || !cylinders_.empty() || !capsule_obstacles_.empty() || !meshes_.empty()) {
    cell_pairs(g, limit, visit);
  }
}

template <class Shape, class Limit, class Visit, class Kernel>
void CollisionModel::bounded_pairs(int capsule, const LinkGeometry& g, const std::vector<Bounded<Shape>>& list,
                                   Limit& limit, Visit& visit, Kernel&& kernel) const {
  const Capsule& c = g.capsules[capsule];
  const CapsuleBounds& b = g.bounds[capsule];
  for (const Bounded<Shape>& e : list) {
    const PairIndex pair{ClosestPair::Kind::kObstacle, capsule, e.index, -1};
    if (detail::beyond_limit((b.centre_m - e.centre_m).squaredNorm(), b.reach_m + e.reach_m, limit(pair))) continue;
    visit(pair, kernel(c, e.shape).distance_m);
  }
}

template <class Limit, class Visit>
void CollisionModel::cell_pairs(const LinkGeometry& g, Limit& limit, Visit& visit) const {
  for (const int i : obstacle_capsules_) {
    const Capsule& c = g.capsules[i];
    for (const PlaneEntry& p : planes_) {
      const PairIndex pair{ClosestPair::Kind::kObstacle, i, p.index, -1};
      const double sa = (c.a_m - p.plane.point_m).dot(p.plane.normal);
      const double sb = (c.b_m - p.plane.point_m).dot(p.plane.normal);
      visit(pair, std::min(sa, sb) - c.radius_m);  // capsule_half_space_distance's value
    }
    bounded_pairs(i, g, cuboids_, limit, visit, capsule_cuboid_distance);
    bounded_pairs(i, g, cylinders_, limit, visit, capsule_cylinder_distance);
    bounded_pairs(i, g, capsule_obstacles_, limit, visit, capsule_capsule_cell_distance);
    // A mesh prunes its hierarchy against the limit: a value >= the limit means "not closer".
    for (const Bounded<const MeshObstacle*>& e : meshes_) {
      const PairIndex pair{ClosestPair::Kind::kObstacle, i, e.index, -1};
      const double lim = limit(pair);
      const CapsuleBounds& b = g.bounds[i];
      if (detail::beyond_limit((b.centre_m - e.centre_m).squaredNorm(), b.reach_m + e.reach_m, lim)) continue;
      visit(pair, capsule_mesh_distance(c, *e.shape, std::max(lim + kPairSlack_m, 0.0)).distance_m);
    }
  }
}

}  // namespace apfstar
