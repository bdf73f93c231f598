// Reading portrait photos (DESIGN.md §1, photo side).
#pragma once

#include <string>

#include "hairgan/core/types.h"

namespace hairgan {

// Reads a JPEG, PNG (or any other format OpenCV's imread decodes) as an RGB Image: 3 channels,
// colour order R, G, B (OpenCV's BGR is converted), float samples in [0, 1] (8-bit / 255; 16-bit
// files are reduced to 8 bits by OpenCV), row 0 at the top. Grey files are replicated into the
// three channels; alpha is dropped. The EXIF orientation tag (JPEG APP1) is applied, so the
// returned picture is upright as a viewer shows it (OpenCV's IMREAD_COLOR behaviour, verified by
// the test with a hand-written APP1 segment).
//
// Throws IoError when the file does not exist, is a folder or cannot be read; FormatError naming
// the file when it cannot be decoded, when the header of a PNG or JPEG gives more than
// kMaxImagePixels (io/picture_size.h; checked before decoding), or when a JPEG is truncated: OpenCV
// (libjpeg) decodes a truncated JPEG with only a warning and grey rows at the bottom, so the file
// must contain an end-of-image marker (FF D9) after its last start-of-scan marker (FF DA).
Image ReadPhoto(const std::string& path);

}  // namespace hairgan
