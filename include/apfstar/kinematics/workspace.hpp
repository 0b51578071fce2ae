// The Monte Carlo workspace (the paper's Table 2 and Fig. 6): joints drawn uniformly within
// their limits, the flange position of each by forward kinematics.
#pragma once

#include <cstdint>
#include <functional>

#include "apfstar/robot/robot.hpp"

namespace apfstar {

struct WorkspaceBounds {
  std::int64_t samples = 0;
  Vec3 min_m = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max_m = Vec3::Constant(-std::numeric_limits<double>::infinity());
  double max_reach_m = 0.0;  ///< largest distance from the shoulder axis point (0, 0, d1)
};

struct WorkspaceCallbacks {
  /// Called with every sample's index and flange position (optional).
  std::function<void(std::int64_t, const Vec3&)> on_point;
  /// Called about every `progress_every` samples with the count done (optional).
  std::function<void(std::int64_t)> on_progress;
  std::int64_t progress_every = 1'000'000;
};

/// Streams `samples` seeded samples; memory stays constant whatever the count.
/// The same seed gives the same samples on every platform (own uniform mapping of mt19937_64).
[[nodiscard]] WorkspaceBounds sample_workspace(const Robot& robot, std::int64_t samples, std::uint64_t seed,
                                               const WorkspaceCallbacks& callbacks = {});

/// Uniform double in [0, 1) from 53 random bits: portable, unlike std::uniform_real_distribution.
inline double unit_uniform(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

}  // namespace apfstar
