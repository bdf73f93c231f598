// The files of `hairgan photo`: the photo → X stage written for inspection and editing.
//
//   aligned.png   the photo warped into the S × S model-space image (RGB)
//   mask.png      the hair mask, white = hair, marked as aligned (user_mask.h WriteAlignedMaskPng):
//                 edit it and give it back with --mask
//   overlay.png   PhotoOverlay: directions over the hair, detected landmarks green, bust red
//   person.png    the person matte, white = person (when it was computed)
//   seeds.png     the automatic mask's GrabCut seeds: black = background, white = hair, dark /
//                 light grey = probable background / hair (when the mask is automatic)
//   x.npy         X, uint8 [4, S, S] (io/maps_io.h)
#pragma once

#include <string>
#include <vector>

#include "hairgan/photo/photo_to_maps.h"

namespace hairgan {

// Writes the files of the header comment into `folder` (created); returns their names in that
// order (person.png and seeds.png only when there is something to write). Throws IoError when a
// file cannot be written.
std::vector<std::string> WritePhotoFiles(const std::string& folder, const PhotoResult& result);

}  // namespace hairgan
