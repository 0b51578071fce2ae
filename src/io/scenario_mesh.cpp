#include "scenario_mesh.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "apfstar/geometry/bounding.hpp"
#include "apfstar/io/mesh_file.hpp"

namespace apfstar::io {
namespace {

/// `{vertices: [[x, y, z], ...], triangles: [[i, j, k], ...]}` of an inline mesh (what a
/// generated scene or a JSON request carries instead of a file), with the files' caps and checks.
TriangleMesh inline_mesh(const Field& m, double scale) {
  const Field v = m["vertices"];
  const Field t = m["triangles"];
  const std::size_t nv = v.size(), nt = t.size();
  if (nt == 0) t.fail("no triangles: an inline mesh needs at least one");
  if (nt > kMaxMeshTriangles || nv > 3 * kMaxMeshTriangles) {
    t.fail("more than the limit of " + std::to_string(kMaxMeshTriangles) + " triangles for a mesh");
  }
  TriangleMesh mesh;
  mesh.vertices_m.reserve(nv);
  for (std::size_t i = 0; i < nv; ++i) mesh.vertices_m.push_back(scale * v.at(i).point_m());
  std::size_t zero_area = 0;
  for (std::size_t i = 0; i < nt; ++i) {
    const Field ti = t.at(i);
    (void)ti.numbers(3);
    std::array<std::uint32_t, 3> tri{};
    for (std::size_t k = 0; k < 3; ++k) {
      const double x = ti.at(k).number();
      if (x != std::floor(x) || x < 0 || x >= static_cast<double>(nv)) {
        std::ostringstream why;
        why << "a vertex index must be a whole number from 0 to " << nv - 1 << " (the " << nv << " vertices), got "
            << x;
        ti.at(k).fail(why.str());
      }
      tri[k] = static_cast<std::uint32_t>(x);
    }
    zero_area += is_zero_area_triangle(mesh.vertices_m[tri[0]], mesh.vertices_m[tri[1]], mesh.vertices_m[tri[2]]);
    mesh.triangles.push_back(tri);
  }
  if (zero_area == nt) t.fail("all " + std::to_string(nt) + " triangles have zero area (no surface)");
  return mesh;
}

}  // namespace

/// `bounding: sphere` gives the paper's bounding sphere of the vertices instead (the smallest
/// enclosing one, as for `points`).
ObstacleShape mesh_shape(const Field& f, const std::string& folder) {
  f.only_keys({"mesh", "bounding", "name", "motion"});
  const Field m = f["mesh"];
  m.only_keys({"file", "vertices", "triangles", "position", "orientation", "scale"});
  const bool in_place = m.has("vertices") || m.has("triangles");
  if (in_place == m.has("file")) {
    m.fail("give either 'file' (a mesh file) or 'vertices' and 'triangles' (the mesh in place), not both");
  }
  const Vec3 position = m.has("position") ? m["position"].point_m() : Vec3::Zero();
  const Mat3 rotation = m.has("orientation") ? unit_quaternion(m["orientation"]).toRotationMatrix() : Mat3::Identity();
  const double scale = m.has("scale") ? m["scale"].positive() : 1.0;
  bool bounding_sphere = false;
  if (f.has("bounding")) {
    const std::string b = f["bounding"].text();
    if (b != "sphere" && b != "none") f["bounding"].fail("expected 'sphere' or 'none', got '" + b + "'");
    bounding_sphere = b == "sphere";
  }
  TriangleMesh mesh;
  std::string file = "(in place)", path = file;
  if (in_place) {
    mesh = inline_mesh(m, scale);
  } else {
    file = m["file"].text();
    if (file.empty()) m["file"].fail("the mesh file name is empty");
    path = file[0] == '/' || folder.empty() ? file : folder + "/" + file;
    try {
      mesh = read_mesh_file(path, scale);
    } catch (const InputError& e) {
      m["file"].fail(e.what());
    }
  }
  for (Vec3& v : mesh.vertices_m) v = position + rotation * v;
  if (bounding_sphere) return minimal_enclosing_sphere(mesh.vertices_m);
  try {
    return MeshShape{std::make_shared<const MeshObstacle>(mesh), file};
  } catch (const std::invalid_argument& e) {
    m.fail(path + ": " + e.what());
  }
}

}  // namespace apfstar::io
