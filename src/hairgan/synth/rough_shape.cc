#include "hairgan/synth/rough_shape.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"
#include "hairgan/synth/rough_shape_data.h"

namespace hairgan {
namespace {

using synth_internal::Lattice;

constexpr float kFar = 1e20f;

// Squared Euclidean distance transform along one line: the lower envelope of the parabolas
// (q − p)² + f[p] over the finite samples p (Felzenszwalb & Huttenlocher's algorithm).
void DistanceTransform1d(const float* f, int n, float* out, int* v, float* z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kFar) continue;
    float s = -kFar;
    while (k >= 0) {
      const int p = v[k];
      s = ((f[q] + float(q) * q) - (f[p] + float(p) * p)) / (2.0f * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kFar : s;
    z[k + 1] = kFar;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) out[q] = kFar;
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const float d = float(q - v[k]);
    out[q] = d * d + f[v[k]];
  }
}

// Squared distance (in voxels) from every node to the nearest node where `target` is true.
std::vector<float> SquaredDistanceTo(const Lattice& lat, const std::vector<uint8_t>& mask,
                                     uint8_t target) {
  std::vector<float> g(lat.size());
  for (int64_t i = 0; i < lat.size(); ++i) g[i] = (mask[i] == target) ? 0.0f : kFar;
  const int dims[3] = {lat.nx(), lat.ny(), lat.nz()};
  const int64_t strides[3] = {1, lat.nx(), int64_t{lat.nx()} * lat.ny()};
  for (int axis = 0; axis < 3; ++axis) {
    const int n = dims[axis];
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    const int64_t lines = int64_t{dims[a1]} * dims[a2];
    ParallelFor(0, lines, [&](int64_t line) {
      std::vector<float> f(n), out(n), z(n + 1);
      std::vector<int> v(n);
      const int c1 = int(line % dims[a1]), c2 = int(line / dims[a1]);
      const int64_t base = c1 * strides[a1] + c2 * strides[a2];
      for (int q = 0; q < n; ++q) f[q] = g[base + q * strides[axis]];
      DistanceTransform1d(f.data(), n, out.data(), v.data(), z.data());
      for (int q = 0; q < n; ++q) g[base + q * strides[axis]] = out[q];
    });
  }
  return g;
}

// Labels connected components of nodes with mask == value; returns labels (−1 elsewhere) and the
// component sizes. connectivity 6 or 26.
std::vector<int> LabelComponents(const Lattice& lat, const std::vector<uint8_t>& mask,
                                 uint8_t value, int connectivity, std::vector<int64_t>* sizes,
                                 std::vector<uint8_t>* touches_border) {
  std::vector<int> label(lat.size(), -1);
  std::vector<std::array<int, 3>> offsets;
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int manhattan = std::abs(di) + std::abs(dj) + std::abs(dk);
        if (manhattan == 0 || (connectivity == 6 && manhattan != 1)) continue;
        offsets.push_back({di, dj, dk});
      }
  std::vector<int64_t> stack;
  sizes->clear();
  touches_border->clear();
  for (int k = 0; k < lat.nz(); ++k)
    for (int j = 0; j < lat.ny(); ++j)
      for (int i = 0; i < lat.nx(); ++i) {
        const int64_t start = lat.Index(i, j, k);
        if (mask[start] != value || label[start] >= 0) continue;
        const int id = static_cast<int>(sizes->size());
        int64_t count = 0;
        bool border = false;
        label[start] = id;
        stack.push_back(start);
        while (!stack.empty()) {
          const int64_t idx = stack.back();
          stack.pop_back();
          ++count;
          const int ci = int(idx % lat.nx()), cj = int((idx / lat.nx()) % lat.ny()),
                    ck = int(idx / (int64_t{lat.nx()} * lat.ny()));
          if (ci == 0 || cj == 0 || ck == 0 || ci == lat.nx() - 1 || cj == lat.ny() - 1 ||
              ck == lat.nz() - 1)
            border = true;
          for (const auto& o : offsets) {
            const int ni = ci + o[0], nj = cj + o[1], nk = ck + o[2];
            if (!lat.InRange(ni, nj, nk)) continue;
            const int64_t n = lat.Index(ni, nj, nk);
            if (mask[n] == value && label[n] < 0) {
              label[n] = id;
              stack.push_back(n);
            }
          }
        }
        sizes->push_back(count);
        touches_border->push_back(border);
      }
  return label;
}

