// Triangle-mesh obstacles: a mesh (value type), the obstacle built from it once (a bounding-volume
// hierarchy, closedness, the bounding sphere) and the exact capsule-to-mesh distance in
// cell_distance.hpp's convention. Metres. Reading mesh files is apfstar/io/mesh_file.hpp.
//
// Building (MeshObstacle's constructor, O(n log n) in the triangles)
// - Triangles of zero area are dropped: those whose height is at most 1e-12 of their longest
//   edge (repeated or collinear vertices). They carry no surface, and dropping them keeps every
//   kept triangle's normal defined.
// - Topology is read from vertex POSITIONS: vertices with bit-identical coordinates are one
//   vertex (an STL file repeats each vertex in every triangle that uses it).
// - The mesh is closed when every edge is shared by exactly two triangles, traversed in opposite
//   directions. A mesh whose every edge is shared by exactly two triangles but whose orientation
//   is inconsistent is repaired: triangles are flipped, breadth first over each connected
//   component, to agree with their neighbours (flipped_triangles() counts them). If a component
//   cannot be made consistent (non-orientable, e.g. a Moebius-like patch), the mesh is open.
//   Each closed component is then turned so that its signed volume is positive (normals
//   outward). (A hollow solid's inner shell is therefore turned outward too: that changes only
//   the normal reported at an exact touch of that shell; inside and outside are decided by ray
//   parity below, which does not use orientation.) An edge used by one triangle or by three or
//   more makes the mesh open.
// - A closed mesh is a solid: every point it encloses is an obstacle. An open mesh is a shell:
//   only its surface is.
//
// The distance (capsule_mesh_distance): distance_m = min over the capsule's axis of the mesh's
// sdf, minus the capsule's radius r, where
// - open mesh: sdf(x) = the unsigned distance from x to the surface;
// - closed mesh: sdf(x) = that distance outside, minus it inside.
// Apart (the axis does not meet the solid / the shell) the value is exact: the closest points of
// the axis segment and each triangle in closed form (the segment crosses the triangle, or the
// minimum is between an end point and the triangle or between the segment and one of the three
// edges: Ericson, Real-Time Collision Detection 5.1.5, 5.1.9), no sampling, no iteration.
// When the axis meets a closed mesh's solid the value is <= -r (the SIGN is exact, up to the
// rounding of points within ~1e-15 m of the surface):
//   -r - max(depth(a), depth(b)), depth(x) = the distance from x to the surface if the end point
//   x is inside, else 0;
// that is minus the depth of the deeper of the axis's end points, the deepest evaluated axis
// points (so a lower bound on the true depth: a link through a thin plate with both ends outside
// reports -r). Inside/outside of a point is by ray parity: three rays in fixed, non-axis
// directions, each crossing counted with Moeller-Trumbore through the hierarchy, and the majority
// of the three verdicts taken (a ray through an edge or vertex can count a crossing twice; three
// rays in general directions do not all do so).
// An open mesh met by the axis gives -r exactly (its sdf is 0 there).
//
// Pruning: capsule_mesh_distance(c, mesh, limit_m) is exact whenever the true distance_m is below
// limit_m; otherwise it returns some value >= limit_m (the hierarchy skips every box, and a leaf
// every triangle, whose lower bound on its distance from the axis is at least min(limit_m + r,
// the best triangle so far); the bounds are true ones: the gap between the axis's box and the
// node's, a separating axis through the node's (triangle's) centre, the triangle's plane).
// limit_m = infinity (the default) always gives the exact value. Preconditions: limit_m >= 0, a finite capsule.
//
// Witnesses (CellDistance): on_first_m the axis point, on_second_m the surface point nearest to
// it, normal the direction that moves the link out: (on_first - on_second) / |...| apart, the way
// to the nearest surface point from a deep end point inside, and the triangle's outward normal
// when the axis touches the surface (for an open mesh, turned to the side of the axis's
// midpoint). on_first = on_second + (distance + r) normal in every case, but one: when the value
// returned is >= limit_m because everything was pruned, on_first is the axis's end a, on_second
// the nearest point of the bounding sphere and the normal from the sphere's centre to a.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "apfstar/core/types.hpp"
#include "apfstar/geometry/cell_distance.hpp"
#include "apfstar/geometry/shapes.hpp"

namespace apfstar {

/// A triangle mesh: vertices in metres, triangles as index triples into them (counter-clockwise
/// seen from outside for a solid, though the obstacle repairs a consistent inward or mixed
/// orientation, see the header).
struct TriangleMesh {
  std::vector<Vec3> vertices_m;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// True for a triangle of zero area: its height at most 1e-12 of its longest edge.
[[nodiscard]] bool is_zero_area_triangle(const Vec3& a, const Vec3& b, const Vec3& c) noexcept;

/// A triangle mesh as an obstacle: its kept triangles, a bounding-volume hierarchy (axis-aligned
/// boxes, median split on the longest axis, up to 4 triangles a leaf), whether it is closed, its
/// bounding sphere. Immutable once built; queries are const and thread-safe.
class MeshObstacle {
 public:
  /// Builds the obstacle (see the header). Throws std::invalid_argument for an index out of
  /// range, a vertex that is not finite, or no triangle of non-zero area (apfstar/io/
  /// mesh_file.hpp refuses those files with an InputError first).
  explicit MeshObstacle(const TriangleMesh& mesh);

