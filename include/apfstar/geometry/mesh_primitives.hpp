// Triangle meshes made in code: the ring part of generated cells (apfstar scenes --kind cell),
// and inputs of the mesh tests and benchmarks. Metres.
#pragma once

#include "apfstar/core/types.hpp"
#include "apfstar/geometry/triangle_mesh.hpp"

namespace apfstar {

/// A torus about z: tube radius r at distance big_r from the axis, nu x nv quads, 2 nu nv
/// triangles, outward. Not convex: a ring part, whose hole and inner side exercise the
/// hierarchy's pruning and the parity rays. Requires nu, nv >= 3 and 0 < r < big_r.
[[nodiscard]] TriangleMesh torus_mesh(double big_r, double r, int nu, int nv, const Vec3& centre = Vec3::Zero());

}  // namespace apfstar
