// Inverse kinematics of 6-axis arms with an ortho-parallel base and a spherical wrist (the
// IRB120's structure): every solution in closed form; and position-only goals.
//
// Structure the closed form needs (checked by ClosedFormIk::create, standard DH,
// T(i-1,i) = Rotz(q_i + offset_i) Transz(d_i) Transx(a_i) Rotx(alpha_i)):
//   alpha1 = +-90 deg, alpha2 = 0, alpha3 = +-90 deg, alpha4 = +-90 deg, alpha5 = +-90 deg;
//   a2 != 0, a3^2 + d4^2 > 0 (the forearm), a4 = a5 = d5 = 0 (axes 4, 5, 6 meet at the wrist
//   centre). Free: d1, a1 (shoulder ahead of joint 1), d2 + d3 (a lateral shoulder offset),
//   a3 and d4 (the elbow offset), and the whole of row 6 (d6, a6, alpha6: the flange).
// See docs/paper-notes.md ("Closed-form IK") for the derivation and the conventions.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "apfstar/kinematics/forward.hpp"

namespace apfstar {

/// Up to 8 arm/wrist branches, each with the +-360 deg copies that wide joint limits allow.
/// Order (also the tie-break order of solve_pose/solve_position): shoulder branch (wrist centre
/// ahead of the shoulder first, i.e. "front"), then elbow (sin(beta) >= 0 first), then wrist
/// (sin(theta5) >= 0 first, then the flip q4+pi, -q5, q6+pi), then the 2*pi copies in
/// lexicographic ascending order of joints 1..6. If the limits would allow more than kCapacity
/// solutions the rest are dropped and `truncated` is set (never for the IRB120: at most 24).
struct IkSolutionSet {
  static constexpr int kCapacity = 64;
  std::array<Joints, kCapacity> solutions;
  int count = 0;
  bool truncated = false;
};

/// Closed-form IK, precomputed from a robot whose DH table has the required structure.
class ClosedFormIk {
 public:
  /// Empty when the robot's DH structure has no closed form here (then use numeric IK).
  static std::optional<ClosedFormIk> create(const Robot& robot);

  /// All solutions of the flange pose within the joint limits; allocates nothing.
  /// Singularities (see docs/paper-notes.md): at the wrist singularity (|sin theta5| < 1e-12)
  /// q4 is set to `singular_q4` (clamped into joint 4's limits) and the whole rotation about
  /// the aligned axes 4/6 goes into q6; only that one wrist branch is emitted. With the wrist
  /// centre on joint 1's axis q1 is set to `singular_q1` (and its +pi partner). The
  /// one-argument form uses 0 for both.
  void solve(const Frame& flange_pose, IkSolutionSet& out) const;
  void solve(const Frame& flange_pose, IkSolutionSet& out, double singular_q1, double singular_q4) const;

  [[nodiscard]] const Joints& lower_limits() const { return lo_; }
  [[nodiscard]] const Joints& upper_limits() const { return hi_; }

  /// Angle tolerance: solutions up to this far outside a limit are clamped onto it.
  static constexpr double kLimitTolerance = 1e-12;

 private:
  ClosedFormIk() = default;
  void emit(const double (&theta)[kDof], IkSolutionSet& out) const;

  Joints lo_ = Joints::Zero(), hi_ = Joints::Zero();
  std::array<double, kDof> offset_{};
  std::array<int, kDof> k_first_{}, k_last_{};  // range of 2 pi multiples worth trying
  double d1_ = 0, a1_ = 0, s_alpha1_ = 1;       // joint 1 row
  double a2_ = 0;
  double dz_ = 0;  // d2 + d3: offset along the parallel axes 2, 3
  double s_alpha3_ = 1;
  double forearm_ = 0;                // L = sqrt(a3^2 + d4^2)
  double cos_phi_ = 1, sin_phi_ = 0;  // phi = atan2(-sin(alpha3) d4, a3)
  double s_alpha4_ = 1, s_alpha5_ = 1;
  double d6_ = 0, a6_ = 0, cos_alpha6_ = 1, sin_alpha6_ = 0;
};

/// All solutions of a full flange pose within the limits, the one closest to `reference`
/// (Euclidean in joint space) first; ties keep the IkSolutionSet order. Empty when unreachable.
/// Uses the closed form when the robot has one (with the reference's q1/q4 as the singularity
/// convention), numeric IK otherwise (then at most one solution: DLS from the reference, then
/// from the reference with q4..q6 varied).
[[nodiscard]] std::vector<Joints> solve_pose(const Robot& robot, const Frame& flange_pose, const Joints& reference);

/// Position-only goal for the flange origin. The rule (docs/paper-notes.md, "IK solution rule"):
/// first, keep the reference configuration's flange orientation and take the closed-form
/// solution closest to the reference; when that orientation is not reachable at the position,
/// take the configuration reached by damped least squares from the reference with a null-space
/// pull toward it. If that fails too: the closed-form solutions for a fixed set of 64 other
/// flange directions (the reference orientation turned by the shortest rotation onto each
/// direction of a Fibonacci sphere), the one closest to the reference. The preferred solution is
/// first; then the other closed-form solutions of the preferred one's pose, closest first.
/// Every returned solution is within the limits and reaches the position within 1e-9 m.
/// Empty when the position is unreachable within the limits.
[[nodiscard]] std::vector<Joints> solve_position(const Robot& robot, const Vec3& position_m, const Joints& reference);

/// A sentence saying why a position cannot be reached (outside the reach sphere, inside the
/// inner void, or outside the joint limits), for error messages. Distances are measured from
/// the shoulder (the point of joint 2's axis above joint 1's axis, for the IRB120 (0, 0, d1)).
/// For a reachable position the sentence says so.
[[nodiscard]] std::string describe_unreachable(const Robot& robot, const Vec3& position_m);

/// The smallest rotation (degrees) from `flange_pose`'s orientation to one reachable within the
/// limits at its position, as found: the solve_position solutions, then (closed form) the flange
/// axis tilted toward 4096 directions, refined by bisection along the best one's arc; an upper
/// bound of the true distance, within about 1e-4 deg of it along that arc. Infinity when the
/// position itself is unreachable.
[[nodiscard]] double nearest_orientation_deg(const Robot& robot, const Frame& flange_pose, const Joints& reference);

/// A sentence saying why a full pose cannot be reached: the position's reason
/// (describe_unreachable) when the position is out of reach, else that the orientation is not
/// reachable there and how far (degrees) the nearest reachable orientation is.
[[nodiscard]] std::string describe_unreachable_pose(const Robot& robot, const Frame& flange_pose,
                                                    const Joints& reference);

namespace ik_detail {
/// The atan2 of ClosedFormIk::solve (table reduction + series, branch-free in the angle; within
/// 3 ulp of std::atan2, tested), exposed for its test.
[[nodiscard]] double atan2_fast(double y, double x);
}  // namespace ik_detail

}  // namespace apfstar
