// Resampling an orientation volume through a map of model space: the training poses (pose.h
// ApplyPose) and the predicted volume moved with the bust's fitted cranium (synth/warp_volume.h).
//
// Output voxel centre p (model space, on the voxel grid of the volume's size, model_space.h) takes
// the trilinear sample of the input at source(p).point, from the 8 input voxel centres around it
// (those outside the grid are empty), and that sample's vector is mapped by source(p).vector_map.
// The two rules differ in what the vectors mean:
//   kUnitOccupancy   the input's occupied voxels (Volume::Occupied) hold unit growth directions:
//                    the output is occupied where the interpolated occupancy of the corners is
//                    ≥ ½; its vector is the mapped, renormalised weighted sum of the occupied
//                    corners' vectors (the heaviest corner's when they cancel to < 0.1 of the
//                    occupancy); others are 0. Unit vectors in, unit vectors out.
//   kSignedLength    the vectors are signed growth directions whose length carries the
//                    occupancy (a network's prediction): the corners are sign-aligned to the
//                    longest one and interpolated; the output vector has the mapped direction and
//                    the interpolated length.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "hairgan/core/types.h"

namespace hairgan {

enum class ResampleRule { kUnitOccupancy, kSignedLength };

struct ResampleSource {
  Eigen::Vector3d point;       // model space: where the output voxel centre samples the input
  Eigen::Matrix3d vector_map;  // maps the sampled vector into the output
};

// `volume`: [3, D, H, W]. `source` is called once per output voxel, from several threads.
// Throws InvalidArgument when the volume does not have 3 channels.
Volume ResampleVolume(const Volume& volume, ResampleRule rule,
                      const std::function<ResampleSource(const Eigen::Vector3d&)>& source);

}  // namespace hairgan
