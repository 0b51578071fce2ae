// Geometric primitives of the collision model. Metres.
#pragma once

#include <span>
#include <vector>

#include "apfstar/core/types.hpp"

namespace apfstar {

struct Sphere {
  Vec3 center_m = Vec3::Zero();
  double radius_m = 0.0;
};

/// Spheres as columns (structure of arrays): sphere k is (x_m[k], y_m[k], z_m[k]) with radius_m[k].
/// One capsule's distances to many spheres then run as one loop the compiler vectorizes.
struct SphereColumns {
  SphereColumns() = default;
  explicit SphereColumns(std::span<const Sphere> spheres) {
    for (const Sphere& s : spheres) {
      x_m.push_back(s.center_m.x());
      y_m.push_back(s.center_m.y());
      z_m.push_back(s.center_m.z());
      radius_m.push_back(s.radius_m);
    }
  }
  [[nodiscard]] std::size_t size() const { return radius_m.size(); }

  std::vector<double> x_m, y_m, z_m, radius_m;
};

/// All points within radius_m of the segment [a_m, b_m] (a cylinder with round caps).
struct Capsule {
  Vec3 a_m = Vec3::Zero();
  Vec3 b_m = Vec3::Zero();
  double radius_m = 0.0;
};

/// Axis-aligned box.
struct Box {
  Vec3 min_m = Vec3::Zero();
  Vec3 max_m = Vec3::Zero();
};

}  // namespace apfstar
