// Internal data of RoughShape (synth/ only).
#pragma once

#include <vector>

#include "hairgan/synth/lattice.h"
#include "hairgan/synth/rough_shape.h"

namespace hairgan {

struct RoughShape::Data {
  synth_internal::Lattice lattice;
  std::vector<float> sdf;          // smoothed signed distance at lattice nodes, metres
  std::vector<uint8_t> occupancy;  // cleaned occupancy at lattice nodes (0 in the padding)
  int64_t occupied_count = 0;
  int64_t removed_island_voxels = 0;
  int64_t filled_hole_voxels = 0;

  explicit Data(const synth_internal::Lattice& l) : lattice(l) {}
  // Trilinear signed distance at lattice coordinates.
  double SampleSdf(const Eigen::Vector3d& l) const {
    int64_t idx[8];
    double w[8];
    lattice.Corners(l, idx, w);
    double s = 0;
    for (int c = 0; c < 8; ++c) s += w[c] * sdf[idx[c]];
    return s;
  }
};

}  // namespace hairgan
