// The mesh obstacle: build (drop, weld, closedness and orientation, hierarchy), the nearest-point
// search, ray parity and the capsule distance. The methods are stated in the header.
#include "apfstar/geometry/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

#include "apfstar/geometry/distance.hpp"

namespace apfstar {

namespace {

constexpr std::uint32_t kLeafSize = 4;
constexpr int kMaxDepth = 64;  // a median split halves the range: depth ~log2(n), far below this

/// The point of triangle (a, b, c) with unit normal n nearest to p (Ericson 5.1.5; the interior
/// case projects onto the plane, which does not cancel as the barycentric form does).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) noexcept {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  return p - ap.dot(n) * n;
}

/// Is x (on the triangle's plane) inside the closed triangle? The three edge functions.
bool in_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) noexcept {
  return (b - a).cross(x - a).dot(n) >= 0.0 && (c - b).cross(x - b).dot(n) >= 0.0 && (a - c).cross(x - c).dot(n) >= 0.0;
}

struct Candidate {
  double d2;
  Vec3 on_segment, on_triangle;
};

/// Squared distance between the segment p + t d and the triangle, with the closest points: the
/// segment crosses the triangle (0), else the minimum is between an end point and the triangle or
/// between the segment and an edge (both convex: a minimum in both interiors would be a crossing).
Candidate segment_triangle(const Vec3& p, const Vec3& d, bool point, const Vec3& a, const Vec3& b, const Vec3& c,
                           const Vec3& n) noexcept {
  Candidate best;
  {
    const Vec3 q = closest_on_triangle(p, a, b, c, n);
    best = {(p - q).squaredNorm(), p, q};
  }
  if (point) return best;
  const double sp = (p - a).dot(n);
  const double sq = sp + d.dot(n);
  if (((sp <= 0.0 && sq >= 0.0) || (sp >= 0.0 && sq <= 0.0)) && sp != sq) {
    const Vec3 x = p + (sp / (sp - sq)) * d;
    if (in_triangle(x, a, b, c, n)) return {0.0, x, x - (x - a).dot(n) * n};
  }
  const Vec3 e = p + d;
  {
    const Vec3 q = closest_on_triangle(e, a, b, c, n);
    const double d2 = (e - q).squaredNorm();
    if (d2 < best.d2) best = {d2, e, q};
  }
  const Vec3* v[4] = {&a, &b, &c, &a};
  for (int k = 0; k < 3; ++k) {
    const Vec3& e0 = *v[k];
    const Vec3& e1 = *v[k + 1];
    double s = 0.0;
    double t = 0.0;
    detail::segment_segment_parameters(p, d, e0, e1, e1 - e0, s, t);
    const Vec3 x = p + s * d;
    const Vec3 y = e0 + t * (e1 - e0);
    const double d2 = (x - y).squaredNorm();
    if (d2 < best.d2) best = {d2, x, y};
  }
  return best;
}

/// A lower bound on the squared distance from the segment a + t d (its box [seg_lo, seg_hi]) to
/// anything in the box [lo, hi]: the larger of the gap between the two boxes and the gap along
/// the axis n from x, the segment's point nearest the box's centre c, to c. Every segment point y
/// has (y - x) . n <= 0 (x is a projection onto a convex set), every box point is at least
/// |c - x| - sum |n_i| h_i beyond x along n: a separating axis. The box gap alone is 0 for every
/// box a long diagonal link's box overlaps, which orders and prunes nothing.
double node_bound2(const Vec3& a, const Vec3& d, double inv_dd, const Vec3& seg_centre, const Vec3& seg_half,
                   const Vec3& centre, const Vec3& half) noexcept {
  const double gap2 = ((centre - seg_centre).cwiseAbs() - half - seg_half).cwiseMax(0.0).squaredNorm();
  const double u = detail::clamp01((centre - a).dot(d) * inv_dd);
  const Vec3 w = centre - (a + u * d);
  // The gap along n = w / |w| is |w| - s / |w| with s = sum |w_i| h_i; squared without a root.
  const double len2 = w.squaredNorm();
  const double s = w.cwiseAbs().dot(half);
  if (!(len2 > s)) return gap2;
  const double axis2 = (len2 - s) * (len2 - s) / len2;
  return std::max(gap2, axis2);
}

