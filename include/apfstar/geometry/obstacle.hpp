// One obstacle of a robot cell: an exact shape and an optional name. The sphere is the paper's
// (Eq. 3: a box or a point set given in a scenario becomes its bounding sphere there); cuboids,
// cylinders, capsules and half-spaces are the cell shapes of cell_shapes.hpp. Metres.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "apfstar/geometry/cell_distance.hpp"
#include "apfstar/geometry/cell_shapes.hpp"
#include "apfstar/geometry/obstacle_motion.hpp"
#include "apfstar/geometry/shapes.hpp"
#include "apfstar/geometry/triangle_mesh.hpp"

namespace apfstar {

/// A triangle mesh placed in the cell (its vertices in the base frame), shared: a mesh and its
/// hierarchy are built once and copied by reference with the scenario and the model.
struct MeshShape {
  std::shared_ptr<const MeshObstacle> mesh;
  std::string file;  ///< the mesh file as the scenario names it (for messages and the viewer)
};

/// The shapes an obstacle can have. The order is the scenario file's and the viewer's.
using ObstacleShape = std::variant<Sphere, Cuboid, Cylinder, Capsule, HalfSpace, MeshShape>;

struct Obstacle {
  ObstacleShape shape;
  std::string name;  ///< empty when the scenario gives none
  /// How it moves in `apfstar simulate` (obstacle_motion.hpp); none: it stands still.
  std::optional<ObstacleMotion> motion = std::nullopt;
};

/// Spheres as unnamed obstacles (the paper's scenes).
[[nodiscard]] std::vector<Obstacle> sphere_obstacles(const std::vector<Sphere>& spheres);

/// "sphere", "cuboid", "cylinder", "capsule", "plane" or "mesh": the scenario file's key.
[[nodiscard]] const char* shape_kind(const ObstacleShape& shape) noexcept;

/// "obstacle 3" or "obstacle 3 ('table')", the index counted from 1 as in every message.
[[nodiscard]] std::string obstacle_label(const Obstacle& obstacle, int index);

/// The smallest sphere this module knows around the shape (exact for spheres, capsules, cuboids
/// and cylinders; a mesh's from MeshObstacle), or none for an unbounded half-space.
[[nodiscard]] std::optional<Sphere> enclosing_sphere(const ObstacleShape& shape) noexcept;

/// The point a motion moves (obstacle_motion.hpp): a sphere's or cuboid's centre, a cylinder's or
/// capsule's axis midpoint, a half-space's point, a mesh's bounding-sphere centre.
[[nodiscard]] Vec3 reference_point(const ObstacleShape& shape) noexcept;

/// The obstacle's shape at time t_s: translated by its motion (the shape itself when it has none).
[[nodiscard]] ObstacleShape shape_at(const Obstacle& obstacle, double t_s);

/// The shape after the rigid motion x -> rotation x + translation_m (rotation orthonormal with
/// determinant +1): a robot mounted in a cell sees the cell this way in its base frame, and a
/// moving obstacle is its shape moved. A mesh is placed anew (its hierarchy rebuilt).
[[nodiscard]] ObstacleShape moved(const ObstacleShape& shape, const Mat3& rotation, const Vec3& translation_m);

/// Capsule to obstacle in cell_distance.hpp's convention (the signed distance, the capsule's
/// axis point, the obstacle's surface point nearest to it, the outward normal there), for every
/// shape: the one entry the collision model's closest points and the fields' gradients use.
[[nodiscard]] CellDistance capsule_obstacle_distance(const Capsule& c, const ObstacleShape& shape) noexcept;

/// Capsule to sphere in that convention: capsule_sphere_distance, with the sphere's surface point
/// and the normal (across the axis when the axis passes through the centre).
[[nodiscard]] CellDistance capsule_sphere_cell_distance(const Capsule& c, const Sphere& s) noexcept;

}  // namespace apfstar
