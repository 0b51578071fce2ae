// The IK of a pose within the limits (solve_pose) and the position-only rule (solve_position):
// the closed form over flange directions, then the numeric solver from wrist seeds.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "apfstar/kinematics/inverse.hpp"
#include "apfstar/kinematics/inverse_numeric.hpp"
#include "ik_search.hpp"

namespace apfstar {

namespace {

void sort_by_distance(std::vector<Joints>& qs, const Joints& reference) {
  std::stable_sort(qs.begin(), qs.end(), [&](const Joints& a, const Joints& b) {
    return (a - reference).squaredNorm() < (b - reference).squaredNorm();
  });
}

std::vector<Joints> to_vector(const IkSolutionSet& set) {
  return std::vector<Joints>(set.solutions.begin(), set.solutions.begin() + set.count);
}

/// Seeds for numeric IK when the reference itself fails: the reference with the wrist varied.
std::vector<Joints> wrist_seeds(const Robot& robot, const Joints& reference) {
  std::vector<Joints> seeds;
  for (const double q4 : {reference[3], 0.0}) {
    for (const double q5 : {60.0, -60.0, 90.0, -90.0}) {
      Joints s = reference;
      s[3] = q4;
      s[4] = deg_to_rad(q5);
      seeds.push_back(s.cwiseMax(robot.lower_limits()).cwiseMin(robot.upper_limits()));
    }
  }
  return seeds;
}

}  // namespace

namespace ik_search {
namespace {
/// n directions of a Fibonacci sphere.
template <std::size_t N>
std::array<Vec3, N> fibonacci_sphere() {
  std::array<Vec3, N> d;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < N; ++i) {
    const double k = static_cast<double>(i);
    const double z = 1.0 - (2.0 * k + 1.0) / static_cast<double>(N);
    const double r = std::sqrt(1.0 - z * z);
    d[i] = Vec3(r * std::cos(golden * k), r * std::sin(golden * k), z);
  }
  return d;
}

}  // namespace

const std::vector<Vec3>& coarse_directions() {
  static const std::vector<Vec3> dirs = [] {
    std::vector<Vec3> d = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
    for (const Vec3& v : fibonacci_sphere<64>()) d.push_back(v);
    return d;
  }();
  return dirs;
}

const std::vector<Vec3>& fine_directions() {
  static const std::vector<Vec3> dirs = [] {
    const auto a = fibonacci_sphere<4096>();
    return std::vector<Vec3>(a.begin(), a.end());
  }();
  return dirs;
}

ReachBounds reach_bounds(const Robot& robot, const Vec3& p) {
  const auto& j = robot.joints;
  ReachBounds b;
  // Shoulder: the point of joint 2's axis nearest p's azimuth, on the circle of radius |a1|
  // at height d1 about joint 1's axis (for the IRB120 the point (0, 0, 0.29)).
  const double rho = std::hypot(p.x(), p.y());
  b.distance = std::hypot(rho - std::fabs(j[0].a_m), p.z() - j[0].d_m);
  const double forearm = std::hypot(j[2].a_m, j[3].d_m);
  const double dz = j[1].d_m + j[2].d_m;
  const double flange = std::hypot(j[5].d_m, j[5].a_m);  // wrist centre to flange
  b.reach = std::hypot(std::fabs(j[1].a_m) + forearm, dz) + flange;
  b.inner = std::fabs(j[0].a_m) < 1e-12 ? std::max(0.0, std::hypot(std::fabs(j[1].a_m) - forearm, dz) - flange) : 0.0;
  return b;
}

}  // namespace ik_search

