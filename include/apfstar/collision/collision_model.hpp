// The collision model of the paper's Eqs. (3)-(6): obstacles as spheres, links as capsules.
// The one place that turns a configuration into link geometry for distance queries.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "apfstar/geometry/distance.hpp"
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
  Vec3 on_other_m = Vec3::Zero();                               ///< sphere centre or the other capsule's axis point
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
  /// Robot capsules + its base column + the optional tool, and the obstacle spheres.
  CollisionModel(const Robot& robot, std::vector<Sphere> obstacles, std::optional<ToolCapsule> tool = std::nullopt);

  [[nodiscard]] const Robot& robot() const { return robot_; }
  [[nodiscard]] const ForwardKinematics& kinematics() const { return fk_; }
  [[nodiscard]] const std::vector<Sphere>& obstacles() const { return obstacles_; }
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

  /// "link 'forearm' and obstacle 2" / "links 'upper_arm' and 'wrist'".
  [[nodiscard]] std::string describe(const ClosestPair& pair) const;

 private:
  /// The link-obstacle part of for_each_pair from kWideFrom obstacles on: each capsule's squared
  /// distances to a chunk of spheres from one vectorized call, then the same per-pair test.
  template <class Limit, class Visit>
  void wide_obstacle_pairs(const LinkGeometry& g, Limit& limit, Visit& visit) const;

  Robot robot_;
  ForwardKinematics fk_;
  std::vector<Sphere> obstacles_;
  SphereColumns obstacle_columns_;  ///< the same spheres as columns, for the vectorized pair loop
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
        const PairIndex pair{ClosestPair::Kind::kObstacle, i, static_cast<int>(o), -1};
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
  if (kLimit == PairLimit::kFixed && obstacles_.size() >= kWideFrom) {
    wide_obstacle_pairs(g, limit, visit);
  } else {
    for (const int i : obstacle_capsules_) {
      const Capsule& c = g.capsules[i];
      const CapsuleBounds& b = g.bounds[i];
      for (std::size_t o = 0; o < obstacles_.size(); ++o) {
        const Sphere& s = obstacles_[o];
        const PairIndex pair{ClosestPair::Kind::kObstacle, i, static_cast<int>(o), -1};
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
}

}  // namespace apfstar
