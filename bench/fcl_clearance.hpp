// FCL answering the same distance queries as CollisionModel::clearance_m: every link-obstacle
// pair and every self pair of one configuration, each through fcl::distance (its default GJK
// request), the minimum taken. The baseline of collision_fcl_bench and cell_clearance_bench.
#pragma once

#include <fcl/fcl.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "apfstar/collision/collision_model.hpp"
#include "fcl_shapes.hpp"

namespace apfstar::bench {

class FclClearance {
 public:
  /// FCL's copies of the model's link capsules, and of the obstacles as the caller placed them.
  FclClearance(const CollisionModel& model, std::vector<fcl_shapes::FclObject> obstacles)
      : model_(&model), obstacles_(std::move(obstacles)) {
    for (const ModelCapsule& c : model.capsules()) {
      links_.emplace_back(c.link.radius_m, (c.link.end_m - c.link.start_m).norm());
    }
  }

  /// The same work as ours: FK and placement (in `g`), then every pair through FCL.
  [[nodiscard]] double clearance_m(const Joints& q, LinkGeometry& g) const {
    model_->geometry(q, g);
    double best = std::numeric_limits<double>::infinity();
    fcl::Transform3d tf[kMaxCapsules];
    for (std::size_t c = 0; c < model_->capsules().size(); ++c) tf[c] = fcl_shapes::capsule_transform(g.capsules[c]);
    for (const int c : model_->obstacle_capsules()) {
      for (const fcl_shapes::FclObject& o : obstacles_) {
        fcl::DistanceResultd result;
        fcl::distance(&links_[static_cast<std::size_t>(c)], tf[c], o.geometry.get(), o.placement, request_, result);
        best = std::min(best, result.min_distance);
      }
    }
    for (const auto& p : model_->self_pairs()) {
      fcl::DistanceResultd result;
      fcl::distance(&links_[static_cast<std::size_t>(p[0])], tf[p[0]], &links_[static_cast<std::size_t>(p[1])],
                    tf[p[1]], request_, result);
      best = std::min(best, result.min_distance);
    }
    return best;
  }

 private:
  const CollisionModel* model_;
  std::vector<fcl_shapes::FclObject> obstacles_;
  std::vector<fcl::Capsuled> links_;
  fcl::DistanceRequestd request_;
};

}  // namespace apfstar::bench
