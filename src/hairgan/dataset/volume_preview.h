// Pictures of orientation volumes: one slice, direction colour-coded.
//
// Colour: RGB = (v + 1) / 2 of the model-space direction v = (x, y, z) in occupied voxels (so +x is
// red, +y (up) green, +z (towards the camera) blue; a strand hanging straight down is (0.5, 0,
// 0.5), purple), black (0, 0, 0) in empty voxels. Each voxel becomes `scale` × `scale` pixels.
#pragma once

#include "hairgan/core/types.h"

namespace hairgan {

enum class SliceAxis {
  kDepth,   // slice d of [D]: the camera's view, image W × H, u = w (x right), v = h (y up at top)
  kColumn,  // slice w of [W]: seen from +x, image D × H, u = d (−z to the right), v = h
  kRow,     // slice h of [H]: seen from above, image W × D, u = w (x right), v = D − 1 − d
            // (the back of the head, −z, at the top; the face at the bottom)
};

// RGB image (3 channels) of one slice of a [3, D, H, W] volume. Throws InvalidArgument for an
// index outside the axis, scale < 1 or a volume without 3 channels.
Image OrientationSliceImage(const Volume& volume, SliceAxis axis, int index, int scale = 1);

}  // namespace hairgan
