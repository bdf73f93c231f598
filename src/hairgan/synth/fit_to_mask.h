// Fitting the hair's outline to the photo's hair mask: synthesised hair must reach where the mask
// reaches (issue: a predicted volume flatter than the photo's hair leaves the mask's outer band
// bare in the front view). The trim (trim_to_mask.h) then keeps it from reaching farther.
//
// In the front view (the camera of DESIGN.md §2 is orthographic along −z, so model x, y are the
// picture's axes), around the posed bust's head centre c, per direction θ (angle_bins bins):
//   r_mask(θ) = farthest mask pixel from c (the mask: X's channels 0, 1 not both 0),
//   r_hair(θ) = farthest strand point seen (not hidden by the bust: X's channel 3),
//   r_head(θ) = where a ray from c first leaves the bust's silhouette (X's channel 3 > 0),
//   scale(θ)  = (r_mask − r_head) / (r_hair − r_head), clamped to [min_scale, max_scale], 1 where
//               the hair does not pass the head's outline, then smoothed over θ (Gaussian,
//               smoothing_degrees);
// and every strand point beyond the head's outline moves radially in x, y to
// r' = r_head + (r − r_head)·scale(θ), by at most max_shift, blended in over the first
// root_ramp of arc length (the root stays on the scalp). Points are then pushed bust_margin
// outside the bust. z is unchanged (except by that push). Frame: model space, metres.
#pragma once

#include <cstdint>

#include "hairgan/bust/bust.h"
#include "hairgan/core/types.h"

namespace hairgan {

struct FitOptions {
  bool enabled = true;             // used only when maps with a bust depth channel are given
  int angle_bins = 180;            // directions around the head centre, [8, 1440]
  double smoothing_degrees = 8.0;  // σ of the smoothing of scale(θ), degrees, [0, 90]
  double min_scale = 1.0;          // ≤ 1: 1 only grows (the trim cuts what passes the mask)
  double max_scale = 1.6;          // ≥ 1
  double max_shift = 0.04;         // m, > 0: largest move of a point
  double root_ramp = 0.02;         // m, ≥ 0: arc length over which the move is blended in
  double bust_margin = 0.001;      // m, ≥ 0
  void Check() const;              // throws InvalidArgument naming the field
};

struct FitStats {
  int64_t points_moved = 0;
  double mean_scale = 1;     // mean of scale(θ) over the directions where the hair passes the head
  double largest_shift = 0;  // m
};

// Fits `hair` in place to `maps` ([4, S, S] X, square). `bust` is the posed bust of X's channel 3.
// Throws InvalidArgument for maps with fewer than 4 channels.
FitStats FitStrandsToMask(const FitOptions& options, const Maps& maps, const Bust& bust,
                          HairModel* hair);

}  // namespace hairgan
