// Mesh files through assimp (Debian's libassimp): read the bytes with the caps, import from
// memory, collect the triangles placed by the node transforms, weld equal positions, check.
#include "apfstar/io/mesh_file.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "apfstar/core/error.hpp"
#include "apfstar/core/number_text.hpp"

namespace apfstar {
namespace {

std::string mib(std::uintmax_t bytes) {
  return number_text(static_cast<double>(bytes) / (1024.0 * 1024.0), 3) + " MiB";
}

std::string number(double x) { return number_text(x); }

/// The file's bytes, refused before reading when over the cap (a pipe reports no size: counted).
std::string read_bytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the mesh file for reading");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const auto too_large = [&](std::uintmax_t bytes) {
    return InputError(path + ": the mesh file is " + mib(bytes) + ", more than the limit of " + mib(kMaxMeshFileBytes) +
                      " for a mesh file");
  };
  if (!ec && size > kMaxMeshFileBytes) throw too_large(size);
  std::string bytes;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    bytes.append(buf, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > kMaxMeshFileBytes) throw too_large(bytes.size());
  }
  if (in.bad()) throw InputError(path + ": error while reading the mesh file");
  if (bytes.empty()) throw InputError(path + ": the mesh file is empty");
  return bytes;
}

/// Bit patterns of a position, for welding equal ones (0.0 and -0.0 are one position).
struct PositionHash {
  std::size_t operator()(const std::array<double, 3>& p) const noexcept {
    std::size_t h = 0;
    for (const double x : p) {
      const double v = x == 0.0 ? 0.0 : x;
      std::uint64_t bits = 0;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 0x100000001b3ull + 0x9e3779b97f4a7c15ull;
    }
    return h;
  }
};

}  // namespace

TriangleMesh read_mesh_file(const std::string& path, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("read_mesh_file: scale must be > 0");
  const std::string bytes = read_bytes(path);
  Assimp::Importer importer;
  // The extension tells assimp the format; the content decides between ASCII and binary STL.
  std::string hint = std::filesystem::path(path).extension().string();
  if (!hint.empty() && hint[0] == '.') hint.erase(0, 1);
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), aiProcess_Triangulate, hint.c_str());
  if (!scene) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "assimp could not read it";
    throw InputError(path + ": not a mesh file assimp can read: " + why);
  }

  TriangleMesh out;
  std::unordered_map<std::array<double, 3>, std::uint32_t, PositionHash> ids;
  std::size_t triangles = 0;
  std::size_t zero_area = 0;
  // The nodes with their accumulated transforms (an explicit stack: a file's node depth is its own).
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> todo;
  if (scene->mRootNode) todo.emplace_back(scene->mRootNode, scene->mRootNode->mTransformation);
  while (!todo.empty()) {
    const aiNode* node = todo.back().first;
    const aiMatrix4x4 transform = todo.back().second;
    todo.pop_back();
    for (unsigned c = 0; c < node->mNumChildren; ++c) {
      todo.emplace_back(node->mChildren[c], transform * node->mChildren[c]->mTransformation);
    }
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      if (node->mMeshes[k] >= scene->mNumMeshes) continue;
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
      std::vector<std::uint32_t> local(mesh->mNumVertices);
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D raw = mesh->mVertices[v];
        const aiVector3D p = transform * raw;
        const Vec3 x = scale * Vec3(p.x, p.y, p.z);
        const auto where = [&] {
          return "vertex " + std::to_string(v) + " of mesh " + std::to_string(node->mMeshes[k]) + " (" + number(raw.x) +
                 ", " + number(raw.y) + ", " + number(raw.z) + ")";
        };
        if (!x.allFinite()) throw InputError(path + ": " + where() + " is not finite");
        if (x.cwiseAbs().maxCoeff() > kMaxMeshCoordinate_m) {
          throw InputError(path + ": " + where() + " is beyond the bound of " + number(kMaxMeshCoordinate_m) +
                           " m on coordinates after scaling by " + number(scale));
        }
        const auto [it, fresh] =
            ids.emplace(std::array<double, 3>{x.x(), x.y(), x.z()}, static_cast<std::uint32_t>(out.vertices_m.size()));
        if (fresh) out.vertices_m.push_back(x);
        local[v] = it->second;
      }
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines: no surface
        const unsigned* i = face.mIndices;
        if (i[0] >= mesh->mNumVertices || i[1] >= mesh->mNumVertices || i[2] >= mesh->mNumVertices) continue;
        if (++triangles > kMaxMeshTriangles) {
          throw InputError(path + ": more than the limit of " + std::to_string(kMaxMeshTriangles) +
                           " triangles for a mesh");
        }
        const std::array<std::uint32_t, 3> t{local[i[0]], local[i[1]], local[i[2]]};
        zero_area += is_zero_area_triangle(out.vertices_m[t[0]], out.vertices_m[t[1]], out.vertices_m[t[2]]);
        out.triangles.push_back(t);
      }
    }
  }
  if (out.triangles.empty())
    throw InputError(path + ": no triangles in the mesh file (only points or lines, or no mesh)");
  if (zero_area == out.triangles.size()) {
    throw InputError(path + ": all " + std::to_string(zero_area) + " triangles have zero area (no surface)");
  }
  // Only the vertices some triangle uses (a file may list others).
  std::vector<std::uint32_t> remap(out.vertices_m.size(), UINT32_MAX);
  TriangleMesh used;
  for (auto& t : out.triangles) {
    for (std::uint32_t& v : t) {
      if (remap[v] == UINT32_MAX) {
        remap[v] = static_cast<std::uint32_t>(used.vertices_m.size());
        used.vertices_m.push_back(out.vertices_m[v]);
      }
      v = remap[v];
    }
  }
  used.triangles = std::move(out.triangles);
  return used;
}

}  // namespace apfstar
