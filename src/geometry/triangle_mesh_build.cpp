// The mesh obstacle's build: drop zero-area triangles, weld, closedness and orientation, the
// hierarchy (the methods are stated in triangle_mesh.hpp; the queries are triangle_mesh.cpp).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

#include "apfstar/geometry/triangle_mesh.hpp"

namespace apfstar {
namespace {
constexpr std::uint32_t kLeafSize = 4;  ///< triangles per leaf of the hierarchy
}  // namespace

bool is_zero_area_triangle(const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  // |ab x ac| = longest * height, so height <= 1e-12 longest <=> |ab x ac| <= 1e-12 longest^2.
  return !((b - a).cross(c - a).norm() > 1e-12 * longest2);
}

MeshObstacle::MeshObstacle(const TriangleMesh& mesh) { build(mesh); }

MeshObstacle MeshObstacle::placed(const Vec3& position_m, const Mat3& rotation, double scale) const {
  if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("mesh placement: scale must be > 0");
  if (!(rotation.transpose() * rotation).isApprox(Mat3::Identity(), 1e-9) || !(rotation.determinant() > 0.0)) {
    throw std::invalid_argument("mesh placement: not a rotation");
  }
  TriangleMesh m = mesh_;
  for (Vec3& v : m.vertices_m) v = position_m + scale * (rotation * v);
  return MeshObstacle(m);
}

void MeshObstacle::build(const TriangleMesh& in) {
  const std::size_t nv = in.vertices_m.size();
  for (const Vec3& v : in.vertices_m) {
    if (!v.allFinite()) throw std::invalid_argument("mesh: a vertex is not finite");
  }
  // 1. Drop zero-area triangles.
  std::vector<std::array<std::uint32_t, 3>> tris;
  tris.reserve(in.triangles.size());
  for (const auto& t : in.triangles) {
    if (t[0] >= nv || t[1] >= nv || t[2] >= nv) throw std::invalid_argument("mesh: a vertex index is out of range");
    if (is_zero_area_triangle(in.vertices_m[t[0]], in.vertices_m[t[1]], in.vertices_m[t[2]])) continue;
    tris.push_back(t);
  }
  dropped_ = in.triangles.size() - tris.size();
  if (tris.empty()) throw std::invalid_argument("mesh: no triangle of non-zero area");
  const std::size_t nt = tris.size();

  // 2. Weld: one id per distinct position (sorted lexicographically, O(V log V)).
  std::vector<std::uint32_t> order(nv);
  std::iota(order.begin(), order.end(), 0u);
  const auto key = [&](std::uint32_t i) {
    const Vec3& v = in.vertices_m[i];
    return std::make_tuple(v.x(), v.y(), v.z());
  };
  std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) { return key(i) < key(j); });
  std::vector<std::uint32_t> canon(nv);
  for (std::size_t k = 0; k < nv; ++k) {
    canon[order[k]] = (k > 0 && key(order[k]) == key(order[k - 1])) ? canon[order[k - 1]] : order[k];
  }

  // 3. Edges: (low id, high id, triangle, forward) sorted; closed when each appears exactly twice.
  struct Edge {
    std::uint32_t lo, hi, tri;
    bool forward;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * nt);
  for (std::uint32_t i = 0; i < nt; ++i) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = canon[tris[i][k]];
      const std::uint32_t v = canon[tris[i][(k + 1) % 3]];
      edges.push_back({std::min(u, v), std::max(u, v), i, u < v});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& x, const Edge& y) { return std::tie(x.lo, x.hi, x.tri) < std::tie(y.lo, y.hi, y.tri); });
  bool watertight = true;
  std::vector<std::array<std::pair<std::uint32_t, bool>, 3>> adjacent(nt);  // (neighbour, same direction)
  std::vector<int> n_adjacent(nt, 0);
  for (std::size_t k = 0; k < edges.size() && watertight;) {
    std::size_t end = k;
    while (end < edges.size() && edges[end].lo == edges[k].lo && edges[end].hi == edges[k].hi) ++end;
    if (end - k != 2 || edges[k].tri == edges[k + 1].tri) {
      watertight = false;
      break;
    }
    const Edge& x = edges[k];
    const Edge& y = edges[k + 1];
    const bool same = x.forward == y.forward;  // the same direction: the two disagree in orientation
    adjacent[x.tri][static_cast<std::size_t>(n_adjacent[x.tri]++)] = {y.tri, same};
    adjacent[y.tri][static_cast<std::size_t>(n_adjacent[y.tri]++)] = {x.tri, same};
    k = end;
  }

  // 4. Orientation: breadth first over each component; then each component's volume positive.
  std::vector<char> flip(nt, 0);
  closed_ = watertight;
  if (watertight) {
    std::vector<int> component(nt, -1);
    std::vector<std::uint32_t> queue;
    std::vector<double> volume;
    for (std::uint32_t seed = 0; seed < nt && closed_; ++seed) {
      if (component[seed] >= 0) continue;
      const int id = static_cast<int>(volume.size());
      volume.push_back(0.0);
      component[seed] = id;
      queue.assign(1, seed);
      for (std::size_t head = 0; head < queue.size() && closed_; ++head) {
        const std::uint32_t i = queue[head];
        for (int k = 0; k < n_adjacent[i]; ++k) {
          const auto [j, same] = adjacent[i][static_cast<std::size_t>(k)];
          const char want = static_cast<char>(flip[i] ^ static_cast<char>(same));
          if (component[j] < 0) {
            component[j] = id;
            flip[j] = want;
            queue.push_back(j);
          } else if (flip[j] != want) {
            closed_ = false;  // non-orientable: a shell
            break;
          }
        }
      }
    }
    if (closed_) {
      for (std::uint32_t i = 0; i < nt; ++i) {
        const Vec3& a = in.vertices_m[tris[i][0]];
        const Vec3& b = in.vertices_m[tris[i][1]];
        const Vec3& c = in.vertices_m[tris[i][2]];
        const double v6 = a.dot(b.cross(c));
        volume[static_cast<std::size_t>(component[i])] += flip[i] ? -v6 : v6;
      }
      for (std::uint32_t i = 0; i < nt; ++i) {
        if (volume[static_cast<std::size_t>(component[i])] < 0.0) flip[i] ^= 1;
      }
    } else {
      std::fill(flip.begin(), flip.end(), 0);
    }
  }
  flipped_ = 0;
  for (std::uint32_t i = 0; i < nt; ++i) {
    if (flip[i]) {
      std::swap(tris[i][1], tris[i][2]);
      ++flipped_;
    }
  }

  // 5. Triangles with their normals, balls and centroids; area and volume.
  tris_.resize(nt);
  area_m2_ = 0.0;
  volume_m3_ = 0.0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (std::uint32_t i = 0; i < nt; ++i) {
    Tri& t = tris_[i];
    t.a = in.vertices_m[tris[i][0]];
    t.b = in.vertices_m[tris[i][1]];
    t.c = in.vertices_m[tris[i][2]];
    const Vec3 n = (t.b - t.a).cross(t.c - t.a);
    const double twice_area = n.norm();
    t.normal = n / twice_area;
    t.centre = (t.a + t.b + t.c) / 3.0;
    area_m2_ += 0.5 * twice_area;
    volume_m3_ += t.a.dot(t.b.cross(t.c)) / 6.0;
    lo = lo.cwiseMin(t.a).cwiseMin(t.b).cwiseMin(t.c);
    hi = hi.cwiseMax(t.a).cwiseMax(t.b).cwiseMax(t.c);
  }
  if (!closed_) volume_m3_ = 0.0;

  // 6. The hierarchy: median split of the centroids on the longest axis of their box.
  std::vector<std::uint32_t> idx(nt);
  std::iota(idx.begin(), idx.end(), 0u);
  nodes_.clear();
  nodes_.reserve(2 * (nt / kLeafSize + 1));
  const auto bound = [&](std::uint32_t first, std::uint32_t count, Node& node) {
    Vec3 box_lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 box_hi = -box_lo;
    for (std::uint32_t k = first; k < first + count; ++k) {
      const Tri& t = tris_[idx[k]];
      box_lo = box_lo.cwiseMin(t.a).cwiseMin(t.b).cwiseMin(t.c);
      box_hi = box_hi.cwiseMax(t.a).cwiseMax(t.b).cwiseMax(t.c);
    }
    // Widened by a few ulps of the extent, so the box bounds stay lower bounds after rounding.
    const Vec3 pad =
        1e-14 * (box_hi - box_lo) + 1e-15 * box_lo.cwiseAbs().cwiseMax(box_hi.cwiseAbs()) + Vec3::Constant(1e-300);
    node.centre = 0.5 * (box_lo + box_hi);
    node.half = 0.5 * (box_hi - box_lo) + pad;
  };
  const auto make = [&](std::uint32_t first, std::uint32_t count) {
    nodes_.push_back({});
    bound(first, count, nodes_.back());
    return static_cast<std::uint32_t>(nodes_.size() - 1);
  };
  const auto split = [&](std::uint32_t first, std::uint32_t count) {
    Vec3 clo = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 chi = -clo;
    for (std::uint32_t k = first; k < first + count; ++k) {
      clo = clo.cwiseMin(tris_[idx[k]].centre);
      chi = chi.cwiseMax(tris_[idx[k]].centre);
    }
    Eigen::Index axis = 0;
    (chi - clo).maxCoeff(&axis);
    const std::uint32_t half = count / 2;
    std::nth_element(idx.begin() + first, idx.begin() + first + half, idx.begin() + first + count,
                     [&](std::uint32_t i, std::uint32_t j) { return tris_[i].centre[axis] < tris_[j].centre[axis]; });
    return half;
  };
  // Iterative depth-first build with an explicit stack (the left child is always the next node).
  struct Pending {
    std::uint32_t parent, first, count;  // parent: the node whose right child this is (or none)
    bool right;
  };
  std::vector<Pending> stack{{0, 0, static_cast<std::uint32_t>(nt), false}};
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    const std::uint32_t node = make(p.first, p.count);
    if (p.right) nodes_[p.parent].first = node;
    if (p.count <= kLeafSize) {
      nodes_[node].first = p.first;
      nodes_[node].count = p.count;
      continue;
    }
    const std::uint32_t half = split(p.first, p.count);
    nodes_[node].count = 0;
    stack.push_back({node, p.first + half, p.count - half, true});
    stack.push_back({node, p.first, half, false});
  }
  // Triangles in hierarchy order, so a leaf's are contiguous.
  std::vector<Tri> ordered(nt);
  mesh_.vertices_m = in.vertices_m;
  mesh_.triangles.resize(nt);
  for (std::uint32_t k = 0; k < nt; ++k) {
    ordered[k] = tris_[idx[k]];
    mesh_.triangles[k] = tris[idx[k]];
  }
  tris_ = std::move(ordered);

  // 7. The bounding sphere and the touch tolerance.
  sphere_.center_m = 0.5 * (lo + hi);
  double r2 = 0.0;
  for (const Tri& t : tris_) {
    r2 = std::max({r2, (t.a - sphere_.center_m).squaredNorm(), (t.b - sphere_.center_m).squaredNorm(),
                   (t.c - sphere_.center_m).squaredNorm()});
  }
  sphere_.radius_m = std::sqrt(r2);
  touch_m_ = 1e-9 * (1.0 + sphere_.center_m.norm() + sphere_.radius_m);
}

}  // namespace apfstar
