#include "apfstar/kinematics/workspace.hpp"

#include <random>

#include "apfstar/kinematics/forward.hpp"

namespace apfstar {

WorkspaceBounds sample_workspace(const Robot& robot, std::int64_t samples, std::uint64_t seed,
                                 const WorkspaceCallbacks& callbacks) {
  const ForwardKinematics fk(robot);
  const Joints lo = robot.lower_limits();
  const Joints span = robot.upper_limits() - lo;
  // Joint 1's child origin: a fixed point (joint 1 turns about it); for DH at height d1.
  const Vec3 shoulder =
      robot.chain ? robot.chain->joints[0].origin.origin_m : Vec3(0, 0, robot.joints[0].d_m);
  std::mt19937_64 rng(seed);
  WorkspaceBounds b;
  FrameSet frames;
  for (std::int64_t k = 0; k < samples; ++k) {
    Joints q;
    for (int i = 0; i < kDof; ++i) q[i] = lo[i] + span[i] * unit_uniform(rng());
    fk.frames(q, frames);
    const Vec3& p = frames[kDof].origin_m;
    b.min_m = b.min_m.cwiseMin(p);
    b.max_m = b.max_m.cwiseMax(p);
    b.max_reach_m = std::max(b.max_reach_m, (p - shoulder).norm());
    if (callbacks.on_point) callbacks.on_point(k, p);
    if (callbacks.on_progress && (k + 1) % callbacks.progress_every == 0) callbacks.on_progress(k + 1);
  }
  b.samples = samples;
  return b;
}

}  // namespace apfstar
