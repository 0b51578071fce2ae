// What the scene kinds share (internal to src/scenes): the seeded stream of numbers, and the
// start and goal drawn in the ring of scene_generator.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include "apfstar/collision/collision_model.hpp"
#include "apfstar/scenes/scene_generator.hpp"

namespace apfstar::scenes_detail {

/// A seeded stream with its own uniform mapping (the same numbers on every standard library).
class Stream {
 public:
  Stream(std::uint64_t seed, SceneKind kind, int index) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(kind), static_cast<std::uint32_t>(index), 0x5ce7e5u};
    engine_.seed(seq);
  }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }
  /// Uniform in {lo, ..., hi}.
  int integer(int lo, int hi) {
    const auto span = static_cast<std::uint64_t>(hi - lo + 1);
    return lo + static_cast<int>(engine_() % span);
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  Vec3 unit() {
    for (;;) {
      const Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const double n = v.norm();
      if (n > 1e-3 && n <= 1.0) return v / n;
    }
  }

 private:
  std::mt19937_64 engine_;
};

/// A flange position in the ring of scene_generator.hpp, and the IK rule's configuration for it
/// that keeps clearance_m from everything in `model`; none when no solution does.
[[nodiscard]] std::optional<Joints> ring_endpoint(Stream& rng, const CollisionModel& model, const Joints& reference,
                                                  double clearance_m);

/// One try at a cell scene (scene_generator.hpp's definition; start, goal and cell filled), or
/// none when this draw does not meet it.
[[nodiscard]] std::optional<GeneratedScene> try_cell_scene(Stream& rng, const SceneRules& rules);

}  // namespace apfstar::scenes_detail
