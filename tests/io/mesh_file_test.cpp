// read_mesh_file (io/mesh_file.hpp): small files of each format written at run time (ASCII and
// binary STL, OBJ, PLY), read back and checked against hand values (vertex and triangle counts,
// closedness, volume and area through MeshObstacle); and every bad case of docs/errors.md's
// E-MESH-* with its message.
#include "apfstar/io/mesh_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "mesh_shapes.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

namespace fs = std::filesystem;
using test::error_of;

std::string write(const std::string& dir, const std::string& name, const std::string& bytes) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

/// The triangles of m as facets of an ASCII STL.
std::string ascii_stl(const TriangleMesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "solid part\n";
  for (const auto& t : m.triangles) {
    s << "  facet normal 0 0 0\n    outer loop\n";
    for (const std::uint32_t v : t) {
      const Vec3& p = m.vertices_m[v];
      s << "      vertex " << p.x() << " " << p.y() << " " << p.z() << "\n";
    }
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid part\n";
  return s.str();
}

/// A binary STL: an 80-byte header, the count, 50 bytes a triangle (normal, three vertices, attribute).
std::string binary_stl(const std::vector<std::array<Vec3, 3>>& tris) {
  std::string out(80, '\0');
  std::memcpy(out.data(), "binary part", 11);
  const auto put = [&](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
  const auto count = static_cast<std::uint32_t>(tris.size());
  put(&count, 4);
  for (const auto& t : tris) {
    const float zero[3] = {0, 0, 0};
    put(zero, 12);
    for (const Vec3& p : t) {
      const float f[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
      put(f, 12);
    }
    const std::uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return out;
}

std::vector<std::array<Vec3, 3>> corners(const TriangleMesh& m) {
  std::vector<std::array<Vec3, 3>> out;
  for (const auto& t : m.triangles) out.push_back({m.vertices_m[t[0]], m.vertices_m[t[1]], m.vertices_m[t[2]]});
  return out;
}

/// The cube [0, 1000]^3 in millimetres as quads (OBJ counts vertices from 1).
const char* kObjCubeMm =
    "# a cube, 1000 mm\n"
    "v 0 0 0\nv 1000 0 0\nv 0 1000 0\nv 1000 1000 0\nv 0 0 1000\nv 1000 0 1000\nv 0 1000 1000\nv 1000 1000 1000\n"
    "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";

/// The same cube without its top (z = 1000) face: an open box.
const char* kObjOpenBoxMm =
    "v 0 0 0\nv 1000 0 0\nv 0 1000 0\nv 1000 1000 0\nv 0 0 1000\nv 1000 0 1000\nv 0 1000 1000\nv 1000 1000 1000\n"
    "f 1 3 4 2\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";

/// A tetrahedron (0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1): volume 1/6.
const char* kPlyTetrahedron =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
    "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

/// A unit cube as a PLY with quad faces.
const char* kPlyCube =
    "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 6\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
    "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

class MeshFile : public testing::Test {
 protected:
  void SetUp() override { dir_ = test::temp_dir("mesh_file"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(MeshFile, AsciiAndBinaryStlOfACube) {
  const TriangleMesh cube = test::cube_mesh(0.5);
  for (const std::string& path :
       {write(dir_, "cube_ascii.stl", ascii_stl(cube)), write(dir_, "cube_binary.stl", binary_stl(corners(cube)))}) {
    const TriangleMesh m = read_mesh_file(path);
    EXPECT_EQ(m.vertices_m.size(), 8u) << path;  // welded: an STL repeats every vertex
    EXPECT_EQ(m.triangles.size(), 12u) << path;
    const MeshObstacle o(m);
    EXPECT_TRUE(o.closed()) << path;
    EXPECT_NEAR(o.volume_m3(), 1.0, 1e-12) << path;
    EXPECT_NEAR(o.area_m2(), 6.0, 1e-12) << path;
    EXPECT_TRUE(o.contains(Vec3(0.1, 0.2, -0.3))) << path;
  }
}

TEST_F(MeshFile, ObjInMillimetresScaledToMetres) {
  const TriangleMesh m = read_mesh_file(write(dir_, "cube.obj", kObjCubeMm), 0.001);
  EXPECT_EQ(m.vertices_m.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);  // six quads, triangulated
  const MeshObstacle o(m);
  EXPECT_TRUE(o.closed());
  EXPECT_NEAR(o.volume_m3(), 1.0, 1e-9);
  EXPECT_NEAR(o.bounds().max_m.x(), 1.0, 1e-9);
  // A point 0.25 m above the top face.
  EXPECT_NEAR(capsule_mesh_distance({{0.5, 0.5, 1.25}, {0.5, 0.5, 1.25}, 0.0}, o).distance_m, 0.25, 1e-9);
}

TEST_F(MeshFile, ObjOpenBoxIsAShell) {
  const MeshObstacle o(read_mesh_file(write(dir_, "box.obj", kObjOpenBoxMm), 0.001));
  EXPECT_EQ(o.triangle_count(), 10u);
  EXPECT_FALSE(o.closed());
  EXPECT_NEAR(o.area_m2(), 5.0, 1e-9);
  EXPECT_NEAR(o.volume_m3(), 0.0, 0.0);
  // Inside the box, 0.5 m from every wall and the bottom: apart.
  EXPECT_NEAR(capsule_mesh_distance({{0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, 0.1}, o).distance_m, 0.4, 1e-9);
}

TEST_F(MeshFile, PlyTetrahedronAndCube) {
  const TriangleMesh tet = read_mesh_file(write(dir_, "tet.ply", kPlyTetrahedron));
  EXPECT_EQ(tet.vertices_m.size(), 4u);
  EXPECT_EQ(tet.triangles.size(), 4u);
  const MeshObstacle t(tet);
  EXPECT_TRUE(t.closed());
  EXPECT_NEAR(t.volume_m3(), 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(t.area_m2(), 1.5 + std::sqrt(3.0) / 2.0, 1e-12);
  const MeshObstacle cube(read_mesh_file(write(dir_, "cube.ply", kPlyCube), 2.0));
  EXPECT_EQ(cube.triangle_count(), 12u);
  EXPECT_TRUE(cube.closed());
  EXPECT_NEAR(cube.volume_m3(), 8.0, 1e-12);
}

TEST_F(MeshFile, ZeroAreaTrianglesAreKeptForTheObstacleToDrop) {
  TriangleMesh cube = test::cube_mesh(0.5);
  auto tris = corners(cube);
  tris.push_back({Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.2, 0, 0)});  // collinear
  const TriangleMesh m = read_mesh_file(write(dir_, "degenerate.stl", binary_stl(tris)));
  EXPECT_EQ(m.triangles.size(), 13u);
  const MeshObstacle o(m);
  EXPECT_EQ(o.dropped_triangles(), 1u);
  EXPECT_TRUE(o.closed());
}

/// Bad files: the message names the file and says what and why (docs/errors.md, E-MESH-*).
TEST_F(MeshFile, BadFilesAreRefusedWithTheirMessage) {
  const auto message = [](const std::string& path, double scale = 1.0) {
    return error_of([&] { (void)read_mesh_file(path, scale); });
  };
  const auto matches = [](const std::string& text, const std::string& pattern) {
    return std::regex_search(text, std::regex(pattern));
  };
  // E-MESH-01: missing, a folder.
  const std::string missing = dir_ + "/missing.stl";
  EXPECT_EQ(message(missing), missing + ": cannot open the mesh file for reading");
  EXPECT_EQ(message(dir_), dir_ + ": is a folder, not a mesh file");
  // E-MESH-02: empty.
  const std::string empty = write(dir_, "empty.stl", "");
  EXPECT_EQ(message(empty), empty + ": the mesh file is empty");
  // E-MESH-03: over 64 MiB (a sparse file: no 64 MiB written).
  const std::string big = write(dir_, "big.stl", "solid x\n");
  fs::resize_file(big, kMaxMeshFileBytes + 1);
  EXPECT_TRUE(matches(message(big), "^" + big + ": the mesh file is 64 MiB, more than the limit of 64 MiB"))
      << message(big);
  // E-MESH-04: not a mesh (assimp's reason quoted).
  const std::string text = write(dir_, "notes.stl", "these are my notes, not a mesh\n");
  EXPECT_TRUE(matches(message(text), "^" + text + ": not a mesh file assimp can read: .+")) << message(text);
  const std::string unknown = write(dir_, "part.xyz123", "hello");
  EXPECT_TRUE(matches(message(unknown), "^" + unknown + ": not a mesh file assimp can read: .+")) << message(unknown);
  // E-MESH-05: no triangles (an OBJ of lines only).
  const std::string lines = write(dir_, "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  EXPECT_TRUE(matches(message(lines), "^" + lines + ": no triangles in the mesh file")) << message(lines);
  // E-MESH-06: NaN and infinite vertices.
  auto tris = corners(test::cube_mesh(0.5));
  tris[3][1].y() = std::numeric_limits<double>::quiet_NaN();
  const std::string nan = write(dir_, "nan.stl", binary_stl(tris));
  EXPECT_TRUE(matches(message(nan), "^" + nan + ": vertex [0-9]+ of mesh 0 \\(.*nan.*\\) is not finite"))
      << message(nan);
  tris[3][1].y() = std::numeric_limits<double>::infinity();
  const std::string inf = write(dir_, "inf.stl", binary_stl(tris));
  EXPECT_TRUE(matches(message(inf), "^" + inf + ": vertex [0-9]+ of mesh 0 \\(.*inf.*\\) is not finite"))
      << message(inf);
  // E-MESH-07: beyond 1000 m after scaling (a millimetre file read as metres).
  const std::string far = write(dir_, "cube_mm.obj", kObjCubeMm);
  EXPECT_TRUE(matches(message(far, 2.0),
                      "^" + far +
                          ": vertex [0-9]+ of mesh 0 \\([0-9, ]*1000[0-9, ]*\\) is beyond the bound of 1000 m "
                          "on coordinates after scaling by 2"))
      << message(far, 2.0);
  EXPECT_NO_THROW((void)read_mesh_file(far, 1.0));  // 1000 m itself is within the bound
  // E-MESH-08: only zero-area triangles.
  const std::string flat =
      write(dir_, "flat.stl",
            binary_stl({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)}, {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 1, 0)}}));
  EXPECT_EQ(message(flat), flat + ": all 2 triangles have zero area (no surface)");
  // E-MESH-09: more than 200,000 triangles (10 MB of binary STL).
  std::vector<std::array<Vec3, 3>> many(kMaxMeshTriangles + 1);
  for (std::size_t i = 0; i < many.size(); ++i) {
    const std::size_t column = i % 1000;
    const std::size_t row = i / 1000;  // a grid of 1000 columns
    const double x = 1e-3 * static_cast<double>(column);
    const double y = 1e-3 * static_cast<double>(row);
    many[i] = {Vec3(x, y, 0), Vec3(x + 1e-3, y, 0), Vec3(x, y + 1e-3, 0)};
  }
  const std::string huge = write(dir_, "many.stl", binary_stl(many));
  EXPECT_EQ(message(huge), huge + ": more than the limit of 200000 triangles for a mesh");
  many.pop_back();
  EXPECT_EQ(read_mesh_file(write(dir_, "just_enough.stl", binary_stl(many))).triangles.size(), kMaxMeshTriangles);
  // A scale that is not > 0 is the caller's mistake.
  EXPECT_THROW((void)read_mesh_file(far, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace apfstar
