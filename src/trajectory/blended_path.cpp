#include "apfstar/trajectory/blended_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace apfstar {
namespace {

constexpr double kDuplicateRad = 1e-12;
constexpr double kStraightRad = 1e-9;
constexpr double kReversalRad = 1e-6;

/// The turning angle between unit vectors, accurate near 0 and pi.
double turning_angle(const Joints& u1, const Joints& u2) {
  return 2.0 * std::atan2((u2 - u1).norm(), (u2 + u1).norm());
}

}  // namespace

Joints PathPiece::position(double t) const {
  if (kind == Kind::kLine) return start + t * direction;
  const double phi = t / radius;
  return center + radius * (std::cos(phi) * x_axis + std::sin(phi) * y_axis);
}

Joints PathPiece::tangent(double t) const {
  if (kind == Kind::kLine) return direction;
  const double phi = t / radius;
  return -std::sin(phi) * x_axis + std::cos(phi) * y_axis;
}

Joints PathPiece::curvature(double t) const {
  if (kind == Kind::kLine) return Joints::Zero();
  const double phi = t / radius;
  return (-1.0 / radius) * (std::cos(phi) * x_axis + std::sin(phi) * y_axis);
}

PathPiece corner_blend(const Joints& a, const Joints& corner, const Joints& b, double delta_rad) {
  PathPiece arc;
  arc.corner = corner;
  arc.start = corner;
  const Joints in = corner - a, out = b - corner;
  const double len_in = in.norm(), len_out = out.norm();
  if (!(delta_rad > 0.0) || len_in < kDuplicateRad || len_out < kDuplicateRad) return arc;
  const Joints u1 = in / len_in, u2 = out / len_out;
  const double theta = turning_angle(u1, u2);
  if (theta < kStraightRad || theta > kPi - kReversalRad) return arc;
  const double half = 0.5 * theta;
  const double s4 = std::sin(0.25 * theta);
  const double l = std::min({0.5 * len_in, 0.5 * len_out, delta_rad * std::sin(half) / (2.0 * s4 * s4)});
  const double r = l / std::tan(half);
  Joints n = u2 - u1.dot(u2) * u1;  // inward normal at the arc's start
  n.normalize();
  arc.kind = PathPiece::Kind::kArc;
  arc.radius = r;
  arc.length = r * theta;
  arc.start = corner - l * u1;
  arc.center = arc.start + r * n;
  arc.x_axis = -n;
  arc.y_axis = u1;
  arc.direction = u1;
  arc.deviation = r / std::cos(half) - r;
  return arc;
}

BlendedPath::BlendedPath(std::span<const Joints> polyline, std::span<const double> deviation_rad) {
  if (polyline.empty()) throw std::invalid_argument("BlendedPath: the polyline is empty");
  if (!deviation_rad.empty() && deviation_rad.size() + 2 != polyline.size() && polyline.size() >= 2) {
    throw std::invalid_argument("BlendedPath: one deviation per interior point expected");
  }
  std::vector<double> delta;  // per kept point (0 for the ends)
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    const double d = (i == 0 || i + 1 == polyline.size() || deviation_rad.empty()) ? 0.0 : deviation_rad[i - 1];
    if (!polyline_.empty() && (polyline[i] - polyline_.back()).norm() < kDuplicateRad) {
      if (i + 1 == polyline.size()) {
        polyline_.back() = polyline[i];  // the path ends exactly where it was asked to
        delta.back() = 0.0;
      }
      continue;
    }
    polyline_.push_back(polyline[i]);
    delta.push_back(d);
  }
  const std::size_t n = polyline_.size();
  if (n == 1) {
    PathPiece p;
    p.start = polyline_[0];
    pieces_.push_back(p);
    return;
  }
  // One blend per interior corner; half-leg limits keep neighbouring blends apart.
  std::vector<PathPiece> blends(n);
  corners_.assign(n - 2, CornerKind::kSharp);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Joints u1 = (polyline_[i] - polyline_[i - 1]).normalized();
    const Joints u2 = (polyline_[i + 1] - polyline_[i]).normalized();
    if (turning_angle(u1, u2) < kStraightRad) {
      corners_[i - 1] = CornerKind::kStraight;
      continue;
    }
    blends[i] = corner_blend(polyline_[i - 1], polyline_[i], polyline_[i + 1], delta[i]);
    if (blends[i].kind == PathPiece::Kind::kArc) corners_[i - 1] = CornerKind::kBlended;
  }
  double s = 0.0;
  auto add = [&](PathPiece p) {
    p.s0 = s;
    s += p.length;
    pieces_.push_back(p);
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const bool blended_from = i > 0 && corners_[i - 1] == CornerKind::kBlended;
    const bool blended_to = i + 1 < n - 1 && corners_[i] == CornerKind::kBlended;
    const Joints from = blended_from ? blends[i].position(blends[i].length) : polyline_[i];
    const Joints to = blended_to ? blends[i + 1].start : polyline_[i + 1];
    const Joints d = to - from;
    const double len = d.norm();
    if (len >= kDuplicateRad) {
      PathPiece line;
      line.start = from;
      line.length = len;
      line.direction = d / len;
      add(line);
    }
    if (i + 1 < n - 1 && corners_[i] == CornerKind::kSharp) stops_.push_back(s);
    if (blended_to) add(blends[i + 1]);
  }
  length_ = s;
  if (pieces_.empty()) {  // cannot happen with distinct points; kept for safety
    PathPiece p;
    p.start = polyline_.front();
    pieces_.push_back(p);
  }
}

