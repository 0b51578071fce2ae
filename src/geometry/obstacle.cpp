#include "apfstar/geometry/obstacle.hpp"

#include <cmath>

#include "apfstar/core/overloaded.hpp"
#include "apfstar/geometry/distance.hpp"

namespace apfstar {

std::vector<Obstacle> sphere_obstacles(const std::vector<Sphere>& spheres) {
  std::vector<Obstacle> out;
  out.reserve(spheres.size());
  // Built in place: g++ 12 reports a false -Wmaybe-uninitialized when a temporary Obstacle's
  // variant is moved into the vector.
  for (const Sphere& s : spheres) out.emplace_back().shape.emplace<Sphere>(s);
  return out;
}

const char* shape_kind(const ObstacleShape& shape) noexcept {
  static constexpr const char* kNames[] = {"sphere", "cuboid", "cylinder", "capsule", "plane", "mesh"};
  return kNames[shape.index()];
}

std::string obstacle_label(const Obstacle& obstacle, int index) {
  std::string s = "obstacle " + std::to_string(index + 1);
  if (!obstacle.name.empty()) s += " ('" + obstacle.name + "')";
  return s;
}

std::optional<Sphere> enclosing_sphere(const ObstacleShape& shape) noexcept {
  return std::visit(Overloaded{
                        [](const Sphere& s) -> std::optional<Sphere> { return s; },
                        [](const Cuboid& b) -> std::optional<Sphere> {
                          return Sphere{b.center_m, b.half_size_m.norm()};
                        },
                        [](const Cylinder& c) -> std::optional<Sphere> {
                          const double half = 0.5 * (c.to_m - c.from_m).norm();
                          return Sphere{0.5 * (c.from_m + c.to_m), std::hypot(half, c.radius_m)};
                        },
                        [](const Capsule& c) -> std::optional<Sphere> {
                          return Sphere{0.5 * (c.a_m + c.b_m), 0.5 * (c.b_m - c.a_m).norm() + c.radius_m};
                        },
                        [](const HalfSpace&) -> std::optional<Sphere> { return std::nullopt; },
                        [](const MeshShape& m) -> std::optional<Sphere> { return m.mesh->bounding_sphere(); },
                    },
                    shape);
}

Vec3 reference_point(const ObstacleShape& shape) noexcept {
  return std::visit(Overloaded{
                        [](const Sphere& s) -> Vec3 { return s.center_m; },
                        [](const Cuboid& b) -> Vec3 { return b.center_m; },
                        [](const Cylinder& c) -> Vec3 { return 0.5 * (c.from_m + c.to_m); },
                        [](const Capsule& c) -> Vec3 { return 0.5 * (c.a_m + c.b_m); },
                        [](const HalfSpace& h) -> Vec3 { return h.point_m; },
                        [](const MeshShape& m) -> Vec3 { return m.mesh->bounding_sphere().center_m; },
                    },
                    shape);
}

ObstacleShape shape_at(const Obstacle& obstacle, double t_s) {
  if (!obstacle.motion) return obstacle.shape;
  const Vec3 reference = reference_point(obstacle.shape);
  return moved(obstacle.shape, Mat3::Identity(), obstacle.motion->position_m(t_s, reference) - reference);
}

ObstacleShape moved(const ObstacleShape& shape, const Mat3& rotation, const Vec3& translation_m) {
  const auto point = [&](const Vec3& p) -> Vec3 { return rotation * p + translation_m; };
  return std::visit(Overloaded{
                        [&](const Sphere& s) -> ObstacleShape {
                          return Sphere{point(s.center_m), s.radius_m};
                        },
                        [&](const Cuboid& b) -> ObstacleShape {
                          return Cuboid{point(b.center_m), b.half_size_m, rotation * b.rotation};
                        },
                        [&](const Cylinder& c) -> ObstacleShape {
                          return Cylinder{point(c.from_m), point(c.to_m), c.radius_m};
                        },
                        [&](const Capsule& c) -> ObstacleShape {
                          return Capsule{point(c.a_m), point(c.b_m), c.radius_m};
                        },
                        [&](const HalfSpace& h) -> ObstacleShape {
                          return HalfSpace{point(h.point_m), rotation * h.normal};
                        },
                        [&](const MeshShape& m) -> ObstacleShape {
                          return MeshShape{
                              std::make_shared<const MeshObstacle>(m.mesh->placed(translation_m, rotation, 1.0)),
                              m.file};
                        },
                    },
                    shape);
}

CellDistance capsule_sphere_cell_distance(const Capsule& c, const Sphere& s) noexcept {
  const Vec3 axis = c.b_m - c.a_m;
  const double t = detail::closest_parameter(c.a_m, axis, axis.squaredNorm(), s.center_m);
  const Vec3 on_axis = c.a_m + t * axis;
  const Vec3 w = on_axis - s.center_m;
  const double centre_m = w.norm();
  const Vec3 normal = centre_m > 0.0             ? Vec3(w / centre_m)
                      : axis.squaredNorm() > 0.0 ? detail::any_perpendicular(axis.normalized())
                                                 : Vec3::UnitX();
  return {centre_m - s.radius_m - c.radius_m, on_axis, s.center_m + s.radius_m * normal, normal};
}

CellDistance capsule_obstacle_distance(const Capsule& c, const ObstacleShape& shape) noexcept {
  return std::visit(Overloaded{
                        [&](const Sphere& s) { return capsule_sphere_cell_distance(c, s); },
                        [&](const Cuboid& b) { return capsule_cuboid_distance(c, b); },
                        [&](const Cylinder& y) { return capsule_cylinder_distance(c, y); },
                        [&](const Capsule& o) { return capsule_capsule_cell_distance(c, o); },
                        [&](const HalfSpace& h) { return capsule_half_space_distance(c, h); },
                        [&](const MeshShape& m) { return capsule_mesh_distance(c, *m.mesh); },
                    },
                    shape);
}

}  // namespace apfstar
