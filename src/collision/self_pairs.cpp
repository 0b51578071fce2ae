#include "apfstar/collision/self_pairs.hpp"

#include <cstdint>
#include <random>

#include "apfstar/geometry/distance.hpp"

namespace apfstar {

std::vector<Joints> joined_probe_configurations(const Robot& robot) {
  const Joints lo = robot.lower_limits(), hi = robot.upper_limits();
  std::vector<Joints> out{Joints::Zero().cwiseMax(lo).cwiseMin(hi), lo, hi};
  // The engine's output is fixed by the standard; the conversion to [0, 1) is ours, so the
  // probes (and with them the pair list) are the same with every standard library.
  std::mt19937_64 rng(0x5e1f'9a1e);
  for (int k = 0; k < kJoinedProbes; ++k) {
    Joints q;
    for (int j = 0; j < kDof; ++j) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      q[j] = lo[j] + u * (hi[j] - lo[j]);
    }
    out.push_back(q);
  }
  return out;
}

std::vector<BodyPair> classify_body_pairs(const Robot& robot, const ForwardKinematics& fk,
                                          const std::vector<RobotBody>& bodies) {
  const int n = static_cast<int>(bodies.size());
  std::vector<BodyPair> pairs;
  for (int i = 0; i < n; ++i) {
    for (int k = i + 1; k < n; ++k) {
      const RobotBody& a = bodies[static_cast<std::size_t>(i)];
      const RobotBody& b = bodies[static_cast<std::size_t>(k)];
      const bool rigid = a.moving == b.moving && (!a.moving || a.capsule.frame == b.capsule.frame);
      pairs.push_back({i, k, rigid ? BodyPairKind::kRigid : BodyPairKind::kJoined});
    }
  }
  // A pair stays "joined" only while it is in contact in every probe configuration.
  for (const Joints& q : joined_probe_configurations(robot)) {
    const FrameSet frames = fk.frames(q);
    const auto place = [&](const LinkCapsule& c) {
      return Capsule{frames[c.frame].apply(c.start_m), frames[c.frame].apply(c.end_m), c.radius_m};
    };
    for (BodyPair& p : pairs) {
      if (p.kind != BodyPairKind::kJoined) continue;
      const Capsule a = place(bodies[static_cast<std::size_t>(p.first)].capsule);
      const Capsule b = place(bodies[static_cast<std::size_t>(p.second)].capsule);
      if (capsule_capsule_distance_m(a, b) > 0.0) p.kind = BodyPairKind::kChecked;
    }
  }
  return pairs;
}

std::vector<std::array<int, 2>> default_self_pairs(const Robot& robot, const ForwardKinematics& fk,
                                                   const std::vector<RobotBody>& bodies) {
  std::vector<std::array<int, 2>> out;
  for (const BodyPair& p : classify_body_pairs(robot, fk, bodies)) {
    if (p.kind == BodyPairKind::kChecked) out.push_back({p.first, p.second});
  }
  return out;
}

}  // namespace apfstar
