#include "apfstar/kinematics/workspace.hpp"

#include <algorithm>
#include <array>
#include <random>
#include <span>

#include "apfstar/kinematics/forward.hpp"

namespace apfstar {

WorkspaceBounds sample_workspace(const Robot& robot, std::int64_t samples, std::uint64_t seed,
                                 const WorkspaceCallbacks& callbacks) {
  const ForwardKinematics fk(robot);
  const Joints lo = robot.lower_limits();
  const Joints span = robot.upper_limits() - lo;
  // Joint 1's child origin: a fixed point (joint 1 turns about it); for DH at height d1.
  const Vec3 shoulder = robot.chain ? robot.chain->joints[0].origin.origin_m : Vec3(0, 0, robot.joints[0].d_m);
  std::mt19937_64 rng(seed);
  WorkspaceBounds b;
  // Blocks of configurations through the batch FK (vectorized; the same positions as one by one).
  constexpr std::int64_t kBlock = 256;
  std::array<Joints, kBlock> qs;
  std::array<Vec3, kBlock> positions;
  for (std::int64_t first = 0; first < samples; first += kBlock) {
    const std::int64_t n = std::min(kBlock, samples - first);
    const auto count = static_cast<std::size_t>(n);
    for (std::size_t j = 0; j < count; ++j) {
      for (int i = 0; i < kDof; ++i) qs[j][i] = lo[i] + span[i] * unit_uniform(rng());
    }
    fk.flange_positions(std::span(qs).first(count), std::span(positions).first(count));
    for (std::size_t j = 0; j < count; ++j) {
      const Vec3& p = positions[j];
      const std::int64_t k = first + static_cast<std::int64_t>(j);
      b.min_m = b.min_m.cwiseMin(p);
      b.max_m = b.max_m.cwiseMax(p);
      b.max_reach_m = std::max(b.max_reach_m, (p - shoulder).norm());
      if (callbacks.on_point) callbacks.on_point(k, p);
      if (callbacks.on_progress && (k + 1) % callbacks.progress_every == 0) callbacks.on_progress(k + 1);
    }
  }
  b.samples = samples;
  return b;
}

}  // namespace apfstar
