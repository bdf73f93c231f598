// Dense padded lattices over the model box, shared by the synth stages (internal to synth/).
//
// A Lattice covers the voxel grid of an orientation volume (D × H × W, core/model_space.h) plus
// `pad` extra voxels on every side, so that level sets of shapes touching the box stay closed.
// Lattice coordinates (i, j, k) are continuous, integer at voxel CENTRES:
//   i = col − 0.5 + pad,  j = row − 0.5 + pad,  k = dep − 0.5 + pad
// (col, row, dep as in VoxelGrid::PointToVoxel). Voxel (d, h, w) of the volume sits at lattice node
// (w + pad, h + pad, d + pad). Array sizes: nx = W + 2·pad, ny = H + 2·pad, nz = D + 2·pad;
// storage index (k·ny + j)·nx + i (i fastest). Note that j grows downwards (−y) and k towards −z.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hairgan/core/model_space.h"

namespace hairgan::synth_internal {

class Lattice {
 public:
  Lattice(const VoxelGrid& grid, int pad)
      : grid_(grid),
        pad_(pad),
        nx_(grid.width() + 2 * pad),
        ny_(grid.height() + 2 * pad),
        nz_(grid.depth() + 2 * pad) {}

  const VoxelGrid& grid() const { return grid_; }
  int pad() const { return pad_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  int64_t size() const { return int64_t{nx_} * ny_ * nz_; }
  double step() const { return grid_.step(); }
  int64_t Index(int i, int j, int k) const { return (int64_t{k} * ny_ + j) * nx_ + i; }
  bool InRange(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < nx_ && j < ny_ && k < nz_;
  }

  Eigen::Vector3d PointToLattice(const Eigen::Vector3d& p) const {
    return grid_.PointToVoxel(p) - Eigen::Vector3d::Constant(0.5 - pad_);
  }
  Eigen::Vector3d LatticeToPoint(const Eigen::Vector3d& l) const {
    return grid_.VoxelToPoint(l + Eigen::Vector3d::Constant(0.5 - pad_));
  }
  // A gradient taken in lattice coordinates, expressed per metre in model space.
  Eigen::Vector3d GradientToModel(const Eigen::Vector3d& g) const {
    return Eigen::Vector3d(g.x(), -g.y(), -g.z()) / grid_.step();
  }
  // Nearest lattice node of a model-space point (may be out of range).
  Eigen::Vector3i NearestNode(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d l = PointToLattice(p);
    return {static_cast<int>(std::lround(l.x())), static_cast<int>(std::lround(l.y())),
            static_cast<int>(std::lround(l.z()))};
  }

  // Trilinear interpolation weights of lattice point l, clamped to the lattice: the 8 corner
  // indices and weights (corner c has offsets (c&1, c>>1&1, c>>2&1)).
  void Corners(const Eigen::Vector3d& l, int64_t index[8], double weight[8]) const {
    const double x = std::clamp(l.x(), 0.0, nx_ - 1.0);
    const double y = std::clamp(l.y(), 0.0, ny_ - 1.0);
    const double z = std::clamp(l.z(), 0.0, nz_ - 1.0);
    const int i0 = std::min(static_cast<int>(x), nx_ - 2);
    const int j0 = std::min(static_cast<int>(y), ny_ - 2);
    const int k0 = std::min(static_cast<int>(z), nz_ - 2);
    const double fx = x - i0, fy = y - j0, fz = z - k0;
    for (int c = 0; c < 8; ++c) {
      const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
      index[c] = Index(i0 + di, j0 + dj, k0 + dk);
      weight[c] = (di ? fx : 1 - fx) * (dj ? fy : 1 - fy) * (dk ? fz : 1 - fz);
    }
  }

 private:
  VoxelGrid grid_;
  int pad_, nx_, ny_, nz_;
};

}  // namespace hairgan::synth_internal
