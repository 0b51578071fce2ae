#include "apfstar/geometry/mesh_primitives.hpp"

#include <cmath>
#include <cstdint>

namespace apfstar {

TriangleMesh torus_mesh(double big_r, double r, int nu, int nv, const Vec3& centre) {
  TriangleMesh m;
  for (int i = 0; i < nu; ++i) {
    const double u = 2.0 * kPi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double v = 2.0 * kPi * j / nv;
      m.vertices_m.push_back(centre + Vec3((big_r + r * std::cos(v)) * std::cos(u),
                                           (big_r + r * std::cos(v)) * std::sin(u), r * std::sin(v)));
    }
  }
  const auto id = [&](int i, int j) { return static_cast<std::uint32_t>(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return m;
}

}  // namespace apfstar
