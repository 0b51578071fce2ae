#include "apfstar/planning/potential.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <variant>

#include "apfstar/geometry/distance.hpp"
#include "apfstar/kinematics/jacobian.hpp"

namespace apfstar {
namespace {

/// 1/2 k_r (1/d - 1/d_o)^2 and its derivative in d, for 0 < d <= d_o (Eqs. 9, 20).
struct Repulsion {
  double value;
  double slope;  ///< d value / d d  (negative: the potential grows as d shrinks)
};

Repulsion repulsion(double d, const FieldSettings& p) {
  const double dd = std::max(d, kMinRepulsionDistance_m);
  const double excess = 1.0 / dd - 1.0 / p.influence_m;
  return {0.5 * p.k_repulsive * excess * excess, -p.k_repulsive * excess / (dd * dd)};
}

/// J_p^T u for a point fixed on frame `link`: sum over joints i < link of
/// (z_i x (p - o_i)) . u = z_i . ((p - o_i) x u), with z_i, o_i joint i's axis (for DH, z and
/// origin of frame i). Adds scale times it to `out`.
void add_point_gradient(const ForwardKinematics& fk, const FrameSet& frames, int link, const Vec3& point_m,
                        const Vec3& u, double scale, Joints& out) {
  for (int i = 0; i < link && i < kDof; ++i) {
    const JointAxis a = fk.joint_axis(frames, i);
    out[i] += scale * a.direction.dot((point_m - a.point_m).cross(u));
  }
}

/// What the paper's centre distance adds to a surface distance: the sphere's radius (a shape
/// with no centre adds nothing; it keeps its surface distance).
double centre_offset_m(const ObstacleShape& shape) {
  const Sphere* sphere = std::get_if<Sphere>(&shape);
  return sphere ? sphere->radius_m : 0.0;
}

}  // namespace

// ---- Classical field (Eqs. 7-14) ----------------------------------------------------------

CartesianPotential::CartesianPotential(std::vector<Obstacle> obstacles, const Vec3& target_m,
                                       const FieldSettings& params)
    : obstacles_(std::move(obstacles)), target_m_(target_m), params_(params) {}

double CartesianPotential::value(const Vec3& x) const {
  double u = 0.5 * params_.k_attractive * (x - target_m_).squaredNorm();  // Eq. (7)
  const Capsule point{x, x, 0.0};
  for (const Obstacle& o : obstacles_) {  // Eqs. (8)-(9)
    const double d = capsule_obstacle_distance(point, o.shape).distance_m +
                     (params_.surface_distances ? 0.0 : centre_offset_m(o.shape));
    if (d <= params_.influence_m) u += repulsion(d, params_).value;
  }
  return u;
}

Vec3 CartesianPotential::force(const Vec3& x) const {
  Vec3 f = params_.k_attractive * (target_m_ - x);  // Eq. (11), pointing at the target
  const Capsule point{x, x, 0.0};
  for (const Obstacle& o : obstacles_) {  // Eqs. (12)-(13)
    // For a sphere, d = |x - c| - r and grad d = (x - c) / |x - c|; for the other shapes the
    // outward normal at the nearest surface point is grad d (cell_distance.hpp).
    const CellDistance cd = capsule_obstacle_distance(point, o.shape);
    const double d = cd.distance_m + (params_.surface_distances ? 0.0 : centre_offset_m(o.shape));
    if (d > params_.influence_m) continue;
    f -= repulsion(d, params_).slope * cd.normal;  // k_r (1/d - 1/d_o) / d^2 * grad d
  }
  return f;  // Eq. (14)
}

// ---- Modified field (Eqs. 18-21) ----------------------------------------------------------

JointPotential::JointPotential(const CollisionModel& model, const Joints& goal, const Vec3& goal_position_m,
                               const FieldSettings& params)
    : model_(&model), goal_(goal), goal_position_m_(goal_position_m), params_(params) {}

double JointPotential::value(const Joints& q) const { return evaluate<false>(q, nullptr); }

double JointPotential::value_and_gradient(const Joints& q, Joints& gradient) const {
  return evaluate<true>(q, &gradient);
}

template <bool kWithGradient>
double JointPotential::evaluate(const Joints& q, Joints* gradient) const {
  const FieldSettings& p = params_;
  LinkGeometry g;
  model_->geometry(q, g);
  const FrameSet& frames = g.frames;
  const Vec3 e = frames[kDof].origin_m - goal_position_m_;  // X(q) - X_t, Eq. (19)
  const Joints dq = q - goal_;
  const double e2 = e.squaredNorm();
  const double u_att = 0.5 * p.k_attractive * e2 + 0.5 * p.k_joint * dq.squaredNorm();  // Eq. (18)

  // Safe-distance factor rho = |e|^n and the sum of the pair terms (Eq. 20).
  const double e_norm = std::sqrt(e2);
  const double n = p.safe_distance_power;
  const double rho = n == 2.0 ? e2 : std::pow(e_norm, n);
  double pair_sum = 0.0;
  Joints pair_grad = Joints::Zero();  // sum of the pair terms' gradients (without rho)

  const auto& caps = model_->capsules();
  // The pair terms of Eq. (20): pairs beyond d_o are rejected by the pair loop's bound or its
  // cheap distance; only a pair inside d_o pays for its closest points. A static shape (obstacle,
  // base column) gets no gradient.
  // With repel_links off the obstacles repel the flange point only (below), not the capsules.
  const auto limit = [&](const PairIndex& pair) {
    const bool off = pair.kind == ClosestPair::Kind::kSelf ? !p.repel_self : !p.repel_links;
    return off ? -std::numeric_limits<double>::infinity() : p.influence_m;
  };
  // Centre distances (the paper's Eq. 21) add the radii to the surface distance: the capsule's
  // (to its axis) and the sphere's (to its centre); the gradient is the same.
  const auto centre_offset = [&](const PairIndex& pair) {
    if (p.surface_distances) return 0.0;
    const double own = g.capsules[pair.capsule].radius_m;
    return pair.kind == ClosestPair::Kind::kSelf
               ? own + g.capsules[pair.other].radius_m
               : own + centre_offset_m(model_->obstacles()[static_cast<std::size_t>(pair.other)].shape);
  };
  model_->for_each_pair(g, limit, [&](const PairIndex& pair, double surface_d) {
    if (surface_d > p.influence_m || !(limit(pair) > 0.0)) return;
    const double d = surface_d + centre_offset(pair);
    if (d > p.influence_m) return;
    const Repulsion r = repulsion(d, p);
    pair_sum += r.value;
    if constexpr (kWithGradient) {
      const bool obstacle = pair.kind == ClosestPair::Kind::kObstacle;
      const Capsule& c1 = g.capsules[pair.capsule];
      // The distance's gradient in the capsule's axis point: the obstacle's outward normal there
      // (the direction that moves the link out; cell_distance.hpp), or across two capsules.
      Vec3 on_first, on_second, unit;
      if (obstacle) {
        const CellDistance cd = model_->obstacle_distance(c1, pair.other);
        on_first = cd.on_first_m;
        on_second = cd.on_second_m;
        unit = cd.normal;
      } else {
        const SurfaceDistance sd = capsule_capsule_distance(c1, g.capsules[pair.other]);
        const Vec3 w = sd.on_first_m - sd.on_second_m;
        const double wn = w.norm();
        if (!(wn > 0.0)) return;
        on_first = sd.on_first_m;
        on_second = sd.on_second_m;
        unit = w / wn;
      }
      const ModelCapsule& m1 = caps[pair.capsule];
      if (m1.moving)
        add_point_gradient(model_->kinematics(), frames, m1.link.frame, on_first, unit, r.slope, pair_grad);
      if (!obstacle && caps[pair.other].moving) {
        add_point_gradient(model_->kinematics(), frames, caps[pair.other].link.frame, on_second, unit, -r.slope,
                           pair_grad);
      }
    }
  });
  if (!p.repel_links) {  // Eqs. (20)-(21) as printed: the obstacles repel the flange point X(q)
    const Vec3& x = frames[kDof].origin_m;
    const Capsule point{x, x, 0.0};
    for (const Obstacle& o : model_->obstacles()) {
      const CellDistance cd = capsule_obstacle_distance(point, o.shape);
      const double d = cd.distance_m + (p.surface_distances ? 0.0 : centre_offset_m(o.shape));
      if (d > p.influence_m) continue;
      const Repulsion r = repulsion(d, p);
      pair_sum += r.value;
      if constexpr (kWithGradient) {
        add_point_gradient(model_->kinematics(), frames, kDof, x, cd.normal, r.slope, pair_grad);
      }
    }
  }
  const double u = u_att + rho * pair_sum;

  if constexpr (kWithGradient) {
    // J_ee^T e, the flange's position Jacobian transposed times the error.
    Joints jte = Joints::Zero();
    add_point_gradient(model_->kinematics(), frames, kDof, frames[kDof].origin_m, e, 1.0, jte);
    // grad rho = n |e|^(n-2) J_ee^T e (zero at e = 0 for n > 1; n <= 1 has no gradient there).
    double rho_slope = 0.0;
    if (n == 2.0) {
      rho_slope = 2.0;
    } else if (e_norm > 0.0) {
      rho_slope = n * std::pow(e_norm, n - 2.0);
    }
    *gradient = p.k_attractive * jte + p.k_joint * dq + rho * pair_grad + (pair_sum * rho_slope) * jte;
  }
  return u;
}

template double JointPotential::evaluate<true>(const Joints&, Joints*) const;
template double JointPotential::evaluate<false>(const Joints&, Joints*) const;

}  // namespace apfstar
