// From undirected orientations to the network input X (DESIGN.md §3 "Maps X", §7).
//
//   OrientationField ──ResolveAmbiguity(reference)──► DirectionField (signed unit vectors)
//                    ──DiffuseDirections(mask)──────► every mask pixel has a direction
//                    ──EncodeMaps(mask, depth)──────► Maps X [4, H, W]
//
// Frames: every 2D vector here is in model-space image axes, x right and **y up** (image rows go
// down, so a strand growing towards the bottom of the picture has dy < 0). Index order of all
// per-pixel arrays: [v·width + u], row v = 0 at the top. Masks: one byte per pixel, non-zero =
// hair.
#pragma once

#include <cstdint>
#include <vector>

#include "hairgan/core/types.h"
#include "hairgan/orient/orientation.h"

namespace hairgan {

// Directed 2D growth directions (root → tip) per pixel.
struct DirectionField {
  int width = 0, height = 0;
  // Unit vector (dx[i], dy[i]) in x right, y up; (0, 0) where undefined (outside the mask).
  std::vector<float> dx, dy;
  // Orientation confidence in [0, 1], carried through unchanged (0 outside the mask).
  std::vector<float> confidence;

  DirectionField() = default;
  DirectionField(int w, int h);
};

// A reference field with the same vector (x, y up) at every pixel, e.g. (0, −1): "hair grows down".
DirectionField ConstantDirectionField(int width, int height, float dx, float dy);

// Flips each orientation θ of `field` to the sign of its direction (cos θ, sin θ) that agrees with
// the reference vector at that pixel (dot product > 0; a dot of exactly 0 keeps +). Where the
// reference vector is (0, 0) the vector of `fallback` is used, and where that is (0, 0) too the
// direction (cos θ, sin θ) is kept. The reference need not be unit length. Sizes must agree
// (InvalidArgument otherwise). Confidence is copied.
DirectionField ResolveAmbiguity(const OrientationField& field, const DirectionField& reference,
                                float fallback_dx = 0.0f, float fallback_dy = -1.0f);

struct DiffuseOptions {
  // Mask pixels with confidence below this are treated as unknown and get their direction from
  // their neighbours; [0, 1].
  double min_confidence = 0.2;
  // Jacobi relaxation sweeps per pyramid level (≥ 0); smooths the filled values.
  int sweeps_per_level = 20;

  void Check() const;
};

// Fills every unknown mask pixel (mask non-zero, confidence < min_confidence) with a direction
// interpolated from the known pixels (mask non-zero, confidence ≥ min_confidence), which keep
// their direction exactly. Method: a push-pull pyramid (confidence-weighted 2×2 averages of the
// signed vectors down to 1×1, so every hole receives a value), then, level by level from coarse to
// fine, bilinear up-sampling into the unknown pixels followed by Jacobi sweeps of the 4-neighbour
// average (harmonic interpolation with the known pixels fixed). Vectors are renormalised to unit
// length at the end. Signed vectors are averaged, so run ResolveAmbiguity first. Outside the mask
// directions are (0, 0). When no pixel is known, directions stay as given. Confidence is unchanged.
DirectionField DiffuseDirections(const DiffuseOptions& options, const DirectionField& field,
                                 const std::vector<uint8_t>& mask);

// Encodes X (DESIGN.md §3), Maps [4, H, W]: ch0 = (dx + 1)/2, ch1 = (dy + 1)/2, ch2 = confidence,
// all 0 outside the mask; ch3 = `depth` (H·W values in [0, 1], bust depth, 0 outside the bust;
// empty = all 0). Directions of (0, 0) inside the mask encode as (0.5, 0.5).
Maps EncodeMaps(const DirectionField& field, const std::vector<uint8_t>& mask,
                const std::vector<float>& depth = {});

// Inverse of EncodeMaps on channels 0–2: dx = 2·ch0 − 1, dy = 2·ch1 − 1 (renormalised), confidence
// = ch2. A pixel belongs to the hair when ch0 or ch1 is > 0 (a unit vector never encodes to (0,
// 0)); elsewhere the direction is (0, 0). `mask`, when given, receives that hair mask.
DirectionField DecodeMaps(const Maps& maps, std::vector<uint8_t>* mask = nullptr);

// Colour views, RGB in [0, 1]: hue = direction, value = confidence (1 when `use_confidence` is
// false), saturation 1; black outside the mask (empty mask = everywhere).
// Directed: hue = atan2(dy, dx) over 360° (0° = right → red, 90° = up → yellow-green,
// 180° = left → cyan, 270° = down → blue-violet).
Image DirectionColorView(const DirectionField& field, const std::vector<uint8_t>& mask,
                         bool use_confidence = true);
// Undirected: hue = 2θ over 360° (θ and θ + π look the same).
Image OrientationColorView(const OrientationField& field, const std::vector<uint8_t>& mask,
                           bool use_confidence = true);

}  // namespace hairgan