namespace {

/// The closed-form solutions, over a set of flange directions (the reference orientation
/// turned onto each by the shortest rotation), closest to the reference: that solution's pose.
std::optional<Frame> sweep_directions(const ClosedFormIk& ik, const std::vector<Vec3>& dirs, const Frame& ref_pose,
                                      const Vec3& position, const Joints& reference) {
  IkSolutionSet set;
  std::optional<Frame> best_pose;
  double best_d2 = 0;
  for (const Vec3& dir : dirs) {
    const Mat3 onto = Eigen::Quaterniond::FromTwoVectors(ref_pose.rotation.col(2), dir).toRotationMatrix();
    const Frame pose{onto * ref_pose.rotation, position};
    ik.solve(pose, set, reference[0], reference[3]);
    for (int k = 0; k < set.count; ++k) {
      const double d2 = (set.solutions[k] - reference).squaredNorm();
      if (!best_pose || d2 < best_d2) {
        best_pose = pose;
        best_d2 = d2;
      }
    }
  }
  return best_pose;
}

/// The final guarantee of solve_position: within the limits and on the position.
void keep_exact(const Robot& robot, const ForwardKinematics& fk, const Vec3& position, std::vector<Joints>& qs) {
  std::erase_if(
      qs, [&](const Joints& q) { return !robot.within_limits(q) || (fk.flange_position(q) - position).norm() > 1e-9; });
}

}  // namespace

std::vector<Joints> solve_pose(const Robot& robot, const Frame& flange_pose, const Joints& reference) {
  if (const auto ik = ClosedFormIk::create(robot)) {
    IkSolutionSet set;
    ik->solve(flange_pose, set, reference[0], reference[3]);
    std::vector<Joints> qs = to_vector(set);
    sort_by_distance(qs, reference);
    return qs;
  }
  if (auto q = solve_numeric(robot, flange_pose, reference)) return {*q};
  for (const Joints& seed : wrist_seeds(robot, reference)) {
    if (auto q = solve_numeric(robot, flange_pose, seed)) return {*q};
  }
  return {};
}

std::vector<Joints> solve_position(const Robot& robot, const Vec3& position_m, const Joints& reference) {
  std::vector<Joints> result;
  if (!position_m.allFinite() || !reference.allFinite()) return result;
  const ForwardKinematics fk(robot);
  const Frame ref_pose = fk.flange(reference);
  const auto ik = ClosedFormIk::create(robot);
  if (ik) {
    const ik_search::ReachBounds b = ik_search::reach_bounds(robot, position_m);
    if (b.distance > b.reach + 1e-9 || b.distance < b.inner - 1e-9) return result;
  }
  // The answer for a chosen pose: its closed-form solutions, closest to the reference first.
  const auto answer = [&](const Frame& pose) {
    std::vector<Joints> out = solve_pose(robot, pose, reference);
    keep_exact(robot, fk, position_m, out);
    return out;
  };

  // 1. The reference's flange orientation at the position, closed form.
  if (ik) {
    result = answer(Frame{ref_pose.rotation, position_m});
    if (!result.empty()) return result;
  }

  // 2. Position-only damped least squares from the reference, pulled toward it. With a closed
  // form, its pose's solutions are returned closest first (the DLS result is among them, and a
  // closer solution of the same pose is preferred to it).
  NumericIkSettings settings;
  settings.position_only = true;
  const auto finish = [&](const Joints& q) {
    if (ik) {
      std::vector<Joints> out = answer(fk.flange(q));
      if (!out.empty()) return out;
    }
    std::vector<Joints> out{q};
    keep_exact(robot, fk, position_m, out);
    return out;
  };
  if (auto q = solve_numeric(robot, Frame{ref_pose.rotation, position_m}, reference, settings)) {
    result = finish(*q);
    if (!result.empty()) return result;
  }

  // 3. Closed form: other flange directions, 70 then 4096. Numeric: other seeds.
  if (ik) {
    for (const auto* dirs : {&ik_search::coarse_directions(), &ik_search::fine_directions()}) {
      if (const auto pose = sweep_directions(*ik, *dirs, ref_pose, position_m, reference)) {
        result = answer(*pose);
        if (!result.empty()) return result;
      }
    }
    return {};
  }
  for (const Joints& seed : wrist_seeds(robot, reference)) {
    if (auto q = solve_numeric(robot, Frame{ref_pose.rotation, position_m}, seed, settings)) {
      result = finish(*q);
      if (!result.empty()) return result;
    }
  }
  return {};
}

}  // namespace apfstar
