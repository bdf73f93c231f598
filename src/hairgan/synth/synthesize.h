// Orientation volume → strand hair model: the whole post-processing of the paper (§6.2).
//
//   volume Y [3, D, H, W] ──► RoughShape (rough_shape.h) ──► GrowthField (orientation_field.h)
//        ──► optional warp of the front-surface field by the image orientation map
//        (ImageWarpOptions) ──► GrowStrands (growth.h) ──► with maps: DeformStrandsToImage
//        (deform.h), FitStrandsToMask (fit_to_mask.h), FillBareMask (fill_mask.h),
//        TrimStrandsToMask (trim_to_mask.h)
//        ──► HairModel (root first, model space, metres)
//
// Every tunable lives in SynthesisOptions (lengths in metres).
#pragma once

#include <string>

#include "hairgan/bust/bust.h"
#include "hairgan/core/types.h"
#include "hairgan/synth/crown_cover.h"
#include "hairgan/synth/deform.h"
#include "hairgan/synth/fill_mask.h"
#include "hairgan/synth/fit_to_mask.h"
#include "hairgan/synth/growth.h"
#include "hairgan/synth/orientation_field.h"
#include "hairgan/synth/rough_shape.h"
#include "hairgan/synth/trim_to_mask.h"

namespace hairgan {

// Blending the image orientation map into the field on the front surface (paper §6.2, optional).
struct ImageWarpOptions {
  bool enabled = true;  // used only when maps are given
  // Field voxels whose rough-shape depth below the front surface (along −z) is at most this (m,
  // ≥ 0) take the image direction.
  double depth = 0.02;
  // Blend weight at full confidence, [0, 1]: v ← normalise((1 − a·c)·v + a·c·v_image), c = map
  // confidence (ch2).
  double strength = 0.7;
  double min_confidence = 0.1;  // map pixels below this confidence are ignored, [0, 1]
  void Check() const;
};

struct SynthesisOptions {
  CrownCoverOptions crown;  // the scalp surrounded by hair gets hair (crown_cover.h)
  RoughShapeOptions rough_shape;
  FieldOptions field;
  ImageWarpOptions image_warp;
  GrowthOptions growth;
  DeformOptions deform;  // with maps: strands bent to follow the image orientation (deform.h)
  FitOptions fit;        // with maps: the outline grown out to the hair mask's (fit_to_mask.h)
  FillOptions fill;      // with maps: strands added where the mask is bare (fill_mask.h)
  TrimOptions trim;      // with maps: strands cut where seen outside the hair mask (trim_to_mask.h)
  void Check() const;
};

struct SynthesisResult {
  HairModel hair;
  RoughShape shape;
  GrowthStats stats;
  CrownCoverStats crown_stats;
  DeformStats deform_stats;  // zero without maps
  FitStats fit_stats;        // zero without maps
  FillStats fill_stats;      // zero without maps
  TrimStats trim_stats;      // zero without maps
  // Wall-clock timings.
  double seconds_shape = 0, seconds_field = 0, seconds_growth = 0;
};

// Throws InvalidArgument, naming `name` (the file), when the volume is not [3, D, H, W] on a
// valid voxel grid (H = W, D = 3/4·H), has a non-finite value, or has no occupied voxel.
void CheckOrientationVolume(const Volume& volume, const std::string& name);

// The full synthesis. `maps` (optional, [≥ 2, S, S] as DESIGN.md §3 X: ch0/ch1 = 2D direction,
// ch2 = confidence) enables the image warp of the front-surface field.
SynthesisResult SynthesizeHair(const SynthesisOptions& options, const Volume& volume,
                               const Bust& bust, const Maps* maps = nullptr,
                               const std::string& volume_name = "volume");

}  // namespace hairgan
