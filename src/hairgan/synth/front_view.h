// The front view of the maps X (DESIGN.md §2 camera, §3 channels) as the mask stages read it
// (fit_to_mask.h, fill_mask.h, trim_to_mask.h): which pixels the mask marks as hair, and whether
// the bust hides a point there.
#pragma once

#include <Eigen/Core>
#include <cmath>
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

// The pixel (u, v) of the S × S front view (`camera`, ImageCamera(S)) that holds the projection
// of model-space point p; false when it falls outside the picture (u, v then still set).
inline bool PixelOf(const ImageCamera& camera, int s, const Eigen::Vector3d& p, int* u, int* v) {
  const Eigen::Vector2d q = camera.PointToPixel(p);
  *u = static_cast<int>(std::floor(q.x()));
  *v = static_cast<int>(std::floor(q.y()));
  return *u >= 0 && *v >= 0 && *u < s && *v < s;
}

// True when pixel (u, v) of `maps` is hair: channels 0 and 1 not both 0 (orient/direction.h).
inline bool MaskAt(const Maps& maps, int u, int v) {
  return maps.at(0, v, u) > 0 || maps.at(1, v, u) > 0;
}

// The model-space z of the bust's front surface at pixel (u, v): channel 3 is the depth map
// (z − z_min) / D_box, 0 where there is no bust (false then).
inline bool BustFrontZ(const Maps& maps, int u, int v, double* z) {
  const double depth = maps.at(3, v, u);
  if (depth <= 0) return false;
  *z = ModelBox::Origin().z() + depth * ModelBox::Size().z();
  return true;
}

// True when the bust is more than `epsilon` metres in front of depth z at pixel (u, v).
inline bool HiddenByBust(const Maps& maps, int u, int v, double z, double epsilon) {
  double front = 0;
  return BustFrontZ(maps, u, v, &front) && front > z + epsilon;
}

}  // namespace hairgan::synth_internal
