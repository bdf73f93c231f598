// A quick look at a hairstyle without the render layer: strands drawn as depth-shaded lines over
// the bust, in four orthographic views side by side: front (viewer at +z), side (viewer at +x),
// back (viewer at −z), top (viewer above, face at the bottom, twice the scale, shows the part).
//
// Output: Image of (4·size) × size pixels, 3 channels RGB in [0, 1], row 0 at the top. The first
// three panels cover y ∈ [1.22, 1.98] m vertically and as much horizontally, centred on x (z) = 0.
#pragma once

#include "hairgan/bust/bust.h"
#include "hairgan/core/types.h"

namespace hairgan {

Image SplatPreview(const HairModel& model, const Bust& bust, int size = 320);

}  // namespace hairgan
