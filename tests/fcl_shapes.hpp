// Our shapes placed as FCL objects: for the tests that use FCL as a reference and the benchmarks
// that run it beside our kernels.
#pragma once

#include <fcl/fcl.h>

#include <memory>
#include <variant>
#include <vector>

#include "apfstar/geometry/obstacle.hpp"
#include "apfstar/geometry/shapes.hpp"

namespace apfstar::fcl_shapes {

/// FCL's capsule is centred at the origin along its local z axis: place it on the segment.
inline fcl::Transform3d capsule_transform(const Capsule& c) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  const Vec3 d = c.b_m - c.a_m;
  const double len = d.norm();
  if (len > 0.0) {
    // An orthonormal basis built directly (Quaterniond::FromTwoVectors loses accuracy near -z).
    const Vec3 z = d / len;
    Eigen::Index least = 0;
    z.cwiseAbs().minCoeff(&least);
    const Vec3 x = Vec3::Unit(least).cross(z).normalized();
    tf.linear().col(0) = x;
    tf.linear().col(1) = z.cross(x);
    tf.linear().col(2) = z;
  }
  tf.translation() = 0.5 * (c.a_m + c.b_m);
  return tf;
}

inline fcl::Transform3d translation(const Vec3& p) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = p;
  return tf;
}

/// An obstacle of ours as an FCL geometry and its placement.
struct FclObject {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  fcl::Transform3d placement = fcl::Transform3d::Identity();
};

/// A triangle mesh as FCL's bounding-volume hierarchy of oriented boxes and swept spheres.
inline std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> fcl_mesh(const TriangleMesh& m) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> tris;
  for (const auto& t : m.triangles) tris.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(m.vertices_m, tris);
  model->endModel();
  return model;
}

inline FclObject fcl_object(const ObstacleShape& shape) {
  if (const auto* m = std::get_if<MeshShape>(&shape)) return {fcl_mesh(m->mesh->mesh()), fcl::Transform3d::Identity()};
  if (const auto* s = std::get_if<Sphere>(&shape))
    return {std::make_shared<fcl::Sphered>(s->radius_m), translation(s->center_m)};
  if (const auto* b = std::get_if<Cuboid>(&shape)) {
    FclObject o{std::make_shared<fcl::Boxd>(2.0 * b->half_size_m), translation(b->center_m)};
    o.placement.linear() = b->rotation;
    return o;
  }
  if (const auto* c = std::get_if<Cylinder>(&shape)) {
    return {std::make_shared<fcl::Cylinderd>(c->radius_m, (c->to_m - c->from_m).norm()),
            capsule_transform({c->from_m, c->to_m, 0.0})};
  }
  if (const auto* k = std::get_if<Capsule>(&shape)) {
    return {std::make_shared<fcl::Capsuled>(k->radius_m, (k->b_m - k->a_m).norm()), capsule_transform(*k)};
  }
  const auto& h = std::get<HalfSpace>(shape);
  return {std::make_shared<fcl::Halfspaced>(h.normal, h.normal.dot(h.point_m)), fcl::Transform3d::Identity()};
}

/// A link capsule as an FCL object.
inline FclObject fcl_object(const Capsule& c) {
  return {std::make_shared<fcl::Capsuled>(c.radius_m, (c.b_m - c.a_m).norm()), capsule_transform(c)};
}

/// FCL's intersection verdict for two objects.
inline bool fcl_collide(const FclObject& a, const FclObject& b) {
  fcl::CollisionObjectd o1(a.geometry, a.placement);
  fcl::CollisionObjectd o2(b.geometry, b.placement);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&o1, &o2, request, result);
  return result.isCollision();
}

}  // namespace apfstar::fcl_shapes
