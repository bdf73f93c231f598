// The front view of the maps X (DESIGN.md §2 camera, §3 channels) as the mask stages read it
// (fit_to_mask.h, fill_mask.h, trim_to_mask.h): which pixels the mask marks as hair, and whether
// the bust hides a point there.
#pragma once

#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/types.h"

namespace hairgan::synth_internal {

// Throws InvalidArgument, naming the stage, unless `maps` is [≥ 4, S, S].
inline void CheckFrontViewMaps(const Maps& maps, const std::string& stage) {
  CheckArgument(maps.channels >= 4 && maps.width == maps.height && maps.width > 0,
                stage + ": maps must be [4, S, S] (direction, confidence, bust depth)");
}

// True when pixel (u, v) of `maps` is hair: channels 0 and 1 not both 0 (orient/direction.h).
inline bool MaskAt(const Maps& maps, int u, int v) {
  return maps.at(0, v, u) > 0 || maps.at(1, v, u) > 0;
}

// True when the bust (channel 3, the depth map: (z − z_min) / D_box, 0 = no bust) is more than
// `epsilon` metres in front of depth z at pixel (u, v).
inline bool HiddenByBust(const Maps& maps, int u, int v, double z, double epsilon) {
  const double depth = maps.at(3, v, u);
  return depth > 0 && ModelBox::Origin().z() + depth * ModelBox::Size().z() > z + epsilon;
}

}  // namespace hairgan::synth_internal
