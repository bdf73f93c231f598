#include "hairgan/synth/warp_volume.h"

#include <array>
#include <cmath>

#include "hairgan/bust/cranium_map.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/threads.h"

namespace hairgan {

Volume WarpVolumeToCranium(const Volume& volume, const Eigen::Isometry3d& pose,
                           const BustOptions& fitted) {
  if (fitted.cranium_width_scale == 1.0 && fitted.cranium_shift_x == 0.0) return volume;
  const VoxelGrid grid(volume.depth, volume.height, volume.width);
  const Eigen::Isometry3d to_bust = pose.inverse();
  const Eigen::Matrix3d rotation = pose.linear(), back = to_bust.linear();
  Volume out(3, volume.depth, volume.height, volume.width);
  auto vector_at = [&](int d, int h, int w) -> Eigen::Vector3d {
    if (d < 0 || h < 0 || w < 0 || d >= volume.depth || h >= volume.height || w >= volume.width)
      return Eigen::Vector3d::Zero();
    return volume.Vector(d, h, w).cast<double>();
  };
  ParallelFor(0, int64_t{volume.depth}, [&](int64_t dd) {
    const int d = static_cast<int>(dd);
    for (int h = 0; h < volume.height; ++h)
      for (int w = 0; w < volume.width; ++w) {
        const Eigen::Vector3d q = to_bust * grid.VoxelCenter(d, h, w);
        const Eigen::Vector3d q0 = CraniumFitUnmap(fitted, q);
        // Trilinear over the voxel centres around the source point.
        const Eigen::Vector3d c = grid.PointToVoxel(pose * q0) - Eigen::Vector3d::Constant(0.5);
        const int w0 = static_cast<int>(std::floor(c.x())),
                  h0 = static_cast<int>(std::floor(c.y())),
                  d0 = static_cast<int>(std::floor(c.z()));
        const double fx = c.x() - w0, fy = c.y() - h0, fz = c.z() - d0;
        std::array<Eigen::Vector3d, 8> corner;
        std::array<double, 8> weight;
        int strongest = 0;
        for (int k = 0; k < 8; ++k) {
          const int dw = k & 1, dh = (k >> 1) & 1, ddp = (k >> 2) & 1;
          corner[k] = vector_at(d0 + ddp, h0 + dh, w0 + dw);
          weight[k] = (dw ? fx : 1 - fx) * (dh ? fy : 1 - fy) * (ddp ? fz : 1 - fz);
          if (corner[k].squaredNorm() > corner[strongest].squaredNorm()) strongest = k;
        }
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int k = 0; k < 8; ++k)
          sum += weight[k] * (corner[k].dot(corner[strongest]) < 0 ? -corner[k] : corner[k]);
        const double length = sum.norm();
        if (length < 1e-9) continue;
        Eigen::Matrix3d jacobian;
        CraniumFitMap(fitted, q0, &jacobian);
        Eigen::Vector3d v = rotation * (jacobian * (back * sum));
        v *= length / std::max(1e-12, v.norm());
        for (int k = 0; k < 3; ++k) out.at(k, d, h, w) = static_cast<float>(v[k]);
      }
  });
  return out;
}

}  // namespace hairgan
