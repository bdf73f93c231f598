// The growth-direction prior that removes the 180° ambiguity of photo orientations (DESIGN.md §7:
// "photos: agree with a growth-direction prior that points away from the scalp").
//
// At model-image pixel p (model-space x, y; y up) the reference vector is
//     ref(p) = normalise((1 − b)·normalise(p − crown) + b·(0, −1)),
// crown = the projection of a point on the head's up axis (posed bust), `crown_height` of the way
// from the head centre to the head top: hair grows away from the crown — sideways along the top
// outline, downwards over the forehead and temples — and hangs down lower on the head. b ∈ [0, 1]
// blends towards straight down (image down, i.e. gravity for an upright camera) with the height
// of p above the head centre along the head's projected up axis: b = 0 above `blend_top_m`,
// 1 below `blend_bottom_m`, smooth in between (for long hair below the ears and on the
// shoulders). Used through ResolveAmbiguity (orient/direction.h): each undirected orientation
// takes the sign whose direction has a positive dot product with ref.
#pragma once

#include "hairgan/orient/direction.h"

namespace hairgan {

class Bust;

struct GrowthPriorOptions {
  // Crown point between the head centre (0) and the head top (1) along the head's up axis.
  double crown_height = 0.8;
  // Blend band, metres above (+) / below (−) the head centre along the head's up axis;
  // blend_top_m > blend_bottom_m.
  double blend_top_m = 0.0;
  double blend_bottom_m = -0.08;

  void Check() const;  // throws InvalidArgument naming the field
};

// The reference field of the header comment for the S × S model-space image (size = S) of the
// posed bust (the bust AFTER the head rotation). Unit vectors everywhere; confidence 1.
DirectionField GrowthPrior(const GrowthPriorOptions& options, const Bust& posed_bust, int size);

}  // namespace hairgan