/// Fixed ray directions for parity: unit, no zero component, no two alike (so no ray runs along
/// an axis-aligned face or edge, the common case of exact hits).
const Vec3 kRays[3] = {Vec3(0.5773502691896258, 0.5970814739467418, 0.5569937812311473).normalized(),
                       Vec3(-0.6435942529055826, 0.3416407864998738, 0.6848609453052468).normalized(),
                       Vec3(0.2630084915932839, -0.8712163817591017, 0.4144710296208112).normalized()};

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

MeshObstacle::Nearest MeshObstacle::nearest(const Vec3& a, const Vec3& d, double bound_m) const noexcept {
  Nearest out;
  const bool point = d.isZero(0.0);
  const Vec3 seg_centre = a + 0.5 * d;
  const Vec3 seg_half = 0.5 * d.cwiseAbs();
  const double dd = d.squaredNorm();
  const double inv_dd = dd > 0.0 ? 1.0 / dd : 0.0;
  double best2 = bound_m < std::numeric_limits<double>::infinity() ? bound_m * bound_m : bound_m;
  if (!(bound_m > 0.0)) best2 = 0.0;
  struct Item {
    std::uint32_t node;
    double lb2;
  };
  Item stack[2 * kMaxDepth];
  int top = 0;
  const double root2 = node_bound2(a, d, inv_dd, seg_centre, seg_half, nodes_[0].centre, nodes_[0].half);
  if (root2 < best2) stack[top++] = {0, root2};
  while (top > 0) {
    const Item item = stack[--top];
    if (!(item.lb2 < best2)) continue;
    const Node& node = nodes_[item.node];
    if (node.count > 0) {
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
        const Tri& t = tris_[k];
        // Cheap lower bounds before the exact test: the separating axis n from x, the segment's
        // point nearest the centroid c (the triangle's points lie at least |c - x| - max (c - v) . n
        // beyond x along n), and the triangle's plane when both ends are on one side of it.
        const double u = detail::clamp01((t.centre - a).dot(d) * inv_dd);
        const Vec3 w = t.centre - (a + u * d);
        const double len2 = w.squaredNorm();
        const double reach =
            std::max({(t.centre - t.a).dot(w), (t.centre - t.b).dot(w), (t.centre - t.c).dot(w)});  // times |w|
        if (len2 > reach && (len2 - reach) * (len2 - reach) >= best2 * len2) continue;
        const double sp = (a - t.a).dot(t.normal);
        const double sq = sp + d.dot(t.normal);
        if (sp * sq > 0.0) {
          const double lb = std::min(std::abs(sp), std::abs(sq));
          if (lb * lb >= best2) continue;
        }
        const Candidate c = segment_triangle(a, d, point, t.a, t.b, t.c, t.normal);
        if (c.d2 < best2) {
          best2 = c.d2;
          out.found = true;
          out.on_segment_m = c.on_segment;
          out.on_surface_m = c.on_triangle;
          out.triangle = k;
        }
      }
      continue;
    }
    const std::uint32_t left = item.node + 1;
    const std::uint32_t right = node.first;
    const double l2 = node_bound2(a, d, inv_dd, seg_centre, seg_half, nodes_[left].centre, nodes_[left].half);
    const double r2 = node_bound2(a, d, inv_dd, seg_centre, seg_half, nodes_[right].centre, nodes_[right].half);
    // The nearer child last, so it is taken first.
    const bool left_first = l2 <= r2;
    const Item near_item = left_first ? Item{left, l2} : Item{right, r2};
    const Item far_item = left_first ? Item{right, r2} : Item{left, l2};
    if (far_item.lb2 < best2) stack[top++] = far_item;
    if (near_item.lb2 < best2) stack[top++] = near_item;
  }
  if (out.found) out.distance_m = std::sqrt(best2);
  return out;
}