// Separable Gaussian blur of a lattice field, σ in nodes, clamped borders.
void GaussianBlur(const Lattice& lat, double sigma, std::vector<float>* field) {
  if (sigma <= 0) return;
  const int radius = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<float> kernel(2 * radius + 1);
  double total = 0;
  for (int r = -radius; r <= radius; ++r)
    total += kernel[r + radius] = std::exp(-0.5 * r * r / (sigma * sigma));
  for (float& k : kernel) k = static_cast<float>(k / total);
  const int dims[3] = {lat.nx(), lat.ny(), lat.nz()};
  const int64_t strides[3] = {1, lat.nx(), int64_t{lat.nx()} * lat.ny()};
  std::vector<float>& g = *field;
  for (int axis = 0; axis < 3; ++axis) {
    const int n = dims[axis];
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    ParallelFor(0, int64_t{dims[a1]} * dims[a2], [&](int64_t line) {
      std::vector<float> in(n);
      const int c1 = int(line % dims[a1]), c2 = int(line / dims[a1]);
      const int64_t base = c1 * strides[a1] + c2 * strides[a2];
      for (int q = 0; q < n; ++q) in[q] = g[base + q * strides[axis]];
      for (int q = 0; q < n; ++q) {
        float s = 0;
        for (int r = -radius; r <= radius; ++r)
          s += kernel[r + radius] * in[std::clamp(q + r, 0, n - 1)];
        g[base + q * strides[axis]] = s;
      }
    });
  }
}

}  // namespace

void RoughShapeOptions::Check() const {
  CheckArgument(
      smoothing_voxels >= 0 && smoothing_voxels <= 4,
      "rough shape: smoothing_voxels must be in [0, 4], got " + std::to_string(smoothing_voxels));
  CheckArgument(thin_keep_voxels >= 0 && thin_keep_voxels <= 1,
                "rough shape: thin_keep_voxels must be in [0, 1]");
  CheckArgument(min_island_volume >= 0, "rough shape: min_island_volume must be >= 0");
  CheckArgument(min_island_fraction >= 0 && min_island_fraction <= 1,
                "rough shape: min_island_fraction must be in [0, 1]");
  CheckArgument(max_hole_volume >= 0, "rough shape: max_hole_volume must be >= 0");
}

