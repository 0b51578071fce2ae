// Obstacle shapes of a robot cell beyond spheres: oriented boxes, flat-capped cylinders and
// half-spaces (a capsule obstacle is a Capsule, shapes.hpp). Metres. Value types only; their
// distances to a link capsule are in cell_distance.hpp.
//
// Preconditions (the scenario reader is where bad input is refused; the kernels do not check):
// half sizes and radii >= 0, a cylinder of non-zero length, unit normals and orthonormal
// rotations.
#pragma once

#include "apfstar/core/types.hpp"
#include "apfstar/geometry/shapes.hpp"

namespace apfstar {

/// An oriented box: the points center_m + rotation * x with |x_i| <= half_size_m_i.
///
/// The orientation is kept as a rotation matrix (its columns are the box's axes in the world
/// frame), not a quaternion: the distance kernel takes the segment into the box frame with
/// rotation^T, and a quaternion would cost a conversion to a matrix on every query. A scenario's
/// [w, x, y, z] goes through from_quaternion once, when the cell is built.
struct Cuboid {
  Vec3 center_m = Vec3::Zero();
  Vec3 half_size_m = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();

  /// A cuboid of full edge lengths size_m turned by the unit quaternion q (identity: axis-aligned).
  [[nodiscard]] static Cuboid from_quaternion(const Vec3& center_m, const Vec3& size_m,
                                              const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
    return {center_m, 0.5 * size_m, q.toRotationMatrix()};
  }
  /// The axis-aligned box [min_m, max_m] as a cuboid.
  [[nodiscard]] static Cuboid from_box(const Box& b) {
    return {0.5 * (b.min_m + b.max_m), 0.5 * (b.max_m - b.min_m), Mat3::Identity()};
  }
};

/// A solid cylinder with flat caps: the points within radius_m of the axis line whose projection
/// falls on the segment [from_m, to_m]. (Round caps are a Capsule.)
struct Cylinder {
  Vec3 from_m = Vec3::Zero();
  Vec3 to_m = Vec3::Zero();
  double radius_m = 0.0;
};

/// The solid half-space {x : (x - point_m) . normal <= 0}: solid on the side opposite the unit
/// normal. A floor at z = 0 is {point 0, normal +z}.
struct HalfSpace {
  Vec3 point_m = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
};

}  // namespace apfstar
