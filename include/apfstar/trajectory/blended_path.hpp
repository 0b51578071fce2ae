// A joint path of straight lines joined by circular blends (the path model of Kunz & Stilman's
// time-optimal trajectory generation, TOTG): what the smoothing pass samples and what the time
// parameterization follows. Parameter s is the joint-space arc length (rad, the Euclidean norm of
// the 6-vector), so |q'(s)| = 1 on every piece.
//
// A corner P with unit directions u_in, u_out (turning angle theta, the angle between them) and a
// deviation delta is replaced by the arc tangent to both legs at A = P - l u_in and B = P + l
// u_out,
//   l = min(|leg_in| / 2, |leg_out| / 2, delta sin(theta/2) / (1 - cos(theta/2))),
//   radius r = l / tan(theta/2),
// whose farthest point from the corner is at most delta away from it (exactly delta when the
// half-leg limits do not bind). The arc lies in the triangle (A, P, B), hence within the joint
// box of its corner and legs, and so within the joint limits. docs/trajectories.md.
#pragma once

#include <span>
#include <vector>

#include "apfstar/collision/motion_check.hpp"

namespace apfstar {

/// One piece of a blended path, covering s in [s0, s0 + length].
struct PathPiece {
  enum class Kind { kLine, kArc };
  Kind kind = Kind::kLine;
  double s0 = 0.0;
  double length = 0.0;
  /// Line: q(s) = start + (s - s0) direction, |direction| = 1.
  /// Arc: q(s) = center + r (cos(phi) x_axis + sin(phi) y_axis), phi = (s - s0) / r, with x_axis,
  /// y_axis orthonormal: it starts at center + r x_axis heading along y_axis.
  Joints start = Joints::Zero();
  Joints direction = Joints::Zero();
  Joints center = Joints::Zero();
  Joints x_axis = Joints::Zero();
  Joints y_axis = Joints::Zero();
  double radius = 0.0;
  /// The polyline corner an arc replaces (its deviation from the corner is at most `deviation`).
  Joints corner = Joints::Zero();
  double deviation = 0.0;

  [[nodiscard]] double angle() const { return kind == Kind::kArc ? length / radius : 0.0; }
  /// Position, unit tangent and curvature vector (q'') at local parameter t in [0, length].
  [[nodiscard]] Joints position(double t) const;
  [[nodiscard]] Joints tangent(double t) const;
  [[nodiscard]] Joints curvature(double t) const;
};

/// What became of the polyline's interior corners.
enum class CornerKind {
  kStraight,  ///< the legs are collinear (turning angle below 1e-9 rad): nothing to blend
  kBlended,   ///< replaced by an arc
  kSharp,     ///< kept as a corner: a trajectory must stop there
};

class BlendedPath {
 public:
  BlendedPath() = default;
  /// `polyline`: at least one point; a point closer than 1e-12 rad to the previous kept one is
  /// dropped (with its corner). `deviation_rad`: empty (every corner sharp) or one delta per
  /// interior point of `polyline` as given (entry k for point k + 1); 0 keeps the corner sharp. A
  /// reversal (turning angle within 1e-6 rad of pi) is always sharp.
  BlendedPath(std::span<const Joints> polyline, std::span<const double> deviation_rad);

  [[nodiscard]] double length() const { return length_; }
  [[nodiscard]] const std::vector<PathPiece>& pieces() const { return pieces_; }
  /// The polyline after merging duplicates.
  [[nodiscard]] const std::vector<Joints>& polyline() const { return polyline_; }
  /// One entry per interior corner of polyline().
  [[nodiscard]] const std::vector<CornerKind>& corners() const { return corners_; }
  /// Parameters s of the sharp corners, ascending: a trajectory must be at rest there.
  [[nodiscard]] const std::vector<double>& stops() const { return stops_; }

  /// Index of the piece containing s (the first one when s is on a boundary); s is clamped to
  /// [0, length()].
  [[nodiscard]] int piece_at(double s) const;
  [[nodiscard]] Joints position(double s) const;
  [[nodiscard]] Joints tangent(double s) const;
  [[nodiscard]] Joints curvature(double s) const;

  /// A polyline through the path: line ends, and points along each arc such that consecutive
  /// chords turn by at most `max_chord_angle_rad`. Starts and ends at the polyline's ends exactly.
  [[nodiscard]] std::vector<Joints> sample_polyline(double max_chord_angle_rad) const;

 private:
  std::vector<Joints> polyline_;
  std::vector<PathPiece> pieces_;
  std::vector<CornerKind> corners_;
  std::vector<double> stops_;
  double length_ = 0.0;
};

/// The blend of one corner (points a, corner, b) with deviation delta, as described above; an arc
/// piece with s0 = 0, or a line piece of zero length when the corner is straight or a reversal.
[[nodiscard]] PathPiece corner_blend(const Joints& a, const Joints& corner, const Joints& b, double delta_rad);

/// Certifies the motion along an arc piece itself (not its chords): the arc is split into chords
/// whose distance from the arc (the sagitta h) is at most `max_sagitta_rad`; each chord is
/// certified by check_segment with the margin raised by h times the largest rate (metres per
/// radian, Cauchy-Schwarz over motion_bound_m) at which any checked pair can close, so the arc
/// keeps the settings' margin. Line pieces are certified by one check_segment.
[[nodiscard]] bool certify_piece(const CollisionModel& model, const PathPiece& piece,
                                 const MotionCheckSettings& settings = {}, double max_sagitta_rad = 1e-4);

/// The largest rate (m per rad of joint-space displacement, Euclidean) at which any pair checked by
/// the model (capsule-obstacle, self-collision) can close: the factor of certify_piece's margin.
[[nodiscard]] double closing_rate_m_per_rad(const CollisionModel& model);

}  // namespace apfstar
