#include "hairgan/dataset/voxel_mask.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"

namespace hairgan {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// 1D squared distance transform of a sampled function (Felzenszwalb & Huttenlocher's lower
// envelope of parabolas): out[q] = min_p (q − p)² + f[p]; sites with f = +inf are skipped.
void DistanceTransform1d(const std::vector<float>& f, std::vector<float>& out, std::vector<int>& v,
                         std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  v.resize(n);
  z.resize(n + 1);
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -std::numeric_limits<double>::infinity();
      z[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    const double fq = static_cast<double>(f[q]) + double(q) * q;
    double s;
    while (true) {
      const int p = v[k];
      s = (fq - (static_cast<double>(f[p]) + double(p) * p)) / (2.0 * (q - p));
      if (s <= z[k] && k > 0) {
        --k;
      } else {
        break;
      }
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  out.resize(n);
  if (k < 0) {
    std::fill(out.begin(), out.end(), kInf);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = q - v[j];
    out[q] = static_cast<float>(dq * dq + f[v[j]]);
  }
}

// One separable pass along an axis of a [D, H, W] float grid, in place.
// axis 0 = w (stride 1), 1 = h (stride W), 2 = d (stride H·W).
void TransformAxis(std::vector<float>& g, int depth, int height, int width, int axis) {
  const int64_t n = axis == 0 ? width : axis == 1 ? height : depth;
  const int64_t stride = axis == 0 ? 1 : axis == 1 ? width : int64_t{width} * height;
  const int64_t lines = int64_t{depth} * height * width / n;
  ParallelFor(0, lines, [&](int64_t line) {
    int64_t base;
    if (axis == 0) {
      base = line * width;
    } else if (axis == 1) {
      const int64_t d = line / width, w = line % width;
      base = d * height * width + w;
    } else {
      base = line;  // (h, w) pairs enumerate the first H·W offsets
    }
    thread_local std::vector<float> f, out;
    thread_local std::vector<int> v;
    thread_local std::vector<double> z;
    f.resize(n);
    for (int64_t i = 0; i < n; ++i) f[i] = g[base + i * stride];
    DistanceTransform1d(f, out, v, z);
    for (int64_t i = 0; i < n; ++i) g[base + i * stride] = out[i];
  });
}

}  // namespace

int64_t VoxelMask::Count() const {
  int64_t n = 0;
  for (uint8_t x : data) n += x != 0;
  return n;
}

VoxelMask OccupancyMask(const Volume& volume) {
  CheckArgument(volume.channels == 3, "OccupancyMask: volume must have 3 channels, got " +
                                          std::to_string(volume.channels));
  VoxelMask mask(volume.depth, volume.height, volume.width);
  const int64_t n = volume.VoxelCount();
  for (int64_t i = 0; i < n; ++i) {
    const float x = volume.data[i], y = volume.data[n + i], z = volume.data[2 * n + i];
    mask.data[i] = x * x + y * y + z * z > 0.25f;
  }
  return mask;
}

std::vector<float> SquaredDistanceTransform(const VoxelMask& features) {
  std::vector<float> g(features.data.size());
  for (size_t i = 0; i < g.size(); ++i) g[i] = features.data[i] ? 0.0f : kInf;
  for (int axis = 0; axis < 3; ++axis) {
    TransformAxis(g, features.depth, features.height, features.width, axis);
  }
  return g;
}

VoxelMask CloseMask(const VoxelMask& mask, double radius) {
  CheckArgument(mask.VoxelCount() > 0, "CloseMask: empty mask");
  if (radius <= 0) return mask;
  const int pad = static_cast<int>(std::ceil(radius)) + 1;
  const int pd = mask.depth + 2 * pad, ph = mask.height + 2 * pad, pw = mask.width + 2 * pad;
  VoxelMask padded(pd, ph, pw);
  for (int d = 0; d < mask.depth; ++d) {
    for (int h = 0; h < mask.height; ++h) {
      for (int w = 0; w < mask.width; ++w) {
        padded.at(d + pad, h + pad, w + pad) = mask.at(d, h, w) != 0;
      }
    }
  }
  const float r2 = static_cast<float>(radius * radius) + 1e-4f;
  // Dilation: within the radius of a set voxel. `padded` then holds the complement of it.
  std::vector<float> dist = SquaredDistanceTransform(padded);
  for (size_t i = 0; i < dist.size(); ++i) padded.data[i] = !(dist[i] <= r2);
  // Erosion of the dilation: farther than the radius from every voxel outside the dilation.
  dist = SquaredDistanceTransform(padded);
  VoxelMask closed = mask;
  for (int d = 0; d < mask.depth; ++d) {
    for (int h = 0; h < mask.height; ++h) {
      for (int w = 0; w < mask.width; ++w) {
        const size_t pi = padded.Index(d + pad, h + pad, w + pad);
        if (dist[pi] > r2) closed.at(d, h, w) = 1;
      }
    }
  }
  return closed;
}

VoxelMask EnclosedVoxels(const VoxelMask& mask, const VoxelMask* walls) {
  CheckArgument(walls == nullptr || walls->SameShape(mask),
                "EnclosedVoxels: walls and mask differ in shape");
  const int D = mask.depth, H = mask.height, W = mask.width;
  VoxelMask reached(D, H, W);
  auto open = [&](size_t i) { return !mask.data[i] && !(walls && walls->data[i]); };
  std::vector<int64_t> queue;
  queue.reserve(static_cast<size_t>(mask.VoxelCount() / 4));
  auto push = [&](int d, int h, int w) {
    const size_t i = mask.Index(d, h, w);
    if (!reached.data[i] && open(i)) {
      reached.data[i] = 1;
      queue.push_back(static_cast<int64_t>(i));
    }
  };
  for (int d = 0; d < D; ++d) {
    for (int h = 0; h < H; ++h) {
      for (int w = 0; w < W; ++w) {
        if (d == 0 || h == 0 || w == 0 || d == D - 1 || h == H - 1 || w == W - 1) push(d, h, w);
      }
    }
  }
  for (size_t head = 0; head < queue.size(); ++head) {
    const int64_t i = queue[head];
    const int w = static_cast<int>(i % W), h = static_cast<int>((i / W) % H),
              d = static_cast<int>(i / (int64_t{W} * H));
    if (w > 0) push(d, h, w - 1);
    if (w + 1 < W) push(d, h, w + 1);
    if (h > 0) push(d, h - 1, w);
    if (h + 1 < H) push(d, h + 1, w);
    if (d > 0) push(d - 1, h, w);
    if (d + 1 < D) push(d + 1, h, w);
  }
  VoxelMask enclosed(D, H, W);
  for (size_t i = 0; i < enclosed.data.size(); ++i) enclosed.data[i] = open(i) && !reached.data[i];
  return enclosed;
}

VoxelMask FillCavities(const VoxelMask& mask, const VoxelMask* walls) {
  VoxelMask filled = mask;
  const VoxelMask enclosed = EnclosedVoxels(mask, walls);
  for (size_t i = 0; i < filled.data.size(); ++i) filled.data[i] |= enclosed.data[i];
  return filled;
}

}  // namespace hairgan
