// Filling the photo's hair mask where the synthesised hair leaves it bare: a fringe over the
// forehead, a lock beside the face that the predicted volume does not hold. The fit
// (fit_to_mask.h) only moves the outline outwards and cannot add hair over the face.
//
// In the front view (DESIGN.md §2: orthographic along −z, model x, y are the picture's axes):
//   1. bare = mask pixels (X's channels 0, 1 not both 0) that no strand point seen in front of the
//      bust (X's channel 3) covers, within cover_radius_px; components smaller than min_area_px go.
//   2. Seeds: the bare pixels in raster order, each unless a strand added before covers it.
//   3. From a seed, a streamline of the image orientation (X's channels 0–1, averaged over a box of
//      smoothing_px as doubled angles weighted by the confidence, channel 2) is traced in steps of
//      `step` both ways, the way towards the root first (the direction pointing up and towards the
//      head's middle at the seed, then sign-aligned with the previous step), inside the mask:
//      rootwards until its front point on the bust is on the scalp (Bust::OnScalp, under the
//      volume's hair or bare), at most max_root_length; tipwards until it leaves the bare mask, at
//      most max_length. A streamline that finds no root is dropped. Where the bust is not behind
//      it, a strand keeps the depth of its last point over the bust (a lock hanging beside the
//      face), so a path ends where it rises off the bust more than 3 mm above its root and more
//      than 12 mm (the hair over the top of the head) over the top of the bust's outline in its
//      pixel column, and a seed there is dropped: traced on, such hair would stand up over the
//      head in one plane (ab.jpg of the development set: a comb of strands 2–5 cm high).
//   4. strands_per_seed strands side by side across one pixel: root on the scalp at the bust's
//      front surface, then the streamline lifted to (1 + copy / (2·strands_per_seed))·layer (copy
//      0, 1, …) in front of the bust's front surface (blended in over the first `layer_ramp` of arc
//      length), points pushed outside the bust.
// Frame: model space, metres.
#pragma once

#include <cstdint>

#include "hairgan/bust/bust.h"
#include "hairgan/core/types.h"

namespace hairgan {

struct FillOptions {
  bool enabled = true;           // used only when maps with a bust depth channel are given
  double cover_radius_px = 1.0;  // pixels at S a strand point covers, [0, 8]
  int min_area_px = 40;          // bare components smaller than this (pixels at S) stay bare, ≥ 0
  double step = 0.001;           // m, > 0: streamline step
  double max_length = 0.25;      // m, > 0: longest part from the seed to the tip
  double max_root_length = 0.08;  // m, > 0: longest part from the seed back to the root
  double layer = 0.004;           // m, ≥ 0: height of the added strands over the bust's front
  double layer_ramp = 0.01;       // m, ≥ 0
  double strand_cover_px = 0.5;   // pixels at S an added strand covers for the seeding, (0, 8]
  int smoothing_px = 1;      // the orientation is averaged over (2·this + 1)² pixels, [0, 16]
  int strands_per_seed = 3;  // copies side by side across one pixel, [1, 16]
  int max_strands = 20000;   // ≥ 0
  void Check() const;        // throws InvalidArgument naming the field
};

struct FillStats {
  int64_t bare_pixels = 0;  // after dropping the small components
  int64_t strands_added = 0;
  int64_t seeds_without_root = 0;
};

// Adds strands to `hair` for the bare mask of `maps` ([4, S, S] X, square). `bust` is the posed
// bust of X's channel 3. Throws InvalidArgument for maps with fewer than 4 channels.
FillStats FillBareMask(const FillOptions& options, const Maps& maps, const Bust& bust,
                       HairModel* hair);

}  // namespace hairgan
