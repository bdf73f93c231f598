// Test helpers of the synth layer: a reference voxeliser, a synthetic hairstyle and the strand
// comparison metrics of the round-trip tests (test code only).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/random.h"
#include "hairgan/core/types.h"

namespace hairgan::synth_test {

// Strands → [3, D, H, W]: a voxel is occupied when a strand passes through it; its vector is the
// normalised sum of the unit tangents (root → tip) of the strand pieces inside it.
inline Volume VoxelizeForTest(const HairModel& hair, const Preset& preset) {
  const VoxelGrid grid(preset);
  Volume v(3, grid.depth(), grid.height(), grid.width());
  std::vector<Eigen::Vector3d> sum(grid.VoxelCount(), Eigen::Vector3d::Zero());
  const double ds = grid.step() / 4;
  for (const auto& s : hair.strands)
    for (size_t i = 0; i + 1 < s.size(); ++i) {
      const Eigen::Vector3d a = s[i].cast<double>(), b = s[i + 1].cast<double>();
      const double len = (b - a).norm();
      if (len <= 0) continue;
      const Eigen::Vector3d t = (b - a) / len;
      for (int k = 0, n = std::max(1, static_cast<int>(std::ceil(len / ds))); k < n; ++k) {
        int d, h, w;
        if (!grid.PointToIndex(a + (b - a) * (k + 0.5) / n, &d, &h, &w)) continue;
        sum[(int64_t{d} * grid.height() + h) * grid.width() + w] += t;
      }
    }
  for (int d = 0; d < grid.depth(); ++d)
    for (int h = 0; h < grid.height(); ++h)
      for (int w = 0; w < grid.width(); ++w) {
        const Eigen::Vector3d s = sum[(int64_t{d} * grid.height() + h) * grid.width() + w];
        if (s.norm() < 1e-9) continue;
        const Eigen::Vector3d u = s.normalized();
        for (int c = 0; c < 3; ++c) v.at(c, d, h, w) = static_cast<float>(u[c]);
      }
  return v;
}

// A hairstyle of draping curves: roots on the scalp, out along the normal, then bending under a
// gravity-like pull while kept `offset` m outside the bust. Lengths uniform in [min_len, max_len].
inline HairModel SyntheticHairstyle(const Bust& bust, int count, double min_len, double max_len,
                                    double offset, uint64_t seed) {
  HairModel hair;
  Rng rng(seed);
  const double h = 0.002;
  for (const ScalpPoint& root : bust.SampleScalp(count, seed)) {
    const double length = rng.Uniform(min_len, max_len);
    Strand s{root.position.cast<float>()};
    Eigen::Vector3d p = root.position, dir = root.normal;
    for (double l = 0; l < length; l += h) {
      dir = (dir + 0.08 * Eigen::Vector3d(0, -1, 0)).normalized();
      Eigen::Vector3d q = p + h * dir;
      const double margin = std::min(offset, 0.5 * offset + l);
      if (bust.SignedDistance(q) < margin) q = bust.PushOutside(q, margin);
      dir = (q - p).normalized();
      p = q;
      s.push_back(p.cast<float>());
    }
    hair.strands.push_back(std::move(s));
  }
  return hair;
}

// Points along the strands every `spacing` m (segment interpolation).
inline std::vector<Eigen::Vector3d> SamplePoints(const HairModel& hair, double spacing) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& s : hair.strands) {
    if (s.size() == 1) out.push_back(s[0].cast<double>());
    for (size_t i = 0; i + 1 < s.size(); ++i) {
      const Eigen::Vector3d a = s[i].cast<double>(), b = s[i + 1].cast<double>();
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
      for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * double(k) / n);
    }
  }
  return out;
}

// Mean distance (m) from each sampled point of `from` to the nearest sampled point of `to`
// (≈ the point-to-strand distance with 1 mm sampling), capped at `cap`.
inline double MeanDistance(const HairModel& from, const HairModel& to, double cap = 0.05) {
  const double cell = 0.003;
  const std::vector<Eigen::Vector3d> a = SamplePoints(from, 0.002), b = SamplePoints(to, 0.001);
  auto key = [&](const Eigen::Vector3i& c) {
    return (int64_t(c.x() + 512) << 40) | (int64_t(c.y() + 512) << 20) | int64_t(c.z() + 512);
  };
  auto cell_of = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3i(int(std::floor(p.x() / cell)), int(std::floor(p.y() / cell)),
                           int(std::floor(p.z() / cell)));
  };
  std::unordered_map<int64_t, std::vector<int>> buckets;
  for (int i = 0; i < static_cast<int>(b.size()); ++i) buckets[key(cell_of(b[i]))].push_back(i);
  const int reach = static_cast<int>(std::ceil(cap / cell));
  double total = 0;
  for (const auto& p : a) {
    const Eigen::Vector3i c = cell_of(p);
    double best = cap * cap;
    for (int r = 0; r <= reach; ++r) {  // grow the search shell until the best is certain
      for (int dx = -r; dx <= r; ++dx)
        for (int dy = -r; dy <= r; ++dy)
          for (int dz = -r; dz <= r; ++dz) {
            if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
            auto it = buckets.find(key(c + Eigen::Vector3i(dx, dy, dz)));
            if (it == buckets.end()) continue;
            for (int i : it->second) best = std::min(best, (b[i] - p).squaredNorm());
          }
      if (best <= (r * cell) * (r * cell)) break;
    }
    total += std::sqrt(best);
  }
  return a.empty() ? 0 : total / a.size();
}

