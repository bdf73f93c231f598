// The front view of the maps X (DESIGN.md §2 camera, §3 channels) as the mask stages read it
// (fit_to_mask.h, fill_mask.h, trim_to_mask.h): which pixels the mask marks as hair, and whether
// the bust hides a point there.
#pragma once

#include <Eigen/Core>
#include <algorithm>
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

// The photo's growth direction (channels 0, 1 decoded to [−1, 1]²) at pixel (u, v).
inline Eigen::Vector2d MapDirectionAt(const Maps& maps, int u, int v) {
  return {2.0 * maps.at(0, v, u) - 1, 2.0 * maps.at(1, v, u) - 1};
}

// The confidence-weighted, sign-aligned mean direction of the hair pixels in [u0, u1) × [v0, v1)
// (clipped to the picture): a pixel counts when the mask marks it, its decoded direction is at
// least ½ long and its confidence (channel 2) at least `min_confidence`; it weighs
// max(min_weight, confidence), and the signs are aligned to the first pixel that counts (rows
// top to bottom, left to right). `mean_confidence`, when given, is set to the counted pixels' mean
// confidence. False when no pixel counts or their sum vanishes.
inline bool MeanMapDirection(const Maps& maps, int u0, int v0, int u1, int v1,
                             double min_confidence, double min_weight, Eigen::Vector2d* direction,
                             double* mean_confidence = nullptr) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), ref = Eigen::Vector2d::Zero();
  double confidence_sum = 0;
  int n = 0;
  for (int v = std::max(0, v0); v < std::min(maps.height, v1); ++v)
    for (int u = std::max(0, u0); u < std::min(maps.width, u1); ++u) {
      const double c = maps.at(2, v, u);
      Eigen::Vector2d d = MapDirectionAt(maps, u, v);
      if (!MaskAt(maps, u, v) || c < min_confidence || d.norm() < 0.5) continue;
      d.normalize();
      if (ref.squaredNorm() == 0) ref = d;
      const double weight = std::max(min_weight, c);
      sum += (d.dot(ref) < 0 ? -weight : weight) * d;
      confidence_sum += c;
      ++n;
    }
  if (n == 0 || sum.norm() < 1e-9) return false;
  *direction = sum.normalized();
  if (mean_confidence) *mean_confidence = confidence_sum / n;
  return true;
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
