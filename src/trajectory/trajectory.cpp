// The trajectory value (sampling, evaluation) and the limits and caps around it; the
// parameterization itself is time_parameterization.cpp.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "apfstar/core/error.hpp"
#include "apfstar/trajectory/time_parameterization.hpp"

namespace apfstar {

double trajectory_sample_count(double duration_s, double rate_hz) {
  if (!(duration_s > 0.0)) return 1.0;
  return std::ceil(std::max(0.0, (duration_s - 1e-12) * rate_hz)) + 1.0;
}

void check_trajectory_samples(double duration_s, double rate_hz, bool at_least) {
  const double n = trajectory_sample_count(duration_s, rate_hz);
  if (n <= kMaxTrajectorySamples) return;
  std::ostringstream m;
  m.precision(3);
  m << "the trajectory would have " << (at_least ? "at least " : "") << n << " samples (" << duration_s << " s at "
    << rate_hz << " Hz), more than the limit of " << static_cast<long long>(kMaxTrajectorySamples)
    << ": raise the speed scale (--speed) or lower the sample rate (--rate-hz)";
  throw InputError(m.str());
}

double min_duration_s(const JointLimits& limits, const Joints& from, const Joints& to) {
  double t = 0.0;
  for (int j = 0; j < kDof; ++j) {
    const double d = std::fabs(to[j] - from[j]), v = limits.velocity_rad_s[j], a = limits.acceleration_rad_s2[j];
    if (!(d > 0.0) || !(v > 0.0) || !(a > 0.0)) continue;
    // Rest to rest: a triangle (2 sqrt(d / a)) when the speed limit is not reached, else a trapezoid.
    t = std::max(t, d <= v * v / a ? 2.0 * std::sqrt(d / a) : d / v + v / a);
  }
  return t;
}

JointLimits joint_limits(const Robot& robot, double speed_scale) {
  if (!(speed_scale > 0.0 && speed_scale <= 1.0)) {
    throw std::invalid_argument("joint_limits: the speed scale must be in (0, 1]");
  }
  JointLimits l;
  for (int j = 0; j < kDof; ++j) {
    l.velocity_rad_s[j] = robot.joints[static_cast<std::size_t>(j)].max_velocity_rad_s * speed_scale;
    l.acceleration_rad_s2[j] =
        robot.joints[static_cast<std::size_t>(j)].max_acceleration_rad_s2 * speed_scale * speed_scale;
  }
  return l;
}

Trajectory::Trajectory(BlendedPath path, std::vector<Knot> knots) : path_(std::move(path)), knots_(std::move(knots)) {}

TrajectoryState Trajectory::at(double t_s) const {
  TrajectoryState st;
  st.time_s = t_s;
  if (knots_.empty()) return st;
  if (!(t_s < duration_s())) {
    st.position_rad = path_.position(path_.length());
    return st;
  }
  const double t = std::max(0.0, t_s);
  auto it = std::upper_bound(knots_.begin(), knots_.end(), t, [](double v, const Knot& k) { return v < k.t; });
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - knots_.begin()) - 1));
  const Knot& k = knots_[i];
  const Knot& next = knots_[std::min(i + 1, knots_.size() - 1)];
  const double tau = t - k.t;
  const double sdot = std::max(0.0, k.sdot + k.u * tau);
  const double s = std::clamp(k.s + k.sdot * tau + 0.5 * k.u * tau * tau, k.s, next.s);
  const PathPiece& p = path_.pieces()[static_cast<std::size_t>(k.piece)];
  const double local = std::clamp(s - p.s0, 0.0, p.length);
  const Joints d1 = p.tangent(local);
  st.position_rad = p.position(local);
  st.velocity_rad_s = sdot > 0.0 ? Joints(d1 * sdot) : Joints::Zero();  // no negative zeros at rest
  st.acceleration_rad_s2 = d1 * k.u + p.curvature(local) * (sdot * sdot);
  return st;
}

std::vector<TrajectoryState> Trajectory::sample(double rate_hz) const {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("Trajectory::sample: the rate must be positive");
  const double T = duration_s();
  check_trajectory_samples(T, rate_hz);
  std::vector<TrajectoryState> out;
  out.reserve(static_cast<std::size_t>(trajectory_sample_count(T, rate_hz)));
  for (std::int64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    if (!(t < T - 1e-12) && k > 0) break;
    if (!(t < T) && k == 0) break;
    out.push_back(at(t));
  }
  out.push_back(at(T));
  out.back().time_s = T;
  return out;
}

}  // namespace apfstar
