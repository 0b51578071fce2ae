#include "apfstar/kinematics/inverse_numeric.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "apfstar/kinematics/jacobian.hpp"

namespace apfstar {
namespace {

/// log(R) as a rotation vector (axis * angle), accurate for small angles (via the quaternion).
Vec3 rotation_log(const Mat3& r) {
  Eigen::Quaterniond quat(r);
  if (quat.w() < 0) quat.coeffs() = -quat.coeffs();
  const Vec3 v = quat.vec();
  const double n = v.norm();
  if (n < 1e-300) return 2.0 * v;
  return (2.0 * std::atan2(n, quat.w()) / n) * v;
}

using Vec6 = Eigen::Matrix<double, 6, 1>;

constexpr double kNullSettled = 1e-9;  // rad: the null-space step counted as finished
constexpr double kMaxJointStep = 0.3;  // rad: norm of one step
constexpr double kMinDamping = 1e-12, kMaxDamping = 1e2;

struct Solver {
  const NumericIkSettings& settings;
  const Frame& target;
  ForwardKinematics fk;
  Joints lo, hi;
  FrameSet frames;

  Joints clamp(const Joints& q) const { return q.cwiseMax(lo).cwiseMin(hi); }

  /// Task error at q (and leaves q's frames in `frames`): 3 or 6 rows.
  Vec6 error(const Joints& q) {
    fk.frames(q, frames);
    Vec6 e = Vec6::Zero();
    e.head<3>() = target.origin_m - frames[kDof].origin_m;
    if (!settings.position_only) {
      e.tail<3>() = rotation_log(target.rotation * frames[kDof].rotation.transpose());
    }
    return e;
  }

  bool converged(const Vec6& e) const {
    return e.head<3>().norm() <= settings.position_tolerance_m &&
           (settings.position_only || e.tail<3>().norm() <= settings.orientation_tolerance_rad);
  }

  /// The damped least-squares step for error e with the Jacobian of `frames` at q. Joints on a
  /// limit whose step would push through it are taken out (their column zeroed) and the step
  /// recomputed, so that the others do the work instead of the clamp undoing it.
  Joints step(const Joints& q, const Vec6& e_in, double lambda) const {
    Jacobian6 j = flange_jacobian(fk, frames);
    Vec6 e = e_in;
    const double n = e.norm();
    if (n > settings.max_error_step) e *= settings.max_error_step / n;
    const auto solve = [&](const Jacobian6& jac) -> Joints {
      if (settings.position_only) {
        const PositionJacobian jp = jac.topRows<3>();
        const Mat3 a = jp * jp.transpose() + lambda * lambda * Mat3::Identity();
        return jp.transpose() * a.ldlt().solve(Vec3(e.head<3>()));
      }
      const Eigen::Matrix<double, 6, 6> a =
          jac * jac.transpose() + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity();
      return jac.transpose() * a.ldlt().solve(e);
    };
    Joints dq = solve(j);
    bool blocked = false;
    for (int i = 0; i < kDof; ++i) {
      if ((q[i] <= lo[i] && dq[i] < 0) || (q[i] >= hi[i] && dq[i] > 0)) {
        j.col(i).setZero();
        blocked = true;
      }
    }
    if (blocked) dq = solve(j);
    const double s = dq.norm();
    if (s > kMaxJointStep) dq *= kMaxJointStep / s;
    return dq;
  }

  /// Position-only: gain * (I - J+ J)(seed - q) with the exact pseudo-inverse, for `frames`;
  /// zero where J J^T is near singular. Components pushing into a limit are dropped.
  Joints null_space_pull(const Joints& q, const Joints& seed) const {
    Joints pull = Joints::Zero();
    if (settings.null_space_gain <= 0) return pull;
    const PositionJacobian jp = flange_jacobian(fk, frames).topRows<3>();
    const Eigen::LDLT<Mat3> exact(jp * jp.transpose());
    if (exact.info() != Eigen::Success || exact.vectorD().minCoeff() < 1e-8) return pull;
    const Joints toward = settings.null_space_gain * (seed - q);
    pull = toward - jp.transpose() * exact.solve(jp * toward);
    for (int i = 0; i < kDof; ++i) {
      if ((q[i] <= lo[i] && pull[i] < 0) || (q[i] >= hi[i] && pull[i] > 0)) pull[i] = 0;
    }
    return pull;
  }
};

}  // namespace

std::optional<Joints> solve_numeric(const Robot& robot, const Frame& target, const Joints& seed,
                                    const NumericIkSettings& settings) {
  if (!seed.allFinite() || !target.origin_m.allFinite() || !target.rotation.allFinite()) {
    return std::nullopt;
  }
  Solver s{settings, target, ForwardKinematics(robot), robot.lower_limits(), robot.upper_limits(), {}};
  Joints q = s.clamp(seed);
  Vec6 e = s.error(q);
  double lambda = std::clamp(settings.damping, kMinDamping, kMaxDamping);
  std::optional<Joints> last_reached;  // position-only: the latest iterate on the target
  for (int it = 0; it < settings.max_iterations; ++it) {
    if (s.converged(e)) {
      if (!settings.position_only) return q;
      // On the target: move along the self-motion toward the seed, then re-correct.
      last_reached = q;
      const Joints pull = s.null_space_pull(q, seed);
      if (pull.norm() < kNullSettled) return q;
      q = s.clamp(q + pull);
      e = s.error(q);
      continue;
    }
    // Levenberg-Marquardt: accept a step only when it reduces the error, adapting lambda.
    const Joints trial = s.clamp(q + s.step(q, e, lambda));
    const FrameSet at_q = s.frames;
    const Vec6 e_trial = s.error(trial);
    if (e_trial.squaredNorm() < e.squaredNorm()) {
      q = trial;
      e = e_trial;
      lambda = std::max(lambda / 3.0, kMinDamping);
    } else {
      s.frames = at_q;
      lambda = std::min(lambda * 4.0, kMaxDamping);
    }
  }
  if (s.converged(e)) return q;
  return last_reached;
}

}  // namespace apfstar
