// The collision model of the paper's Eqs. (3)-(6): obstacles as spheres, links as capsules.
// The one place that turns a configuration into link geometry for distance queries.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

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

/// The robot's capsules in the base frame at one configuration.
struct LinkGeometry {
  FrameSet frames;
  std::array<Capsule, kMaxCapsules> capsules;
};

/// What a clearance value refers to.
struct ClosestPair {
  enum class Kind { kNone, kObstacle, kSelf };
  Kind kind = Kind::kNone;
  int capsule = -1;  ///< index into CollisionModel::capsules()
  int other = -1;    ///< obstacle index (kObstacle) or capsule index (kSelf)
  double distance_m = std::numeric_limits<double>::infinity();  ///< signed surface distance
  Vec3 on_capsule_m = Vec3::Zero();  ///< closest point of the capsule's axis
  Vec3 on_other_m = Vec3::Zero();    ///< sphere centre or the other capsule's axis point
};

/// A named capsule of the model: where it is fixed and which joints move it.
struct ModelCapsule {
  LinkCapsule link;
  bool moving = true;  ///< false for the base column (frame 0)
  /// motion_bound_m[j]: an upper bound, valid in every configuration, of how far any point of the
  /// capsule moves per radian of joint j (its largest possible distance to joint j's axis).
  std::array<double, kDof> motion_bound_m{};
};

class CollisionModel {
 public:
  /// Robot capsules + its base column + the optional tool, and the obstacle spheres.
  CollisionModel(const Robot& robot, std::vector<Sphere> obstacles,
                 std::optional<ToolCapsule> tool = std::nullopt);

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
  [[nodiscard]] bool in_collision(const Joints& q) const { return !(clearance_m(q) > 0.0); }

  /// "link 'forearm' and obstacle 2" / "links 'upper_arm' and 'wrist'".
  [[nodiscard]] std::string describe(const ClosestPair& pair) const;

 private:
  Robot robot_;
  ForwardKinematics fk_;
  std::vector<Sphere> obstacles_;
  std::vector<ModelCapsule> capsules_;
  std::vector<int> obstacle_capsules_;
  std::vector<std::array<int, 2>> self_pairs_;
  std::array<Capsule, kMaxCapsules> static_world_{};  ///< capsules that never move, in the base frame
};

}  // namespace apfstar
