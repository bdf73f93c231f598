// Binary voxel masks and the morphology the voxeliser needs: exact Euclidean distance transform,
// ball closing and cavity filling.
//
// A VoxelMask has the [D, H, W] layout of core/types.h Volume (w fastest):
//   data[(d·H + h)·W + w], d = 0 nearest the camera, h = 0 the top row; 1 = set, 0 = clear.
// Distances are measured between voxel centres in voxel units (all voxels are cubes).
#pragma once

#include <cstdint>
#include <vector>

#include "hairgan/core/types.h"

namespace hairgan {

struct VoxelMask {
  int depth = 0, height = 0, width = 0;
  std::vector<uint8_t> data;

  VoxelMask() = default;
  VoxelMask(int d, int h, int w)
      : depth(d), height(h), width(w), data(static_cast<size_t>(d) * h * w, 0) {}
  int64_t VoxelCount() const { return int64_t{depth} * height * width; }
  size_t Index(int d, int h, int w) const {
    return (static_cast<size_t>(d) * height + h) * width + w;
  }
  uint8_t& at(int d, int h, int w) { return data[Index(d, h, w)]; }
  uint8_t at(int d, int h, int w) const { return data[Index(d, h, w)]; }
  // Number of set voxels.
  int64_t Count() const;
  bool SameShape(const VoxelMask& other) const {
    return depth == other.depth && height == other.height && width == other.width;
  }
};

// Occupancy of an orientation volume [3, D, H, W]: set where ‖v‖ > 0.5 (DESIGN.md §3).
VoxelMask OccupancyMask(const Volume& volume);

// Exact squared Euclidean distance (voxel units) from every voxel centre to the centre of the
// nearest set voxel of `features`; +infinity everywhere when no voxel is set. Separable lower-
// envelope algorithm (linear in the voxel count), parallel over lines (core ParallelFor).
// Layout as VoxelMask.
std::vector<float> SquaredDistanceTransform(const VoxelMask& features);

// Morphological closing by a ball of `radius` voxels (real-valued; the ball is the set of voxel
// offsets v with ‖v‖ ≤ radius): dilation then erosion, computed with distance transforms on a
// grid padded by the radius so that the box boundary neither erodes nor creates hair. The result
// contains `mask`. radius ≤ 0 returns `mask` unchanged. Throws InvalidArgument for an empty mask.
VoxelMask CloseMask(const VoxelMask& mask, double radius);

// Fills enclosed cavities: every clear voxel that cannot be reached from the outside of the grid
// through clear voxels (6-connected steps) is set. Voxels set in `walls` (may be null; same shape)
// are never filled and block the flood like set voxels (used for the bust). Returns the filled mask
// (walls are not included in it).
VoxelMask FillCavities(const VoxelMask& mask, const VoxelMask* walls = nullptr);

// The clear, non-wall voxels that are NOT reachable from outside the grid (6-connected through
// clear, non-wall voxels): the cavities FillCavities would fill. `walls` may be null.
VoxelMask EnclosedVoxels(const VoxelMask& mask, const VoxelMask* walls = nullptr);

}  // namespace hairgan
