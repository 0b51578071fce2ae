// The `mesh` form of a scenario's obstacle: a mesh file read by assimp (io/mesh_file.hpp) or the
// triangles written in place, placed in the cell (docs/file-formats.md). Internal to src/io.
#pragma once

#include <string>

#include "apfstar/geometry/obstacle.hpp"
#include "yaml_fields.hpp"

namespace apfstar::io {

/// The shape of the obstacle entry f (`{mesh: {...}, bounding, name}`); a relative file is read
/// from `folder`. Raises InputError naming the key.
[[nodiscard]] ObstacleShape mesh_shape(const Field& f, const std::string& folder);

}  // namespace apfstar::io