  /// The same obstacle placed: every vertex v becomes position_m + scale * rotation * v (rotation
  /// orthonormal with determinant +1, scale > 0; std::invalid_argument otherwise).
  [[nodiscard]] MeshObstacle placed(const Vec3& position_m, const Mat3& rotation, double scale) const;

  /// Every edge shared by exactly two triangles with opposite orientation (after the repair).
  [[nodiscard]] bool closed() const noexcept { return closed_; }
  /// The kept triangles, in hierarchy order, oriented outward when closed.
  [[nodiscard]] const TriangleMesh& mesh() const noexcept { return mesh_; }
  [[nodiscard]] std::size_t triangle_count() const noexcept { return mesh_.triangles.size(); }
  /// Zero-area triangles dropped at build.
  [[nodiscard]] std::size_t dropped_triangles() const noexcept { return dropped_; }
  /// Triangles flipped to make the orientation consistent and outward.
  [[nodiscard]] std::size_t flipped_triangles() const noexcept { return flipped_; }
  /// A sphere holding every kept triangle: the centre of their vertices' box, the farthest vertex.
  [[nodiscard]] const Sphere& bounding_sphere() const noexcept { return sphere_; }
  /// The kept triangles' axis-aligned bounding box (widened by ~1e-14 of its size, so that it holds
  /// them after rounding).
  [[nodiscard]] Box bounds() const noexcept {
    return {nodes_.front().centre - nodes_.front().half, nodes_.front().centre + nodes_.front().half};
  }
  /// Total area of the kept triangles, m^2.
  [[nodiscard]] double area_m2() const noexcept { return area_m2_; }
  /// Enclosed volume, m^3 (closed meshes; 0 for an open one).
  [[nodiscard]] double volume_m3() const noexcept { return volume_m3_; }

  /// Closed meshes: is p inside the solid (ray parity, the majority of three rays)? Always
  /// false for an open mesh. A point on the surface may answer either.
  [[nodiscard]] bool contains(const Vec3& p) const noexcept;

  /// The nearest point of the surface to the segment a + t d, t in [0, 1], if nearer than
  /// bound_m (exact); found = false when nothing is nearer than bound_m.
  struct Nearest {
    bool found = false;
    double distance_m = std::numeric_limits<double>::infinity();
    Vec3 on_segment_m = Vec3::Zero();
    Vec3 on_surface_m = Vec3::Zero();
    std::uint32_t triangle = 0;  ///< index into mesh().triangles
  };
  [[nodiscard]] Nearest nearest(const Vec3& a, const Vec3& d,
                                double bound_m = std::numeric_limits<double>::infinity()) const noexcept;

  /// Axis-surface distances below this (~1e-9 of the mesh's extent) may hide a crossing lost to
  /// rounding: capsule_mesh_distance then tests both ends' sides.
  [[nodiscard]] double touch_tolerance_m() const noexcept { return touch_m_; }

  /// Unit outward normal of kept triangle i (mesh().triangles[i]).
  [[nodiscard]] const Vec3& normal(std::uint32_t i) const noexcept { return tris_[i].normal; }

 private:
  struct Node {
    Vec3 centre = Vec3::Zero();  ///< the box: centre +- half
    Vec3 half = Vec3::Zero();
    std::uint32_t first = 0;  ///< leaf: first triangle; inner: the right child (the left is the next node)
    std::uint32_t count = 0;  ///< leaf: triangles in it (> 0); inner: 0
  };
  struct Tri {
    Vec3 a, b, c;
    Vec3 normal;  ///< unit, outward when closed
    Vec3 centre;  ///< the centroid (the cheap lower bound's separating axis runs through it)
  };

  MeshObstacle() = default;
  void build(const TriangleMesh& mesh);
  [[nodiscard]] int crossings(const Vec3& p, const Vec3& dir) const noexcept;

  TriangleMesh mesh_;
  std::vector<Tri> tris_;
  std::vector<Node> nodes_;
  Sphere sphere_;
  bool closed_ = false;
  std::size_t dropped_ = 0;
  std::size_t flipped_ = 0;
  double area_m2_ = 0.0;
  double volume_m3_ = 0.0;
  double touch_m_ = 0.0;  ///< below this axis-surface distance both ends' sides are tested
};

/// Capsule to mesh obstacle, in cell_distance.hpp's convention (see the header): exact below
/// limit_m, some value >= limit_m otherwise.
[[nodiscard]] CellDistance capsule_mesh_distance(const Capsule& c, const MeshObstacle& mesh,
                                                 double limit_m = std::numeric_limits<double>::infinity()) noexcept;

}  // namespace apfstar