int BlendedPath::piece_at(double s) const {
  const double c = std::clamp(s, 0.0, length_);
  // First piece whose end is at or beyond c.
  auto it = std::lower_bound(pieces_.begin(), pieces_.end(), c,
                             [](const PathPiece& p, double v) { return p.s0 + p.length < v; });
  if (it == pieces_.end()) --it;
  return static_cast<int>(it - pieces_.begin());
}

Joints BlendedPath::position(double s) const {
  if (s >= length_) return polyline_.back();
  if (s <= 0.0) return polyline_.front();
  const PathPiece& p = pieces_[static_cast<std::size_t>(piece_at(s))];
  return p.position(std::clamp(s - p.s0, 0.0, p.length));
}

Joints BlendedPath::tangent(double s) const {
  const PathPiece& p = pieces_[static_cast<std::size_t>(piece_at(s))];
  return p.tangent(std::clamp(s - p.s0, 0.0, p.length));
}

Joints BlendedPath::curvature(double s) const {
  const PathPiece& p = pieces_[static_cast<std::size_t>(piece_at(s))];
  return p.curvature(std::clamp(s - p.s0, 0.0, p.length));
}

std::vector<Joints> BlendedPath::sample_polyline(double max_chord_angle_rad) const {
  std::vector<Joints> out{polyline_.front()};
  auto push = [&](const Joints& q) {
    if ((q - out.back()).norm() >= kDuplicateRad) out.push_back(q);
  };
  for (const PathPiece& p : pieces_) {
    if (p.length <= 0.0) continue;
    if (p.kind == PathPiece::Kind::kLine) {
      push(p.position(p.length));
      continue;
    }
    const int m = std::max(1, static_cast<int>(std::ceil(p.angle() / std::max(max_chord_angle_rad, 1e-6))));
    for (int k = 1; k <= m; ++k) push(p.position(p.length * k / m));
  }
  if ((out.back() - polyline_.back()).norm() < kDuplicateRad) {
    out.back() = polyline_.back();
  } else {
    out.push_back(polyline_.back());
  }
  return out;
}

double closing_rate_m_per_rad(const CollisionModel& model) {
  const auto& caps = model.capsules();
  auto norm = [&](int i) {
    double sq = 0.0;
    for (double b : caps[static_cast<std::size_t>(i)].motion_bound_m) sq += b * b;
    return std::sqrt(sq);
  };
  double rate = 0.0;
  for (const int i : model.obstacle_capsules()) rate = std::max(rate, norm(i));
  for (const auto& pair : model.self_pairs()) rate = std::max(rate, norm(pair[0]) + norm(pair[1]));
  return rate;
}

bool certify_piece(const CollisionModel& model, const PathPiece& piece, const MotionCheckSettings& settings,
                   double max_sagitta_rad) {
  if (piece.kind == PathPiece::Kind::kLine) {
    return check_segment(model, piece.start, piece.position(piece.length), settings).collision_free;
  }
  const double theta = piece.angle();
  const double r = piece.radius;
  // Chord angle whose sagitta r (1 - cos(dphi / 2)) is at most max_sagitta_rad.
  const double ratio = std::min(1.0, max_sagitta_rad / r);
  const double dphi = ratio >= 1.0 ? theta : 2.0 * std::acos(1.0 - ratio);
  const int m = std::max(1, static_cast<int>(std::ceil(theta / std::max(dphi, 1e-9))));
  const double sagitta = r * (1.0 - std::cos(0.5 * theta / m));
  MotionCheckSettings chord = settings;
  chord.margin_m = settings.margin_m + sagitta * closing_rate_m_per_rad(model);
  Joints prev = piece.position(0.0);
  for (int k = 1; k <= m; ++k) {
    const Joints next = piece.position(piece.length * k / m);
    if (!check_segment(model, prev, next, chord).collision_free) return false;
    prev = next;
  }
  return true;
}

}  // namespace apfstar
