#include "hairgan/bust/mesh_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace hairgan::bust_internal {

namespace {

using Eigen::Vector3d;

// Closest point to p on triangle abc; `region` gets 0 (face), 1/2/3 (edge ab/bc/ca) or 4/5/6
// (vertex a/b/c). Voronoi-region walk over the barycentric coordinates.
Vector3d ClosestOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                           const Vector3d& c, int* region) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return *region = 4, a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return *region = 5, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    *region = 1;
    return a + d1 / (d1 - d3) * ab;
  }
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return *region = 6, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    *region = 3;
    return a + d2 / (d2 - d6) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    *region = 2;
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  *region = 0;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double BoxDistanceSquared(const Eigen::AlignedBox3d& box, const Vector3d& p) {
  return (p - p.cwiseMax(box.min()).cwiseMin(box.max())).squaredNorm();
}

}  // namespace

MeshDistance::MeshDistance(const TriangleMesh& mesh) {
  const int nf = static_cast<int>(mesh.faces.size());
  tri_.resize(nf);
  face_normal_.resize(nf);
  edge_normal_.resize(nf);
  vertex_normal_.resize(nf);
  std::vector<Vector3d> vn(mesh.vertices.size(), Vector3d::Zero());
  std::map<std::pair<int, int>, Vector3d> en;
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3i& t = mesh.faces[f];
    for (int s = 0; s < 3; ++s) tri_[f][s] = mesh.vertices[t[s]].cast<double>();
    Vector3d n = (tri_[f][1] - tri_[f][0]).cross(tri_[f][2] - tri_[f][0]);
    n = n.norm() > 0 ? Vector3d(n.normalized()) : Vector3d::Zero();
    face_normal_[f] = n;
    for (int s = 0; s < 3; ++s) {
      const Vector3d e1 = tri_[f][(s + 1) % 3] - tri_[f][s];
      const Vector3d e2 = tri_[f][(s + 2) % 3] - tri_[f][s];
      const double len = e1.norm() * e2.norm();
      const double angle = len > 0 ? std::acos(std::clamp(e1.dot(e2) / len, -1.0, 1.0)) : 0.0;
      vn[t[s]] += angle * n;
      const int a = t[s], b = t[(s + 1) % 3];
      // try_emplace with an explicit zero: operator[] would value-initialise the Vector3d, which
      // leaves Eigen's coefficients uninitialised (garbage edge normals, wrong signs, once the heap
      // holds old data).
      en.try_emplace({std::min(a, b), std::max(a, b)}, Vector3d::Zero()).first->second += n;
    }
  }
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3i& t = mesh.faces[f];
    for (int s = 0; s < 3; ++s) {
      const int a = t[s], b = t[(s + 1) % 3];
      edge_normal_[f][s] = en[{std::min(a, b), std::max(a, b)}];
      vertex_normal_[f][s] = vn[t[s]];
    }
  }
  order_.resize(nf);
  std::vector<Vector3d> centroids(nf);
  for (int f = 0; f < nf; ++f) {
    order_[f] = f;
    centroids[f] = (tri_[f][0] + tri_[f][1] + tri_[f][2]) / 3.0;
  }
  nodes_.reserve(2 * nf / 4 + 2);
  if (nf > 0) BuildNode(0, nf, centroids);
  bounds_ = nf > 0 ? nodes_[0].box : Eigen::AlignedBox3d();
}

int MeshDistance::BuildNode(int begin, int end, std::vector<Vector3d>& centroids) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box;
  Eigen::AlignedBox3d cbox;
  for (int i = begin; i < end; ++i) {
    for (const Vector3d& v : tri_[order_[i]]) box.extend(v);
    cbox.extend(centroids[order_[i]]);
  }
  nodes_[index].box = box;
  if (end - begin <= 4) {
    nodes_[index].begin = begin;
    nodes_[index].end = end;
    return index;
  }
  int axis;
  cbox.sizes().maxCoeff(&axis);
  const int mid = (begin + end) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
  const int left = BuildNode(begin, mid, centroids);
  const int right = BuildNode(mid, end, centroids);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

double MeshDistance::SignedDistance(const Vector3d& p, Vector3d* closest) const {
  if (nodes_.empty()) return std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  Vector3d best_point = Vector3d::Zero();
  int best_face = -1, best_region = 0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (BoxDistanceSquared(node.box, p) >= best) continue;
    if (node.left < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const int f = order_[i];
        int region;
        const Vector3d q = ClosestOnTriangle(p, tri_[f][0], tri_[f][1], tri_[f][2], &region);
        const double d2 = (p - q).squaredNorm();
        if (d2 < best) {
          best = d2;
          best_point = q;
          best_face = f;
          best_region = region;
        }
      }
      continue;
    }
    const double dl = BoxDistanceSquared(nodes_[node.left].box, p);
    const double dr = BoxDistanceSquared(nodes_[node.right].box, p);
    // Push the farther child first so the nearer one is visited first.
    if (dl < dr) {
      if (dr < best) stack[top++] = node.right;
      if (dl < best) stack[top++] = node.left;
    } else {
      if (dl < best) stack[top++] = node.left;
      if (dr < best) stack[top++] = node.right;
    }
  }
  Vector3d pseudo;
  if (best_region == 0) {
    pseudo = face_normal_[best_face];
  } else if (best_region <= 3) {
    pseudo = edge_normal_[best_face][best_region - 1];
  } else {
    pseudo = vertex_normal_[best_face][best_region - 4];
  }
  if (closest) *closest = best_point;
  const double d = std::sqrt(best);
  return (p - best_point).dot(pseudo) < 0 ? -d : d;
}

}  // namespace hairgan::bust_internal
