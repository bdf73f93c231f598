// The orientation maps of one picture file with its hair mask: the chain of `hairgan orient`
// (DESIGN.md §7) as one call.
//
//   picture (any format OpenCV reads; BGR → RGB floats in [0, 1]) + mask (grey > 127 = hair)
//     ──EstimateOrientation──► undirected θ + confidence (OrientationField)
//     ──ResolveAmbiguity (reference picture, else "hair grows down" (0, −1))──► directed
//     ──DiffuseDirections──► directions filled into low-confidence hair pixels
//     ──EncodeMaps (+ depth picture as ch3)──► X, Maps [4, H, W] (DESIGN.md §3)
//
// Everything is in the picture's pixels: index [v·W + u], row 0 at the top, directions in x right,
// y up. The picture need not be square.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hairgan/core/progress.h"
#include "hairgan/core/types.h"
#include "hairgan/orient/direction.h"
#include "hairgan/orient/orientation.h"

namespace hairgan {

struct OrientPictureOptions {
  OrientOptions orient;    // the Gabor estimator (orientation.h)
  DiffuseOptions diffuse;  // filling low-confidence hair pixels (direction.h)
  void Check() const;      // throws InvalidArgument naming the field
};

// The input files; `image` and `mask` are required, all of one size.
struct OrientPictureFiles {
  std::string image;  // the picture (RGB; colour order converted from OpenCV's BGR)
  std::string mask;   // hair mask picture: grey > 127 = hair
  // Optional growth directions, encoded like Ori.png: R = (dx + 1)/2, G = (dy + 1)/2 with y up;
  // R = G = 0: none there (the fallback (0, −1), hair grows down, applies). "" = none anywhere.
  std::string reference;
  // Optional bust depth picture, grey 0..255 → X channel 3 (÷ 255). "" = channel 3 is 0.
  std::string depth;
};

struct OrientedPicture {
  int width = 0, height = 0;
  std::vector<uint8_t> mask;   // [v·W + u], 1 = hair
  OrientationField field;      // undirected θ and confidence (EstimateOrientation)
  DirectionField directions;   // directed and diffused, what X encodes
  Maps x;                      // [4, H, W], ch3 = the depth picture or 0
  bool has_depth = false;      // a depth picture was given
  int64_t hair_pixels = 0;     // pixels of the mask
  double mean_confidence = 0;  // mean of field.confidence over the mask (0 without hair)
};

// Reads the files and runs the chain of the header comment. `progress` (may be null) advances 3
// times: after the estimation, the ambiguity and the diffusion. Throws IoError (a missing file,
// a folder), FormatError naming a file OpenCV cannot decode or one larger than
// io/picture_size.h allows, InvalidArgument naming a picture whose size differs from the image's
// or an option out of range.
OrientedPicture OrientPicture(const OrientPictureOptions& options, const OrientPictureFiles& files,
                              Progress* progress = nullptr);

// Writes into `folder` (created): Ori.png and Conf.png (and Depth.png when `has_depth`; the lab
// layout, lab_maps.h WriteLabMaps), orientation_view.png (directed: hue = direction, value =
// confidence), orientation_raw_view.png (undirected: hue = 2θ) and x.npy (io/maps_io.h, uint8
// [4, H, W]). Returns the file names written, in that order.
std::vector<std::string> WriteOrientedPicture(const std::string& folder,
                                              const OrientedPicture& result);

}  // namespace hairgan