RoughShape BuildRoughShape(const RoughShapeOptions& options, const Volume& volume) {
  options.Check();
  CheckArgument(volume.channels == 3, "rough shape: the volume must have 3 channels, got " +
                                          std::to_string(volume.channels));
  const VoxelGrid grid(volume.depth, volume.height, volume.width);
  const int pad = 3 + static_cast<int>(std::ceil(3 * options.smoothing_voxels));
  auto data = std::make_shared<RoughShape::Data>(Lattice(grid, pad));
  const Lattice& lat = data->lattice;
  std::vector<uint8_t>& occ = data->occupancy;
  occ.assign(lat.size(), 0);
  int64_t raw = 0;
  for (int d = 0; d < volume.depth; ++d)
    for (int h = 0; h < volume.height; ++h)
      for (int w = 0; w < volume.width; ++w)
        if (volume.Occupied(d, h, w)) {
          occ[lat.Index(w + pad, h + pad, d + pad)] = 1;
          ++raw;
        }
  CheckArgument(raw > 0, "rough shape: the volume has no occupied voxel (no |v| > 0.5)");

  const double voxel_volume = std::pow(grid.step(), 3);
  // Islands.
  std::vector<int64_t> sizes;
  std::vector<uint8_t> border;
  std::vector<int> label = LabelComponents(lat, occ, 1, 26, &sizes, &border);
  const int64_t largest = *std::max_element(sizes.begin(), sizes.end());
  const double keep_min =
      std::max(options.min_island_volume / voxel_volume, options.min_island_fraction * largest);
  for (int64_t i = 0; i < lat.size(); ++i) {
    if (label[i] >= 0 && sizes[label[i]] < keep_min && sizes[label[i]] != largest) {
      occ[i] = 0;
      ++data->removed_island_voxels;
    }
  }
  // Holes.
  label = LabelComponents(lat, occ, 0, 6, &sizes, &border);
  const double hole_max = options.max_hole_volume / voxel_volume;
  for (int64_t i = 0; i < lat.size(); ++i) {
    if (label[i] >= 0 && !border[label[i]] && sizes[label[i]] <= hole_max) {
      occ[i] = 1;
      ++data->filled_hole_voxels;
    }
  }
  data->occupied_count = std::count(occ.begin(), occ.end(), uint8_t{1});

  // Signed distance (voxel centres), then smoothing.
  const std::vector<float> to_occupied = SquaredDistanceTo(lat, occ, 1);
  const std::vector<float> to_empty = SquaredDistanceTo(lat, occ, 0);
  data->sdf.resize(lat.size());
  const float step = static_cast<float>(grid.step());
  for (int64_t i = 0; i < lat.size(); ++i) {
    const float dv = occ[i] ? -(std::sqrt(to_empty[i]) - 0.5f) : std::sqrt(to_occupied[i]) - 0.5f;
    data->sdf[i] = dv * step;
  }
  if (options.smoothing_voxels > 0) {
    // Smoothing raises the distance inside sheets one or two voxels thick above zero; keeping
    // min(smoothed, raw + keep) holds every occupied voxel centre at most `keep` above −½ voxel,
    // so thin locks survive while broad surfaces are still rounded.
    std::vector<float> raw = data->sdf;
    GaussianBlur(lat, options.smoothing_voxels, &data->sdf);
    const float keep = static_cast<float>(options.thin_keep_voxels) * step;
    for (int64_t i = 0; i < lat.size(); ++i) data->sdf[i] = std::min(data->sdf[i], raw[i] + keep);
  }
  return RoughShape(std::move(data));
}

double RoughShape::SignedDistance(const Eigen::Vector3d& p) const {
  return data_->SampleSdf(data_->lattice.PointToLattice(p));
}

Eigen::Vector3d RoughShape::Normal(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d l = data_->lattice.PointToLattice(p);
  Eigen::Vector3d g;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[a] = 0.5;
    g[a] = data_->SampleSdf(l + e) - data_->SampleSdf(l - e);
  }
  g = data_->lattice.GradientToModel(g);
  const double n = g.norm();
  return n > 1e-12 ? Eigen::Vector3d(g / n) : Eigen::Vector3d::UnitY();
}

const VoxelGrid& RoughShape::grid() const { return data_->lattice.grid(); }

bool RoughShape::Occupied(int d, int h, int w) const {
  const int p = data_->lattice.pad();
  return data_->occupancy[data_->lattice.Index(w + p, h + p, d + p)] != 0;
}
int64_t RoughShape::OccupiedCount() const { return data_->occupied_count; }
double RoughShape::OccupiedVolume() const {
  return data_->occupied_count * std::pow(grid().step(), 3);
}
int64_t RoughShape::removed_island_voxels() const { return data_->removed_island_voxels; }
int64_t RoughShape::filled_hole_voxels() const { return data_->filled_hole_voxels; }

