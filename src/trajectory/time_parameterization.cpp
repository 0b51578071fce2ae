#include "apfstar/trajectory/time_parameterization.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "apfstar/core/error.hpp"

namespace apfstar {
namespace {

constexpr double kLimitMargin = 1e-6;  // limits are applied at (1 - kLimitMargin) of their value
constexpr double kInf = std::numeric_limits<double>::infinity();

/// a_u u + b_x x <= c, over the unknowns (x = x_i, u) of one grid interval.
struct Halfplane {
  double a_u = 0.0;
  double b_x = 0.0;
  double c = 0.0;
};

/// The range of f = p cos(phi) + q sin(phi) over [lo, hi], hi - lo < pi, from cos and sin at
/// both ends: the ends' values, or the amplitude where f' changes sign inside.
std::pair<double, double> sinusoid_range(double p, double q, double cl, double sl, double ch, double sh) {
  const double a = p * cl + q * sl, b = p * ch + q * sh;
  double mn = std::min(a, b), mx = std::max(a, b);
  const double da = -p * sl + q * cl, db = -p * sh + q * ch;
  if (da > 0.0 && db < 0.0) mx = std::hypot(p, q);
  if (da < 0.0 && db > 0.0) mn = -std::hypot(p, q);
  return {mn, mx};
}

/// Bounds over one arc interval of q'_j (p) and q''_j (c), and the speed limit's x.
struct ArcBounds {
  std::array<double, kDof> plo{}, phi{}, clo{}, chi{};
  double x_velocity = kInf;
};

struct Interval {
  double s0 = 0.0;
  double ds = 0.0;
  int piece = 0;
  int arc = -1;  // index of its ArcBounds, or -1 for a line
  bool line = false;
  double line_u = 0.0;  // lines: the path acceleration limit U (|u| <= U)
  double line_x = 0.0;  // lines: the path speed limit V^2 (x <= V^2)
};

/// The feasible u at x: [lo, hi], and whether the constraints without u hold.
struct URange {
  double lo = -kInf, hi = kInf;
  double lo_slope = 0.0, hi_slope = 0.0;  // d/dx of the active bounds
  bool direct_ok = true;
};

URange u_range(std::span<const Halfplane> hs, double x) {
  URange r;
  for (const Halfplane& h : hs) {
    const double rest = h.c - h.b_x * x;
    if (h.a_u > 0.0) {
      const double v = rest / h.a_u;
      if (v < r.hi) {
        r.hi = v;
        r.hi_slope = -h.b_x / h.a_u;
      }
    } else if (h.a_u < 0.0) {
      const double v = rest / h.a_u;
      if (v > r.lo) {
        r.lo = v;
        r.lo_slope = -h.b_x / h.a_u;
      }
    } else if (rest < -1e-12 * std::max(1.0, std::fabs(h.c))) {
      r.direct_ok = false;
    }
  }
  return r;
}

constexpr std::size_t kMaxHalfplanes = 6 * kDof * 2 + 4;

/// Interval i's constraints on (x_i, u), with x_{i+1} = x_i + 2 ds u kept in [0, x_next_max].
std::size_t constraints(const Interval& in, const std::vector<ArcBounds>& arcs, const Joints& amax, double x_next_max,
                        std::array<Halfplane, kMaxHalfplanes>& out) {
  std::size_t n = 0;
  const double two_ds = 2.0 * in.ds;
  if (in.line) {
    out[n++] = {1.0, 0.0, in.line_u};
    out[n++] = {-1.0, 0.0, in.line_u};
    out[n++] = {0.0, 1.0, in.line_x};
    out[n++] = {two_ds, 1.0, in.line_x};
  } else {
    const ArcBounds& b = arcs[static_cast<std::size_t>(in.arc)];
    out[n++] = {0.0, 1.0, b.x_velocity};
    out[n++] = {two_ds, 1.0, b.x_velocity};
    for (int j = 0; j < kDof; ++j) {
      const double clo = b.clo[static_cast<std::size_t>(j)], chi = b.chi[static_cast<std::size_t>(j)];
      for (const double P : {b.plo[static_cast<std::size_t>(j)], b.phi[static_cast<std::size_t>(j)]}) {
        out[n++] = {P, chi, amax[j]};
        out[n++] = {P + two_ds * chi, chi, amax[j]};
        out[n++] = {-P, -clo, amax[j]};
        out[n++] = {-P - two_ds * clo, -clo, amax[j]};
      }
    }
  }
  out[n++] = {0.0, -1.0, 0.0};      // x_i >= 0
  out[n++] = {-two_ds, -1.0, 0.0};  // x_{i+1} >= 0
  out[n++] = {two_ds, 1.0, x_next_max};
  return n;
}

/// The largest x >= 0 for which some u satisfies every half-plane (0 when only x = 0 does). The
/// gap g(x) = hi(x) - lo(x) is concave and piecewise linear with g(0) >= 0, so Newton's method
/// from an upper bound moves monotonically down to its root; bisection guards against rounding.
double max_x(std::span<const Halfplane> hs) {
  double x = kInf;
  for (const Halfplane& h : hs) {
    if (h.a_u == 0.0 && h.b_x > 0.0) x = std::min(x, h.c / h.b_x);
  }
  if (!std::isfinite(x)) x = 1e6;
  x = std::max(0.0, x);
  auto feasible = [&](double v) {
    const URange r = u_range(hs, v);
    return r.direct_ok && r.lo <= r.hi;
  };
  for (int it = 0; it < 60; ++it) {
    const URange r = u_range(hs, x);
    const double g = r.hi - r.lo;
    // Feasible up to rounding (the limits' 1e-6 margin covers it).
    if (r.direct_ok && g >= -1e-12 * (1.0 + std::fabs(r.hi) + std::fabs(r.lo))) return x;
    const double slope = r.hi_slope - r.lo_slope;
    if (!r.direct_ok || !(slope < 0.0) || !std::isfinite(g)) break;
    const double next = x - g / slope;
    if (!(next < x)) break;
    if (next <= 0.0) return feasible(0.0) ? 0.0 : 0.0;
    x = next;
  }
  // Bisection on [0, x] (rounding or a direct constraint got in Newton's way).
  double lo = 0.0, hi = x;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

Trajectory time_parameterize(const BlendedPath& path, const JointLimits& limits, const TimingSettings& settings) {
  const double h = std::max(settings.grid_step_rad, 1e-6);
  const double arc_step = std::clamp(settings.grid_arc_angle_rad, 1e-4, 0.5 * kPi);  // < pi: sinusoid_range
  const Joints vmax = limits.velocity_rad_s * (1.0 - kLimitMargin);
  const Joints amax = limits.acceleration_rad_s2 * (1.0 - kLimitMargin);
  for (int j = 0; j < kDof; ++j) {
    if (!(vmax[j] > 0.0) || !(amax[j] > 0.0)) throw std::invalid_argument("time_parameterize: limits must be positive");
  }

  // The grid, with each arc interval's bounds of q' and q''. A line needs one interval: its
  // constraints do not depend on x, so the controllable sets at its ends are exact and the motion
  // between them is bang-bang (the knots below). Its size is counted first (as a double: it must
  // not overflow) and refused past the cap before anything is allocated.
  const auto& pieces = path.pieces();
  auto intervals_of = [&](const PathPiece& p) {
    if (!(p.length > 0.0)) return 0.0;
    if (p.kind != PathPiece::Kind::kArc) return 1.0;
    return std::max({1.0, std::ceil(p.length / h), std::ceil(p.angle() / arc_step)});
  };
  double grid = 0.0;
  for (const PathPiece& p : pieces) grid += intervals_of(p);
  if (grid > kMaxTrajectoryGridIntervals) {
    std::ostringstream m;
    m.precision(3);
    m << "the trajectory's grid would have " << grid << " intervals, more than the limit of "
      << static_cast<long long>(kMaxTrajectoryGridIntervals)
      << ": lower the blend deviation (blend_deviation_deg) or give a shorter path";
    throw InputError(m.str());
  }
  std::vector<Interval> intervals;
  std::vector<ArcBounds> arcs;
  intervals.reserve(static_cast<std::size_t>(grid));
  for (std::size_t pi = 0; pi < pieces.size(); ++pi) {
    const PathPiece& p = pieces[pi];
    if (!(p.length > 0.0)) continue;
    const bool arc = p.kind == PathPiece::Kind::kArc;
    const int n = static_cast<int>(intervals_of(p));
    double c0 = 1.0, s0 = 0.0;  // cos and sin of the interval's start angle (arcs)
    for (int k = 0; k < n; ++k) {
      Interval in;
      in.s0 = p.s0 + p.length * k / n;
      const double s1 = k + 1 == n ? p.s0 + p.length : p.s0 + p.length * (k + 1) / n;
      in.ds = s1 - in.s0;
      in.piece = static_cast<int>(pi);
      if (!arc) {
        double V = kInf, U = kInf;
        for (int j = 0; j < kDof; ++j) {
          const double d = std::fabs(p.direction[j]);
          if (d > 0.0) {
            V = std::min(V, (vmax[j] / d) * (vmax[j] / d));
            U = std::min(U, amax[j] / d);
          }
        }
        in.line = true;
        in.line_u = U;
        in.line_x = V;
      } else {
        const double r = p.radius;
        const double phi1 = (s1 - p.s0) / r;
        const double c1 = std::cos(phi1), s1n = std::sin(phi1);
        ArcBounds b;
        for (int j = 0; j < kDof; ++j) {
          const auto jj = static_cast<std::size_t>(j);
          const double xj = p.x_axis[j], yj = p.y_axis[j];
          // q'_j = -x_j sin + y_j cos; q''_j = -(x_j cos + y_j sin) / r.
          std::tie(b.plo[jj], b.phi[jj]) = sinusoid_range(yj, -xj, c0, s0, c1, s1n);
          std::tie(b.clo[jj], b.chi[jj]) = sinusoid_range(-xj / r, -yj / r, c0, s0, c1, s1n);
          const double pm = std::max(std::fabs(b.plo[jj]), std::fabs(b.phi[jj]));
          if (pm > 0.0) b.x_velocity = std::min(b.x_velocity, (vmax[j] / pm) * (vmax[j] / pm));
        }
        in.arc = static_cast<int>(arcs.size());
        arcs.push_back(b);
        c0 = c1;
        s0 = s1n;
      }
      intervals.push_back(in);
    }
  }

  std::vector<Trajectory::Knot> knots;
  if (intervals.empty()) {
    Trajectory::Knot k;
    knots.push_back(k);
    return Trajectory(path, std::move(knots));
  }
  const std::size_t N = intervals.size();
  // Grid points at the stops (sharp corners): the motion is at rest there.
  std::vector<bool> stop(N + 1, false);
  {
    std::size_t si = 0;
    const auto& stops = path.stops();
    for (std::size_t i = 1; i < N && si < stops.size(); ++i) {
      while (si < stops.size() && stops[si] < intervals[i].s0 - 1e-12) ++si;
      if (si < stops.size() && std::fabs(stops[si] - intervals[i].s0) <= 1e-12) stop[i] = true;
    }
  }

  // Backward pass: x_max[i] = max of the controllable set K_i.
  std::vector<double> x_max(N + 1, 0.0);
  std::array<Halfplane, kMaxHalfplanes> buf;
  for (std::size_t ii = N; ii-- > 0;) {
    const std::size_t m = constraints(intervals[ii], arcs, amax, x_max[ii + 1], buf);
    x_max[ii] = (ii == 0 || stop[ii]) ? 0.0 : max_x(std::span<const Halfplane>(buf.data(), m));
  }

  // Forward pass from rest: the largest admissible u on each interval.
  std::vector<double> x(N + 1, 0.0);
  for (std::size_t ii = 0; ii < N; ++ii) {
    const Interval& in = intervals[ii];
    const std::size_t m = constraints(in, arcs, amax, x_max[ii + 1], buf);
    const URange r = u_range(std::span<const Halfplane>(buf.data(), m), x[ii]);
    double uu = r.hi;
    if (!std::isfinite(uu)) uu = 0.0;
    double next = x[ii] + 2.0 * in.ds * uu;
    if (ii + 1 == N || stop[ii + 1]) next = 0.0;
    next = std::clamp(next, 0.0, x_max[ii + 1]);
    x[ii + 1] = next;
  }

  // Knots: times from x, u recomputed so that s reaches the next knot exactly at its time. On a
  // line the constraints do not depend on x, so between the grid's boundary speeds the fastest
  // motion is bang-bang (accelerate at U, cruise at the speed limit if reached, decelerate at U)
  // rather than one constant u: up to three knots per interval, the same limits.
  double t = 0.0;
  auto push = [&](double s0, double ds, double x0, double x1, int piece) {
    Trajectory::Knot k;
    k.s = s0;
    k.sdot = std::sqrt(x0);
    k.t = t;
    k.piece = piece;
    const double sd1 = std::sqrt(x1);
    const double sum = k.sdot + sd1;
    if (ds > 0.0) {
      if (!(sum > 0.0)) throw std::logic_error("time_parameterize: the motion came to rest inside the path");
      const double dt = 2.0 * ds / sum;
      k.u = (sd1 - k.sdot) / dt;
      t += dt;
    }
    knots.push_back(k);
  };
  for (std::size_t ii = 0; ii < N; ++ii) {
    const Interval& in = intervals[ii];
    const double x0 = x[ii], x1 = x[ii + 1];
    if (!in.line) {
      push(in.s0, in.ds, x0, x1, in.piece);
      continue;
    }
    const double peak = std::max({std::min(in.line_x, 0.5 * (x0 + x1) + in.line_u * in.ds), x0, x1});
    // Sub-intervals shorter than 1e-12 rad are merged into their neighbour (their u would be
    // rounding noise).
    constexpr double kTiny = 1e-12;
    double up = std::clamp((peak - x0) / (2.0 * in.line_u), 0.0, in.ds);
    double down = std::clamp((peak - x1) / (2.0 * in.line_u), 0.0, in.ds - up);
    if (up < kTiny) up = 0.0;
    if (down < kTiny) down = 0.0;
    double cruise = in.ds - up - down;
    if (cruise < kTiny) {
      cruise = 0.0;
      if (up > 0.0) {
        up = in.ds - down;
      } else {
        down = in.ds;
      }
    }
    double s0 = in.s0, x_now = x0;
    if (up > 0.0) {
      const double x_end = (cruise > 0.0 || down > 0.0) ? peak : x1;
      push(s0, up, x_now, x_end, in.piece);
      s0 += up;
      x_now = x_end;
    }
    if (cruise > 0.0) {
      const double x_end = down > 0.0 ? x_now : x1;
      push(s0, cruise, x_now, x_end, in.piece);
      s0 += cruise;
      x_now = x_end;
    }
    if (down > 0.0) push(s0, in.ds - (s0 - in.s0), x_now, x1, in.piece);
  }
  Trajectory::Knot last;
  last.s = path.length();
  last.t = t;
  last.piece = intervals[N - 1].piece;
  knots.push_back(last);
  return Trajectory(path, std::move(knots));
}

TimedPath plan_trajectory(const CollisionModel& model, std::span<const Joints> path, const TimingSettings& settings) {
  return plan_trajectory(model, path, settings, {});
}

TimedPath plan_trajectory(const CollisionModel& model, std::span<const Joints> path, const TimingSettings& settings,
                          std::span<const Joints> stop_at) {
  if (path.size() > kMaxTrajectoryWaypoints) {
    throw InputError("the path has " + std::to_string(path.size()) + " waypoints, more than the limit of " +
                     std::to_string(kMaxTrajectoryWaypoints) + " for a timed trajectory");
  }
  const BlendedPath merged(path, {});
  const std::vector<Joints>& poly = merged.polyline();
  std::vector<double> delta(poly.size() >= 2 ? poly.size() - 2 : 0, 0.0);
  TimedPath out;
  for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
    double d = settings.blend_deviation_rad;
    if (std::find(stop_at.begin(), stop_at.end(), poly[k]) != stop_at.end()) d = 0.0;  // a stop: sharp
    bool ok = false;
    for (int halving = 0; halving <= 6 && d > 0.0; ++halving, d *= 0.5) {
      const PathPiece arc = corner_blend(poly[k - 1], poly[k], poly[k + 1], d);
      if (arc.kind != PathPiece::Kind::kArc) break;
      if (certify_piece(model, arc, settings.motion)) {
        ok = true;
        out.max_deviation_rad = std::max(out.max_deviation_rad, arc.deviation);
        break;
      }
    }
    delta[k - 1] = ok ? d : 0.0;
  }
  BlendedPath blended(poly, delta);
  for (const CornerKind c : blended.corners()) {
    if (c == CornerKind::kBlended) ++out.blended_corners;
    if (c == CornerKind::kSharp) ++out.stopped_corners;
  }
  out.trajectory = time_parameterize(blended, joint_limits(model.robot(), settings.speed_scale), settings);
  return out;
}

}  // namespace apfstar
