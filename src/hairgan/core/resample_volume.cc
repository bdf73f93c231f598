#include "hairgan/core/resample_volume.h"

#include <array>
#include <cmath>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/threads.h"

namespace hairgan {
namespace {

// The 8 input voxels around a source point and their trilinear weights; corners outside the grid
// have inside = false.
struct Corners {
  std::array<int, 8> d, h, w;
  std::array<bool, 8> inside;
  double fw, fh, fd;  // the point's fractions between the lower and upper centres
  template <typename T>
  T Weight(int k) const {
    const T a = static_cast<T>(fw), b = static_cast<T>(fh), c = static_cast<T>(fd);
    return ((k & 1) ? a : 1 - a) * (((k >> 1) & 1) ? b : 1 - b) * (((k >> 2) & 1) ? c : 1 - c);
  }
};

Corners CornersAround(const VoxelGrid& grid, const Volume& volume, const Eigen::Vector3d& point) {
  // Continuous voxel coordinates, shifted so that voxel centres are integers.
  const Eigen::Vector3d c = grid.PointToVoxel(point) - Eigen::Vector3d::Constant(0.5);
  const int w0 = static_cast<int>(std::floor(c.x())), h0 = static_cast<int>(std::floor(c.y())),
            d0 = static_cast<int>(std::floor(c.z()));
  Corners out;
  out.fw = c.x() - w0;
  out.fh = c.y() - h0;
  out.fd = c.z() - d0;
  for (int k = 0; k < 8; ++k) {
    out.w[k] = w0 + (k & 1);
    out.h[k] = h0 + ((k >> 1) & 1);
    out.d[k] = d0 + ((k >> 2) & 1);
    out.inside[k] = out.w[k] >= 0 && out.h[k] >= 0 && out.d[k] >= 0 && out.w[k] < volume.width &&
                    out.h[k] < volume.height && out.d[k] < volume.depth;
  }
  return out;
}

// kUnitOccupancy (float arithmetic, as the dataset's poses have always been computed).
bool UnitOccupancySample(const Volume& volume, const Corners& corners,
                         const Eigen::Matrix3d& vector_map, Eigen::Vector3f* out) {
  float occupancy = 0, best_weight = 0;
  Eigen::Vector3f sum = Eigen::Vector3f::Zero(), best = Eigen::Vector3f::Zero();
  for (int k = 0; k < 8; ++k) {
    if (!corners.inside[k] || !volume.Occupied(corners.d[k], corners.h[k], corners.w[k])) continue;
    const float weight = corners.Weight<float>(k);
    const Eigen::Vector3f v = volume.Vector(corners.d[k], corners.h[k], corners.w[k]);
    occupancy += weight;
    sum += weight * v;
    if (weight > best_weight) {
      best_weight = weight;
      best = v;
    }
  }
  if (occupancy < 0.5f) return false;
  const float norm = sum.norm();
  const Eigen::Vector3f dir = norm > 0.1f * occupancy ? Eigen::Vector3f(sum / norm) : best;
  *out = (vector_map.cast<float>() * dir).normalized();
  return true;
}

// kSignedLength.
bool SignedLengthSample(const Volume& volume, const Corners& corners,
                        const Eigen::Matrix3d& vector_map, Eigen::Vector3f* out) {
  std::array<Eigen::Vector3d, 8> corner;
  int longest = 0;
  for (int k = 0; k < 8; ++k) {
    corner[k] = Eigen::Vector3d::Zero();
    if (corners.inside[k])
      corner[k] = volume.Vector(corners.d[k], corners.h[k], corners.w[k]).cast<double>();
    if (corner[k].squaredNorm() > corner[longest].squaredNorm()) longest = k;
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < 8; ++k)
    sum +=
        corners.Weight<double>(k) * (corner[k].dot(corner[longest]) < 0 ? -corner[k] : corner[k]);
  const double length = sum.norm();
  if (length < 1e-9) return false;
  const Eigen::Vector3d v = vector_map * sum;
  *out = (v * (length / std::max(1e-12, v.norm()))).cast<float>();
  return true;
}

}  // namespace

Volume ResampleVolume(const Volume& volume, ResampleRule rule,
                      const std::function<ResampleSource(const Eigen::Vector3d&)>& source) {
  CheckArgument(volume.channels == 3, "ResampleVolume: volume must have 3 channels, got " +
                                          std::to_string(volume.channels));
  const VoxelGrid grid(volume.depth, volume.height, volume.width);
  Volume out(3, volume.depth, volume.height, volume.width);
  ParallelFor(0, int64_t{volume.depth}, [&](int64_t dd) {
    const int d = static_cast<int>(dd);
    for (int h = 0; h < volume.height; ++h)
      for (int w = 0; w < volume.width; ++w) {
        const ResampleSource s = source(grid.VoxelCenter(d, h, w));
        const Corners corners = CornersAround(grid, volume, s.point);
        Eigen::Vector3f v;
        const bool occupied = rule == ResampleRule::kUnitOccupancy
                                  ? UnitOccupancySample(volume, corners, s.vector_map, &v)
                                  : SignedLengthSample(volume, corners, s.vector_map, &v);
        if (!occupied) continue;
        for (int k = 0; k < 3; ++k) out.at(k, d, h, w) = v[k];
      }
  });
  return out;
}

}  // namespace hairgan