TriangleMesh MeshRoughShape(const RoughShape& shape, int refinement) {
  CheckArgument(
      refinement >= 1 && refinement <= 4,
      "rough shape mesh: refinement must be in [1, 4], got " + std::to_string(refinement));
  const RoughShape::Data& data = shape.data();
  const Lattice& lat = data.lattice;
  const int r = refinement;
  const int mx = (lat.nx() - 1) * r + 1, my = (lat.ny() - 1) * r + 1, mz = (lat.nz() - 1) * r + 1;
  auto node = [&](int i, int j, int k) { return (int64_t{k} * my + j) * mx + i; };
  std::vector<float> value(int64_t{mx} * my * mz);
  ParallelFor(0, mz, [&](int64_t k) {
    for (int j = 0; j < my; ++j)
      for (int i = 0; i < mx; ++i)
        value[node(i, j, int(k))] = static_cast<float>(
            data.SampleSdf(Eigen::Vector3d(double(i) / r, double(j) / r, double(k) / r)));
  });
  // The six tetrahedra of a cube around its main diagonal 0–7 (corner c = (c&1, c>>1&1, c>>2&1)).
  static const int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                                  {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
  TriangleMesh mesh;
  std::unordered_map<uint64_t, int> edge_vertex;
  const uint64_t count = static_cast<uint64_t>(value.size());
  auto vertex_on_edge = [&](int64_t a, int64_t b, const Eigen::Vector3i& pa,
                            const Eigen::Vector3i& pb) {
    if (a > b) return -1;  // never: callers order a < b
    const uint64_t key = static_cast<uint64_t>(a) * count + static_cast<uint64_t>(b);
    auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    const double va = value[a], vb = value[b];
    const double t = va / (va - vb);
    const Eigen::Vector3d l = (pa.cast<double>() + t * (pb - pa).cast<double>()) / r;
    const int id = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(lat.LatticeToPoint(l).cast<float>());
    edge_vertex.emplace(key, id);
    return id;
  };
  auto edge = [&](int64_t a, int64_t b, const Eigen::Vector3i& pa, const Eigen::Vector3i& pb) {
    return a < b ? vertex_on_edge(a, b, pa, pb) : vertex_on_edge(b, a, pb, pa);
  };
  for (int k = 0; k + 1 < mz; ++k)
    for (int j = 0; j + 1 < my; ++j)
      for (int i = 0; i + 1 < mx; ++i) {
        int64_t id[8];
        Eigen::Vector3i pos[8];
        bool any_in = false, any_out = false;
        for (int c = 0; c < 8; ++c) {
          pos[c] = Eigen::Vector3i(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
          id[c] = node(pos[c].x(), pos[c].y(), pos[c].z());
          (value[id[c]] < 0 ? any_in : any_out) = true;
        }
        if (!any_in || !any_out) continue;
        for (const auto& tet : kTets) {
          int in[4], out[4], n_in = 0, n_out = 0;
          for (int q = 0; q < 4; ++q) (value[id[tet[q]]] < 0 ? in[n_in++] : out[n_out++]) = tet[q];
          if (n_in == 0 || n_out == 0) continue;
          // det(b − a, c − a, d − a) of lattice offsets decides the orientation combinatorially.
          auto det = [&](int a, int b, int c, int d) {
            const Eigen::Vector3i u = pos[b] - pos[a], v = pos[c] - pos[a], w = pos[d] - pos[a];
            return u.dot(v.cross(w));
          };
          auto e = [&](int a, int b) { return edge(id[a], id[b], pos[a], pos[b]); };
          if (n_in == 1 || n_in == 3) {
            // The lone vertex `a` and the other three b, c, d: triangle on edges ab, ac, ad faces
            // away from a when det(b−a, c−a, d−a) > 0. Outward = away from an inside vertex.
            const int a = n_in == 1 ? in[0] : out[0];
            int o[3], m = 0;
            for (int q = 0; q < 4; ++q)
              if (tet[q] != a) o[m++] = tet[q];
            bool away = det(a, o[0], o[1], o[2]) > 0;
            if (n_in == 3) away = !away;  // must face towards the outside vertex
            const int v0 = e(a, o[0]), v1 = e(a, o[1]), v2 = e(a, o[2]);
            mesh.faces.push_back(away ? Eigen::Vector3i(v0, v1, v2) : Eigen::Vector3i(v0, v2, v1));
          } else {
            // Inside a, b; outside c, d: the planar quad ac, ad, bd, bc faces outward when
            // det(b−a, c−a, d−a) > 0.
            const int a = in[0], b = in[1], c = out[0], d = out[1];
            int q0 = e(a, c), q1 = e(a, d), q2 = e(b, d), q3 = e(b, c);
            if (det(a, b, c, d) < 0) std::swap(q1, q3);
            mesh.faces.push_back({q0, q1, q2});
            mesh.faces.push_back({q0, q2, q3});
          }
        }
      }
  return mesh;
}

double MeshArea(const TriangleMesh& mesh) {
  double area = 0;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>(),
                          b = mesh.vertices[f[1]].cast<double>(),
                          c = mesh.vertices[f[2]].cast<double>();
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

}  // namespace hairgan
