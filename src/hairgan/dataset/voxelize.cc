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

// A segment in continuous voxel coordinates (col, row, dep): start a, unit direction e, length
// (voxel units), with its model-space unit tangent.
struct Segment {
  Eigen::Vector3f a, e;
  float length;
  Eigen::Vector3f tangent;
  float LowY() const { return std::min(a.y(), a.y() + length * e.y()); }
  float HighY() const { return std::max(a.y(), a.y() + length * e.y()); }
};

// The segments of all strands. Runs of consecutive segments whose directions stay within
// `merge_cos` (cosine of the merge angle) of their common chord, with the chord at most
// `merge_length` voxels, become one segment along the chord (options.merge_angle_deg).
std::vector<Segment> CollectSegments(const HairModel& hair, const VoxelGrid& grid, float merge_cos,
                                     float merge_length) {
  const int64_t strands = static_cast<int64_t>(hair.strands.size());
  std::vector<int64_t> first(strands + 1, 0);
  for (int64_t s = 0; s < strands; ++s) {
    first[s + 1] = first[s] + std::max<int64_t>(0, int64_t(hair.strands[s].size()) - 1);
  }
  std::vector<Segment> segments(static_cast<size_t>(first[strands]));
  std::vector<int64_t> count(strands, 0);
  // The model → voxel map is x ↦ (x − o)/step with the y and z axes flipped (model_space.h).
  const Eigen::Vector3f flip(1.0f, -1.0f, -1.0f);
  const float inv_step = static_cast<float>(1.0 / grid.step());
  ParallelFor(0, strands, [&](int64_t s) {
    const Strand& p = hair.strands[s];
    const int n = static_cast<int>(p.size());
    for (int i = 0; i < n; ++i) {
      if (!p[i].allFinite()) {
        throw InvalidArgument("VoxelizeStrands: strand " + std::to_string(s) + " point " +
                              std::to_string(i) + " is not finite");
      }
    }
    Segment* out = &segments[first[s]];
    int64_t emitted = 0;
    int anchor = 0;
    while (anchor + 1 < n) {
      int end = anchor + 1;
      // Extend the run while every sub-segment stays within the merge angle of the chord.
      while (end + 1 < n) {
        const Eigen::Vector3f chord = p[end + 1] - p[anchor];
        const float chord_length = chord.norm();
        if (!(chord_length > 0) || chord_length * inv_step > merge_length) break;
        bool straight = true;
        for (int k = anchor; k <= end && straight; ++k) {
          const Eigen::Vector3f sub = p[k + 1] - p[k];
          const float sub_length = sub.norm();
          straight = sub_length == 0 || sub.dot(chord) >= merge_cos * sub_length * chord_length;
        }
        if (!straight) break;
        ++end;
      }
      const Eigen::Vector3f delta = p[end] - p[anchor];
      const float length = delta.norm();
      if (length > 0) {
        Segment& seg = out[emitted++];
        seg.a = grid.PointToVoxel(p[anchor].cast<double>()).cast<float>();
        seg.tangent = delta / length;
        seg.e = seg.tangent.cwiseProduct(flip);
        seg.length = length * inv_step;
      }
      anchor = end;
    }
    count[s] = emitted;
  });
  size_t out = 0;
  for (int64_t s = 0; s < strands; ++s) {
    for (int64_t i = 0; i < count[s]; ++i) segments[out++] = segments[first[s] + i];
  }
  segments.resize(out);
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
    CentreRange(s.LowY(), s.HighY(), r, H, &h0, &h1);
    for (int h = h0; h <= h1; ++h) ++offsets[h + 1];
  }
  for (int h = 0; h < H; ++h) offsets[h + 1] += offsets[h];
  std::vector<int32_t> binned(static_cast<size_t>(offsets[H]));
  {
    std::vector<int64_t> fill(offsets.begin(), offsets.end() - 1);
    for (size_t i = 0; i < segments.size(); ++i) {
      const Segment& s = segments[i];
      int h0, h1;
      CentreRange(s.LowY(), s.HighY(), r, H, &h0, &h1);
      for (int h = h0; h <= h1; ++h) binned[fill[h]++] = static_cast<int32_t>(i);
    }
  }
  std::vector<float> sums(static_cast<size_t>(grid.VoxelCount()) * 4, 0.0f);
  const float r2 = r * r;
  ParallelFor(0, H, [&](int64_t h) {
    const float cy = static_cast<float>(h) + 0.5f;
    for (int64_t k = offsets[h]; k < offsets[h + 1]; ++k) {
      const Segment& s = segments[binned[k]];
      const Eigen::Vector3f& e = s.e;
      const float length = s.length;
      const Eigen::Vector3f b = s.a + length * e;
      int w0, w1, d0, d1;
      CentreRange(std::min(s.a.x(), b.x()), std::max(s.a.x(), b.x()), r, W, &w0, &w1);
      CentreRange(std::min(s.a.z(), b.z()), std::max(s.a.z(), b.z()), r, D, &d0, &d1);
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
// Directions live in the planar output volume (channel c of voxel i at c·N + i).
void DiffuseDirections(const VoxelizeOptions& options, std::vector<uint8_t>& status,
                       Volume& volume) {
  const int D = volume.depth, H = volume.height, W = volume.width;
  const size_t N = static_cast<size_t>(volume.VoxelCount());
  float* data = volume.data.data();
  auto get = [data, N](size_t i) { return Eigen::Vector3f(data[i], data[N + i], data[2 * N + i]); };
  auto set = [data, N](size_t i, const Eigen::Vector3f& v) {
    data[i] = v.x();
    data[N + i] = v.y();
    data[2 * N + i] = v.z();
  };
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
      sum += n.weight * get(j);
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
        set(unknown[k], next[k]);
        status[unknown[k]] = kFilled;
      } else {
        remaining.push_back(unknown[k]);
      }
    }
    if (remaining.size() == unknown.size()) {  // components without any splatted voxel
      for (int64_t i : remaining) {
        set(i, Eigen::Vector3f(0, -1, 0));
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
      next[k] = neighbour_mean(filled_all[k], &mean) ? mean : get(filled_all[k]);
    });
    for (size_t k = 0; k < filled_all.size(); ++k) set(filled_all[k], next[k]);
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

  const float merge_cos = static_cast<float>(std::cos(options.merge_angle_deg * M_PI / 180.0));
  const std::vector<float> sums = Splat(
      CollectSegments(hair, grid, merge_cos, options.merge_angle_deg > 0 ? 1.5f : 0.0f), grid, r);

  VoxelizeStats st;
  VoxelMask occupied(D, H, W);
  std::vector<uint8_t> status(n, kEmpty);
  Volume volume(3, D, H, W);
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
      volume.data[i] = acc[0] / norm;
      volume.data[n + i] = acc[1] / norm;
      volume.data[2 * n + i] = acc[2] / norm;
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
  DiffuseDirections(options, status, volume);
  for (size_t i = 0; i < n; ++i) st.occupied += status[i] != kEmpty;
  if (stats) *stats = st;
  return volume;
}

}  // namespace hairgan
