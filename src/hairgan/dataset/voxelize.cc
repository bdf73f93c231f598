#include "hairgan/dataset/voxelize.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"

namespace hairgan {

void VoxelizeOptions::Check() const {
  CheckArgument(std::isfinite(splat_radius) && splat_radius > 0,
                "VoxelizeOptions.splat_radius must be > 0 m, got " + std::to_string(splat_radius));
  CheckArgument(
      std::isfinite(closing_radius) && closing_radius >= 0,
      "VoxelizeOptions.closing_radius must be >= 0 m, got " + std::to_string(closing_radius));
  CheckArgument(smoothing_iterations >= 0,
                "VoxelizeOptions.smoothing_iterations must be >= 0, got " +
                    std::to_string(smoothing_iterations));
  CheckArgument(
      cancel_ratio >= 0 && cancel_ratio < 1,
      "VoxelizeOptions.cancel_ratio must be in [0, 1), got " + std::to_string(cancel_ratio));
}

namespace {

// A segment in continuous voxel coordinates (col, row, dep) with its model-space unit tangent.
struct Segment {
  Eigen::Vector3f a, b;
  Eigen::Vector3f tangent;
};

std::vector<Segment> CollectSegments(const HairModel& hair, const VoxelGrid& grid) {
  std::vector<Segment> segments;
  segments.reserve(static_cast<size_t>(std::max<int64_t>(0, hair.PointCount())));
  for (size_t s = 0; s < hair.strands.size(); ++s) {
    const Strand& strand = hair.strands[s];
    for (size_t i = 0; i < strand.size(); ++i) {
      if (!strand[i].allFinite()) {
        throw InvalidArgument("VoxelizeStrands: strand " + std::to_string(s) + " point " +
                              std::to_string(i) + " is not finite");
      }
    }
    for (size_t i = 0; i + 1 < strand.size(); ++i) {
      const Eigen::Vector3f delta = strand[i + 1] - strand[i];
      const float length = delta.norm();
      if (!(length > 0)) continue;
      Segment seg;
      seg.a = grid.PointToVoxel(strand[i].cast<double>()).cast<float>();
      seg.b = grid.PointToVoxel(strand[i + 1].cast<double>()).cast<float>();
      seg.tangent = delta / length;
      segments.push_back(seg);
    }
  }
  return segments;
}

// Inclusive range of voxel indices whose centre (index + 0.5) lies within r of [lo, hi], clipped
// to [0, n). Empty when first > last.
inline void CentreRange(float lo, float hi, float r, int n, int* first, int* last) {
  *first = std::max(0, static_cast<int>(std::ceil(lo - r - 0.5f)));
  *last = std::min(n - 1, static_cast<int>(std::floor(hi + r - 0.5f)));
}

// Step 1: splat all segments (parallel over rows; each row is written by one task only).
std::vector<float> Splat(const std::vector<Segment>& segments, const VoxelGrid& grid, float r) {
  const int D = grid.depth(), H = grid.height(), W = grid.width();
  // Bin segments by the rows they reach.
  std::vector<int64_t> offsets(H + 1, 0);
  for (const Segment& s : segments) {
    int h0, h1;
    CentreRange(std::min(s.a.y(), s.b.y()), std::max(s.a.y(), s.b.y()), r, H, &h0, &h1);
    for (int h = h0; h <= h1; ++h) ++offsets[h + 1];
  }
  for (int h = 0; h < H; ++h) offsets[h + 1] += offsets[h];
  std::vector<int32_t> binned(static_cast<size_t>(offsets[H]));
  {
    std::vector<int64_t> fill(offsets.begin(), offsets.end() - 1);
    for (size_t i = 0; i < segments.size(); ++i) {
      const Segment& s = segments[i];
      int h0, h1;
      CentreRange(std::min(s.a.y(), s.b.y()), std::max(s.a.y(), s.b.y()), r, H, &h0, &h1);
      for (int h = h0; h <= h1; ++h) binned[fill[h]++] = static_cast<int32_t>(i);
    }
  }
  std::vector<float> sums(static_cast<size_t>(grid.VoxelCount()) * 4, 0.0f);
  const float r2 = r * r;
  ParallelFor(0, H, [&](int64_t h) {
    const float cy = static_cast<float>(h) + 0.5f;
    for (int64_t k = offsets[h]; k < offsets[h + 1]; ++k) {
      const Segment& s = segments[binned[k]];
      const Eigen::Vector3f u = s.b - s.a;
      const float length = u.norm();
      if (!(length > 0)) continue;  // zero length in voxel units (cannot happen, but be safe)
      const Eigen::Vector3f e = u / length;
      int w0, w1, d0, d1;
      CentreRange(std::min(s.a.x(), s.b.x()), std::max(s.a.x(), s.b.x()), r, W, &w0, &w1);
      CentreRange(std::min(s.a.z(), s.b.z()), std::max(s.a.z(), s.b.z()), r, D, &d0, &d1);
      for (int d = d0; d <= d1; ++d) {
        for (int w = w0; w <= w1; ++w) {
          const Eigen::Vector3f c(w + 0.5f, cy, d + 0.5f);
          const Eigen::Vector3f ac = c - s.a;
          const float along = ac.dot(e);
          const float perp2 = ac.squaredNorm() - along * along;
          if (perp2 >= r2) continue;
          const float half = std::sqrt(r2 - std::max(0.0f, perp2));
          const float chord = std::min(length, along + half) - std::max(0.0f, along - half);
          if (chord <= 0) continue;
          const float t = std::clamp(along, 0.0f, length);
          const float dist2 = (ac - t * e).squaredNorm();
          const float weight = chord * std::max(0.0f, 1.0f - dist2 / r2);
          if (weight <= 0) continue;
          float* acc = &sums[4 * ((static_cast<size_t>(d) * H + h) * W + w)];
          acc[0] += weight * s.tangent.x();
          acc[1] += weight * s.tangent.y();
          acc[2] += weight * s.tangent.z();
          acc[3] += weight;
        }
      }
    }
  });
  return sums;
}

// Voxel status during direction filling.
enum : uint8_t { kEmpty = 0, kSplatted = 1, kFilled = 2, kUnknown = 3 };

struct Neighbour {
  int dd, dh, dw;
  float weight;
};

std::vector<Neighbour> Neighbours26() {
  std::vector<Neighbour> n;
  for (int dd = -1; dd <= 1; ++dd) {
    for (int dh = -1; dh <= 1; ++dh) {
      for (int dw = -1; dw <= 1; ++dw) {
        if (dd == 0 && dh == 0 && dw == 0) continue;
        n.push_back({dd, dh, dw, 1.0f / std::sqrt(float(dd * dd + dh * dh + dw * dw))});
      }
    }
  }
  return n;
}

// Step 4: directions of kUnknown voxels from their neighbours, then smoothing of kFilled voxels.
void DiffuseDirections(const VoxelizeOptions& options, std::vector<uint8_t>& status,
                       std::vector<Eigen::Vector3f>& dirs, int D, int H, int W) {
  const std::vector<Neighbour> neighbours = Neighbours26();
  std::vector<int64_t> unknown;
  for (size_t i = 0; i < status.size(); ++i) {
    if (status[i] == kUnknown) unknown.push_back(static_cast<int64_t>(i));
  }
  const std::vector<int64_t> filled_all = unknown;
  // Mean of the known neighbours of voxel i; returns false when none is known.
  auto neighbour_mean = [&](int64_t i, Eigen::Vector3f* out) {
    const int w = static_cast<int>(i % W), h = static_cast<int>((i / W) % H),
              d = static_cast<int>(i / (int64_t{W} * H));
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    bool any = false;
    for (const Neighbour& n : neighbours) {
      const int nd = d + n.dd, nh = h + n.dh, nw = w + n.dw;
      if (nd < 0 || nh < 0 || nw < 0 || nd >= D || nh >= H || nw >= W) continue;
      const size_t j = (static_cast<size_t>(nd) * H + nh) * W + nw;
      if (status[j] != kSplatted && status[j] != kFilled) continue;
      sum += n.weight * dirs[j];
      any = true;
    }
    if (!any) return false;
    const float norm = sum.norm();
    *out = norm > 1e-6f ? Eigen::Vector3f(sum / norm) : Eigen::Vector3f(0, -1, 0);
    return true;
  };
  std::vector<Eigen::Vector3f> next(unknown.size());
  std::vector<uint8_t> found(unknown.size());
  while (!unknown.empty()) {
    next.resize(unknown.size());
    found.assign(unknown.size(), 0);
    ParallelFor(0, static_cast<int64_t>(unknown.size()),
                [&](int64_t k) { found[k] = neighbour_mean(unknown[k], &next[k]); });
    std::vector<int64_t> remaining;
    for (size_t k = 0; k < unknown.size(); ++k) {
      if (found[k]) {
        dirs[unknown[k]] = next[k];
        status[unknown[k]] = kFilled;
      } else {
        remaining.push_back(unknown[k]);
      }
    }
    if (remaining.size() == unknown.size()) {  // components without any splatted voxel
      for (int64_t i : remaining) {
        dirs[i] = Eigen::Vector3f(0, -1, 0);
        status[i] = kFilled;
      }
      remaining.clear();
    }
    unknown.swap(remaining);
  }
  next.resize(filled_all.size());
  for (int it = 0; it < options.smoothing_iterations && !filled_all.empty(); ++it) {
    ParallelFor(0, static_cast<int64_t>(filled_all.size()), [&](int64_t k) {
      Eigen::Vector3f mean;
      next[k] = neighbour_mean(filled_all[k], &mean) ? mean : dirs[filled_all[k]];
    });
    for (size_t k = 0; k < filled_all.size(); ++k) dirs[filled_all[k]] = next[k];
  }
}

}  // namespace

Volume VoxelizeStrandsExcluding(const VoxelizeOptions& options, const HairModel& hair,
                                const VoxelGrid& grid, const VoxelMask& excluded,
                                VoxelizeStats* stats) {
  options.Check();
  const int D = grid.depth(), H = grid.height(), W = grid.width();
  CheckArgument(excluded.depth == D && excluded.height == H && excluded.width == W,
                "VoxelizeStrands: excluded mask is " + std::to_string(excluded.depth) + "x" +
                    std::to_string(excluded.height) + "x" + std::to_string(excluded.width) +
                    ", grid is " + std::to_string(D) + "x" + std::to_string(H) + "x" +
                    std::to_string(W));
  const size_t n = static_cast<size_t>(grid.VoxelCount());
  const float r = static_cast<float>(std::max(options.splat_radius / grid.step(), 0.9));

  const std::vector<float> sums = Splat(CollectSegments(hair, grid), grid, r);

  VoxelizeStats st;
  VoxelMask occupied(D, H, W);
  std::vector<uint8_t> status(n, kEmpty);
  std::vector<Eigen::Vector3f> dirs(n, Eigen::Vector3f::Zero());
  const float cancel = static_cast<float>(options.cancel_ratio);
  for (size_t i = 0; i < n; ++i) {
    const float* acc = &sums[4 * i];
    if (excluded.data[i]) {
      ++st.excluded;
      continue;
    }
    if (!(acc[3] > 0)) continue;
    occupied.data[i] = 1;
    ++st.splatted;
    const Eigen::Vector3f s(acc[0], acc[1], acc[2]);
    const float norm = s.norm();
    if (norm > 0 && norm >= cancel * acc[3]) {
      dirs[i] = s / norm;
      status[i] = kSplatted;
    } else {
      status[i] = kUnknown;
      ++st.cancelled;
    }
  }

  VoxelMask filled = occupied;
  if (options.closing_radius > 0 && st.splatted > 0) {
    filled = CloseMask(occupied, options.closing_radius / grid.step());
    for (size_t i = 0; i < n; ++i) filled.data[i] &= !excluded.data[i];
  }
  st.closed = filled.Count() - st.splatted;
  if (options.fill_cavities && st.splatted > 0) {
    const int64_t before = filled.Count();
    filled = FillCavities(filled, &excluded);
    st.cavities = filled.Count() - before;
  }
  for (size_t i = 0; i < n; ++i) {
    if (filled.data[i] && status[i] == kEmpty) status[i] = kUnknown;
  }
  DiffuseDirections(options, status, dirs, D, H, W);

  Volume volume(3, D, H, W);
  for (size_t i = 0; i < n; ++i) {
    if (status[i] == kEmpty) continue;
    ++st.occupied;
    volume.data[i] = dirs[i].x();
    volume.data[n + i] = dirs[i].y();
    volume.data[2 * n + i] = dirs[i].z();
  }
  if (stats) *stats = st;
  return volume;
}

}  // namespace hairgan