int MeshObstacle::crossings(const Vec3& p, const Vec3& dir) const noexcept {
  const Vec3 inv = dir.cwiseInverse();
  const auto hits_box = [&](const Node& n) {
    const Vec3 t0 = (n.centre - n.half - p).cwiseProduct(inv);
    const Vec3 t1 = (n.centre + n.half - p).cwiseProduct(inv);
    const double enter = t0.cwiseMin(t1).maxCoeff();
    const double leave = t0.cwiseMax(t1).minCoeff();
    return leave >= std::max(enter, 0.0);
  };
  int count = 0;
  std::uint32_t stack[2 * kMaxDepth];
  int top = 0;
  if (hits_box(nodes_[0])) stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t i = stack[--top];
    const Node& node = nodes_[i];
    if (node.count > 0) {
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
        // Moeller-Trumbore: a crossing at t > 0 with barycentrics in the closed triangle.
        const Tri& t = tris_[k];
        const Vec3 e1 = t.b - t.a;
        const Vec3 e2 = t.c - t.a;
        const Vec3 h = dir.cross(e2);
        const double det = e1.dot(h);
        if (det == 0.0) continue;  // the ray is parallel to the triangle's plane
        const double f = 1.0 / det;
        const Vec3 s = p - t.a;
        const double u = f * s.dot(h);
        if (u < 0.0 || u > 1.0) continue;
        const Vec3 q = s.cross(e1);
        const double v = f * dir.dot(q);
        if (v < 0.0 || u + v > 1.0) continue;
        if (f * e2.dot(q) > 0.0) ++count;
      }
      continue;
    }
    if (hits_box(nodes_[i + 1])) stack[top++] = i + 1;
    if (hits_box(nodes_[node.first])) stack[top++] = node.first;
  }
  return count;
}

bool MeshObstacle::contains(const Vec3& p) const noexcept {
  if (!closed_) return false;
  const Node& root = nodes_[0];
  if (((p - root.centre).cwiseAbs().array() > root.half.array()).any()) return false;
  const bool first = (crossings(p, kRays[0]) & 1) != 0;
  const bool second = (crossings(p, kRays[1]) & 1) != 0;
  if (first == second) return first;
  return (crossings(p, kRays[2]) & 1) != 0;
}

CellDistance capsule_mesh_distance(const Capsule& c, const MeshObstacle& mesh, double limit_m) noexcept {
  const Vec3 d = c.b_m - c.a_m;
  const double r = c.radius_m;
  const MeshObstacle::Nearest n = mesh.nearest(c.a_m, d, limit_m + r);
  const bool touches = n.found && n.distance_m == 0.0;
  if (mesh.closed()) {
    // Off the surface the whole axis is on one side: one end decides, both when a crossing could
    // be hidden by rounding. Touching, an end inside may be deeper than the touch.
    const bool in_a = mesh.contains(c.a_m);
    const bool near = touches || (n.found && n.distance_m <= mesh.touch_tolerance_m());
    const bool in_b = (near || !in_a) ? (near && mesh.contains(c.b_m)) : true;
    if (touches || in_a || in_b) {
      double depth = 0.0;
      Vec3 deep = Vec3::Zero();
      Vec3 surface = Vec3::Zero();
      for (int end = 0; end < 2; ++end) {
        if (!(end == 0 ? in_a : in_b)) continue;
        const Vec3& x = end == 0 ? c.a_m : c.b_m;
        const MeshObstacle::Nearest e = mesh.nearest(x, Vec3::Zero());
        if (e.distance_m > depth) {
          depth = e.distance_m;
          deep = x;
          surface = e.on_surface_m;
        }
      }
      if (depth > 0.0) return {-depth - r, deep, surface, (surface - deep) / depth};
      if (n.found) return {-r, n.on_segment_m, n.on_surface_m, mesh.normal(n.triangle)};
      // An end inside within rounding of the surface, nothing found below the limit: touching.
      const MeshObstacle::Nearest e = mesh.nearest(c.a_m, d);
      return {-r, e.on_segment_m, e.on_surface_m, mesh.normal(e.triangle)};
    }
  }
  if (!n.found) {
    const Sphere& s = mesh.bounding_sphere();
    const Vec3 out = c.a_m - s.center_m;
    const double len = out.norm();
    const Vec3 u = len > 0.0 ? Vec3(out / len) : Vec3::UnitZ();
    return {limit_m, c.a_m, s.center_m + s.radius_m * u, u};
  }
  if (!touches) {
    return {n.distance_m - r, n.on_segment_m, n.on_surface_m, (n.on_segment_m - n.on_surface_m) / n.distance_m};
  }
  // An open mesh met by the axis: the face normal, turned to the side of the axis's midpoint.
  Vec3 normal = mesh.normal(n.triangle);
  if ((c.a_m + 0.5 * d - n.on_surface_m).dot(normal) < 0.0) normal = -normal;
  return {-r, n.on_segment_m, n.on_surface_m, normal};
}

}  // namespace apfstar
