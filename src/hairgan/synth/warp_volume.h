// The predicted volume moved with the bust's cranium (bust/cranium_map.h).
//
// The network predicts the hair of the training bust; a photo's reconstruction grows it on the bust
// whose cranium was fitted to the photo (photo/cranium_fit.h: narrower, moved sideways). So the
// hair above the ears moves and narrows with the cranium and stays on its scalp: output voxel
// centre p (posed model space) samples the input at P·F⁻¹(P⁻¹·p) (F the cranium map of `fitted`,
// P = `pose`, the posed bust's pose) under core/resample_volume.h's kSignedLength rule (the
// vectors are signed growth directions whose length carries the occupancy): its vector is mapped
// by the Jacobian P·J_F·P⁻¹ and keeps the sampled length.
// Frame: model space, metres; the volume is on the voxel grid of its size (core/model_space.h).
#pragma once

#include <Eigen/Geometry>

#include "hairgan/bust/bust.h"
#include "hairgan/core/types.h"

namespace hairgan {

// `volume`: [3, D, H, W] (CheckOrientationVolume). The identity map (default `fitted`) returns it
// unchanged.
Volume WarpVolumeToCranium(const Volume& volume, const Eigen::Isometry3d& pose,
                           const BustOptions& fitted);

}  // namespace hairgan
