// Mesh files (STL ASCII and binary, OBJ, PLY, and the other formats assimp reads) as a
// TriangleMesh (apfstar/geometry/triangle_mesh.hpp). docs/file-formats.md, "Mesh files", states
// the format's rules and caps; docs/errors.md, E-MESH-*, the messages.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "apfstar/geometry/triangle_mesh.hpp"

namespace apfstar {

/// A mesh file larger than this is refused before it is read.
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{64} << 20;
/// At most this many triangles after triangulation (polygons are split into triangles).
inline constexpr std::size_t kMaxMeshTriangles = 200000;
/// Every vertex, after scaling, within this of the origin on each axis (the bound on every
/// coordinate of a scenario, docs/file-formats.md).
inline constexpr double kMaxMeshCoordinate_m = 1000.0;

/// Reads the mesh in `path`: every triangle of every mesh in the file (polygons triangulated,
/// points and lines ignored), each vertex placed by the file's node transforms and multiplied by
/// `scale` (file units to metres: 0.001 for a CAD file in millimetres). The vertices are as
/// assimp holds them (single precision, ~1e-7 relative). The triangles are as in the file:
/// zero-area ones are kept (MeshObstacle drops them) but a file of nothing else is refused.
///
/// Throws InputError naming the file, what and why: it cannot be opened (missing, a folder), is
/// empty, over kMaxMeshFileBytes, not a mesh assimp can read (assimp's message), has no
/// triangles, a vertex not finite or beyond kMaxMeshCoordinate_m after scaling, only zero-area
/// triangles, or more than kMaxMeshTriangles. std::invalid_argument for a scale not > 0.
[[nodiscard]] TriangleMesh read_mesh_file(const std::string& path, double scale = 1.0);

}  // namespace apfstar