// Front-view (orthographic, DESIGN.md §2 camera) silhouette at `size` pixels, closed by one
// pixel of dilation: mask[v·size + u].
inline std::vector<uint8_t> FrontSilhouette(const HairModel& hair, int size) {
  const ImageCamera camera(size);
  std::vector<uint8_t> mask(size_t(size) * size, 0);
  for (const auto& p : SamplePoints(hair, 0.25 * camera.pixel_size())) {
    const Eigen::Vector2d uv = camera.PointToPixel(p);
    const int u = int(std::floor(uv.x())), v = int(std::floor(uv.y()));
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du)
        if (u + du >= 0 && v + dv >= 0 && u + du < size && v + dv < size)
          mask[(v + dv) * size + u + du] = 1;
  }
  return mask;
}

inline double SilhouetteIoU(const HairModel& a, const HairModel& b, int size) {
  const std::vector<uint8_t> ma = FrontSilhouette(a, size), mb = FrontSilhouette(b, size);
  int64_t inter = 0, uni = 0;
  for (size_t i = 0; i < ma.size(); ++i) {
    inter += ma[i] && mb[i];
    uni += ma[i] || mb[i];
  }
  return uni ? double(inter) / uni : 1.0;
}

// The pixels (at size) of the strand points seen in front of the bust (depth map `depth`, X's
// channel 3, at size).
inline std::vector<uint8_t> SeenSilhouette(const HairModel& hair, const std::vector<float>& depth,
                                           int size) {
  const ImageCamera camera(size);
  std::vector<uint8_t> out(static_cast<size_t>(size) * size, 0);
  for (const Strand& strand : hair.strands)
    for (const Eigen::Vector3f& p : strand) {
      const Eigen::Vector2d q = camera.PointToPixel(p.cast<double>());
      const int u = static_cast<int>(std::floor(q.x())), v = static_cast<int>(std::floor(q.y()));
      if (u < 0 || v < 0 || u >= size || v >= size) continue;
      const size_t i = static_cast<size_t>(v) * size + u;
      const double z = ModelBox::Origin().z() + depth[i] * ModelBox::Size().z();
      if (depth[i] > 0 && z > p.z() + 0.002) continue;
      out[i] = 1;
    }
  return out;
}

// Maps [4, size, size] as X: "hair" (direction (0, −1), down) where `mask` is set, the bust
// depth in channel 3.
inline Maps MaskMaps(const std::vector<uint8_t>& mask, const std::vector<float>& depth, int size) {
  Maps maps(4, size, size);
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u) {
      const size_t i = static_cast<size_t>(v) * size + u;
      maps.at(0, v, u) = mask[i] ? 0.5f : 0.0f;
      maps.at(1, v, u) = 0.0f;
      maps.at(2, v, u) = mask[i] ? 1.0f : 0.0f;
      maps.at(3, v, u) = depth[i];
    }
  return maps;
}

// `mask` (size × size) grown by r pixels (a disc).
inline std::vector<uint8_t> Dilate(int size, const std::vector<uint8_t>& mask, int r) {
  std::vector<uint8_t> out(mask.size(), 0);
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u) {
      if (!mask[static_cast<size_t>(v) * size + u]) continue;
      for (int dv = -r; dv <= r; ++dv)
        for (int du = -r; du <= r; ++du) {
          const int a = u + du, b = v + dv;
          if (du * du + dv * dv > r * r || a < 0 || b < 0 || a >= size || b >= size) continue;
          out[static_cast<size_t>(b) * size + a] = 1;
        }
    }
  return out;
}

inline double Recall(const std::vector<uint8_t>& reference, const std::vector<uint8_t>& found) {
  double hit = 0, total = 0;
  for (size_t i = 0; i < reference.size(); ++i) {
    total += reference[i] != 0;
    hit += reference[i] && found[i];
  }
  return total > 0 ? hit / total : 0;
}

}  // namespace hairgan::synth_test
