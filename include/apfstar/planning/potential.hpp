// Potential fields of the paper, with their analytic gradients.
//
// CartesianPotential: the classical field on the end effector (Eqs. 7-14), a function of the
// flange position X in the base frame.
//
// JointPotential: the modified field in joint space (Eqs. 18-21):
//   U(q)     = U_att(q) + U_rep(q)
//   U_att(q) = 1/2 k_a |X(q) - X_t|^2 + 1/2 k_j sum_i (q_i - q_t,i)^2                  (Eq. 18)
//   U_rep(q) = |X(q) - X_t|^n * sum over pairs with d <= d_o of 1/2 k_r (1/d - 1/d_o)^2 (Eq. 20)
// with n = safe_distance_power (the safe-distance factor).
//
// Departures from the paper, on purpose (docs/planners.md):
// - Distances are SURFACE distances: d = |p - c| - r_link - r_obstacle for a link capsule and a
//   sphere, through the capsule's closest axis point p (and |X - c| - r for the classical field's
//   end-effector point). The paper measures from the obstacle's centre, so with d_o = 0.15 m and
//   radii 0.10-0.13 m its repulsion reaches only 0.02-0.05 m beyond the surface
//   (known-issues.md); measured from the surface, d_o means what it says for every radius.
// - The modified repulsion acts on EVERY link capsule (each pair capsule x obstacle within d_o
//   is one term of the sum), not only on the end effector: the links are what collide.
//   Optionally the robot's self-collision pairs repel too (FieldSettings::repel_self), with the
//   same form and range.
// - The paper's Eq. (11) and its update q_{i+1} = q_i - lambda F have opposite signs (as printed
//   the update climbs); the planners descend the potential, -grad U.
//
// Gradients (envelope theorem: at the closest axis point p* the derivative of the minimum over
// the segment's points is the derivative at fixed p*):
//   grad d           = J_p(p*)^T u,  u = (p* - c) / |p* - c|  (for a self pair, (J_p1 - J_p2)^T u)
//   grad |X - X_t|^n = n |X - X_t|^(n-2) J_ee^T (X - X_t)
// where J_p is kinematics' point_jacobian of the point on the capsule's link and J_ee that of
// the flange. Hot path: no allocation, no virtual call.
#pragma once

#include <vector>

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/planning/settings.hpp"

namespace apfstar {

/// Distances below this are treated as this (the fields are only evaluated at certified,
/// collision-free configurations; this keeps them finite if they are not).
inline constexpr double kMinRepulsionDistance_m = 1e-9;

/// Eqs. (7)-(14): the classical field on one point (the end effector), Cartesian space.
class CartesianPotential {
 public:
  /// Keeps its own copy of the obstacles.
  CartesianPotential(std::vector<Obstacle> obstacles, const Vec3& target_m, const FieldSettings& params);

  /// U(X) of Eq. (10).
  [[nodiscard]] double value(const Vec3& x_m) const;
  /// F(X) = -grad U(X) of Eqs. (11)-(14), in the base frame.
  [[nodiscard]] Vec3 force(const Vec3& x_m) const;

 private:
  std::vector<Obstacle> obstacles_;
  Vec3 target_m_;
  FieldSettings params_;
};

/// Eqs. (18)-(21): the modified field in joint space, over all link capsules.
class JointPotential {
 public:
  /// Keeps a reference to `model`, which must outlive it.
  JointPotential(const CollisionModel& model, const Joints& goal, const Vec3& goal_position_m,
                 const FieldSettings& params);

  [[nodiscard]] double value(const Joints& q) const;
  /// U(q), and dU/dq written to `gradient`.
  double value_and_gradient(const Joints& q, Joints& gradient) const;

  [[nodiscard]] const FieldSettings& params() const { return params_; }
  [[nodiscard]] const Joints& goal() const { return goal_; }

 private:
  template <bool kWithGradient>
  double evaluate(const Joints& q, Joints* gradient) const;

  const CollisionModel* model_;
  Joints goal_;
  Vec3 goal_position_m_;
  FieldSettings params_;
};

}  // namespace apfstar
