// The bust-dependent part of the voxeliser (links the bust layer).
#include <algorithm>
#include <cmath>

#include "hairgan/bust/bust.h"
#include "hairgan/core/threads.h"
#include "hairgan/dataset/voxelize.h"

namespace hairgan {

namespace {

// Decides the voxels of the block [d0, d0+n) × [h0, h0+n) × [w0, w0+n) (clipped to the grid).
void MaskBlock(const Bust& bust, const VoxelGrid& grid, int d0, int h0, int w0, int n,
               VoxelMask& mask) {
  const int d1 = std::min(grid.depth(), d0 + n), h1 = std::min(grid.height(), h0 + n),
            w1 = std::min(grid.width(), w0 + n);
  if (d0 >= d1 || h0 >= h1 || w0 >= w1) return;
  if (n > 1) {
    // Centre of the voxel centres of the block and the largest distance from it to one of them.
    const Eigen::Vector3d lo = grid.VoxelCenter(d0, h0, w0);
    const Eigen::Vector3d hi = grid.VoxelCenter(d1 - 1, h1 - 1, w1 - 1);
    const Eigen::Vector3d centre = 0.5 * (lo + hi);
    const double reach = 0.5 * (hi - lo).norm() * (1 + 1e-9) + 1e-12;
    const double sd = bust.SignedDistance(centre);
    if (sd > reach || sd < -reach) {
      const uint8_t value = sd < 0;
      for (int d = d0; d < d1; ++d) {
        for (int h = h0; h < h1; ++h) {
          for (int w = w0; w < w1; ++w) mask.at(d, h, w) = value;
        }
      }
      return;
    }
    const int half = (n + 1) / 2;
    for (int dd = 0; dd < 2; ++dd) {
      for (int dh = 0; dh < 2; ++dh) {
        for (int dw = 0; dw < 2; ++dw) {
          MaskBlock(bust, grid, d0 + dd * half, h0 + dh * half, w0 + dw * half, half, mask);
        }
      }
    }
    return;
  }
  mask.at(d0, h0, w0) = bust.SignedDistance(grid.VoxelCenter(d0, h0, w0)) < 0;
}

}  // namespace

VoxelMask BustMask(const Bust& bust, const VoxelGrid& grid) {
  constexpr int kBlock = 8;
  VoxelMask mask(grid.depth(), grid.height(), grid.width());
  const int bd = (grid.depth() + kBlock - 1) / kBlock, bh = (grid.height() + kBlock - 1) / kBlock,
            bw = (grid.width() + kBlock - 1) / kBlock;
  // Blocks write disjoint voxels.
  ParallelFor(0, int64_t{bd} * bh * bw, [&](int64_t b) {
    const int w = static_cast<int>(b % bw), h = static_cast<int>((b / bw) % bh),
              d = static_cast<int>(b / (int64_t{bw} * bh));
    MaskBlock(bust, grid, d * kBlock, h * kBlock, w * kBlock, kBlock, mask);
  });
  return mask;
}

Volume VoxelizeStrands(const VoxelizeOptions& options, const HairModel& hair, const VoxelGrid& grid,
                       const Bust* bust, VoxelizeStats* stats) {
  const VoxelMask excluded =
      bust ? BustMask(*bust, grid) : VoxelMask(grid.depth(), grid.height(), grid.width());
  return VoxelizeStrandsExcluding(options, hair, grid, excluded, stats);
}

}  // namespace hairgan
