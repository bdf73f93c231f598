#include "hairgan/bust/marching_tets.h"

#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "hairgan/core/threads.h"

namespace hairgan::bust_internal {

TriangleMesh MarchingTetrahedra(const std::function<double(const Eigen::Vector3d&)>& distance,
                                const Eigen::AlignedBox3d& box, double h) {
  const Eigen::Vector3d lo = box.min();
  const Eigen::Vector3d size = box.sizes();
  const int nx = static_cast<int>(std::ceil(size.x() / h)) + 1;
  const int ny = static_cast<int>(std::ceil(size.y() / h)) + 1;
  const int nz = static_cast<int>(std::ceil(size.z() / h)) + 1;
  const int64_t sxy = int64_t{nx} * ny;
  std::vector<float> value(static_cast<size_t>(sxy) * nz);
  ParallelFor(0, nz, [&](int64_t k) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        float v = static_cast<float>(distance(lo + h * Eigen::Vector3d(i, j, k)));
        if (std::abs(v) < 1e-7f) v = 1e-7f;  // no sample exactly on the surface
        // The lattice border is treated as outside so that the surface closes.
        if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1)
          v = std::max(v, 1e-7f);
        value[i + nx * j + sxy * k] = v;
      }
  });
  auto position = [&](int64_t g) {
    const int i = static_cast<int>(g % nx), j = static_cast<int>((g / nx) % ny);
    const int k = static_cast<int>(g / sxy);
    return Eigen::Vector3d(lo + h * Eigen::Vector3d(i, j, k));
  };

  TriangleMesh mesh;
  std::unordered_map<uint64_t, int> edge_vertex;
  const uint64_t n_total = static_cast<uint64_t>(sxy) * nz;
  auto vertex_on_edge = [&](int64_t a, int64_t b) {
    if (a > b) std::swap(a, b);
    const uint64_t key = static_cast<uint64_t>(a) * n_total + static_cast<uint64_t>(b);
    auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    const double va = value[a], vb = value[b];
    const double t = va / (va - vb);
    const Eigen::Vector3d p = position(a) + t * (position(b) - position(a));
    const int index = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(p.cast<float>());
    edge_vertex.emplace(key, index);
    return index;
  };
  auto emit = [&](int a, int b, int c, const Eigen::Vector3d& outward) {
    const Eigen::Vector3f& pa = mesh.vertices[a];
    const Eigen::Vector3f n = (mesh.vertices[b] - pa).cross(mesh.vertices[c] - pa);
    if (n.cast<double>().dot(outward) < 0) std::swap(b, c);
    mesh.faces.emplace_back(a, b, c);
  };

  // The 6 Kuhn tetrahedra of a cube: corners as bit masks (bit 0 = +x, 1 = +y, 2 = +z).
  static const int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const int64_t corner_offset[8] = {0, 1, nx, nx + 1, sxy, sxy + 1, sxy + nx, sxy + nx + 1};
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        const int64_t base = i + nx * j + sxy * k;
        int inside_count = 0;
        for (int c = 0; c < 8; ++c) inside_count += value[base + corner_offset[c]] < 0;
        if (inside_count == 0 || inside_count == 8) continue;
        for (const auto& perm : kPerm) {
          std::array<int64_t, 4> g;
          int mask = 0;
          g[0] = base;
          for (int s = 0; s < 3; ++s) {
            mask |= 1 << perm[s];
            g[s + 1] = base + corner_offset[mask];
          }
          int in[4], out[4], ni = 0, no = 0;
          for (int s = 0; s < 4; ++s) (value[g[s]] < 0 ? in[ni++] : out[no++]) = s;
          if (ni == 0 || no == 0) continue;
          Eigen::Vector3d cin = Eigen::Vector3d::Zero(), cout = Eigen::Vector3d::Zero();
          for (int s = 0; s < ni; ++s) cin += position(g[in[s]]);
          for (int s = 0; s < no; ++s) cout += position(g[out[s]]);
          const Eigen::Vector3d outward = cout / no - cin / ni;
          if (ni == 1 || ni == 3) {
            const int64_t apex = ni == 1 ? g[in[0]] : g[out[0]];
            const int* others = ni == 1 ? out : in;
            emit(vertex_on_edge(apex, g[others[0]]), vertex_on_edge(apex, g[others[1]]),
                 vertex_on_edge(apex, g[others[2]]), outward);
          } else {
            const int q0 = vertex_on_edge(g[in[0]], g[out[0]]);
            const int q1 = vertex_on_edge(g[in[0]], g[out[1]]);
            const int q2 = vertex_on_edge(g[in[1]], g[out[1]]);
            const int q3 = vertex_on_edge(g[in[1]], g[out[0]]);
            emit(q0, q1, q2, outward);
            emit(q0, q2, q3, outward);
          }
        }
      }
  return mesh;
}

}  // namespace hairgan::bust_internal
