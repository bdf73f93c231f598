// Strand deformation towards the image orientation map (paper §6.2, after Hu et al. 2015).
//
// The visible strand points (within `visible_depth` behind the rough shape's front surface, seen
// along −z by the DESIGN.md §2 camera) are moved in x and y so that the projected strand follows
// the 2D orientation of the image map, while the strand stays smooth and close to where it grew.
// Per strand, with unknown new points X_1..X_{n−1} (the root X_0 is fixed) and grown points P_i,
// one linear least-squares problem per image axis (x and y separate):
//   data      w_d · c_i · ‖(X_{i+1} − X_i) − ℓ_i t_i‖² / ℓ̄²   visible segments, ℓ_i = projected
//   length,
//                                                       t_i = map direction (sign-aligned with the
//                                                       segment), c_i = map confidence
//   smooth    w_s · ‖ΔX_i − ΔP_i‖² / ℓ̄²                 Δ = second difference (keeps the shape's
//                                                       own curvature, e.g. curls)
//   stay      w_c · ‖X_i − P_i‖² / max_displacement²
// (ℓ̄ = mean segment length, so the weights do not depend on the sampling or the units)
// solved with a sparse Cholesky factorisation (Eigen). Displacements are then capped at
// `max_displacement` and every point is pushed `bust_margin` outside the bust. z is unchanged
// (except by that push).
#pragma once

#include "hairgan/bust/bust.h"
#include "hairgan/core/types.h"
#include "hairgan/synth/rough_shape.h"

namespace hairgan {

struct DeformOptions {
  bool enabled = true;             // used only when maps are given
  double data_weight = 1.0;        // w_d, ≥ 0
  double smooth_weight = 10.0;     // w_s, ≥ 0
  double stay_weight = 0.1;        // w_c, > 0 (keeps the problem well posed)
  double visible_depth = 0.02;     // m, ≥ 0: points this far behind the front surface still count
  double min_confidence = 0.1;     // map pixels below this confidence give no data term, [0, 1]
  double max_displacement = 0.01;  // m, > 0: largest move of a point
  double bust_margin = 0.001;      // m, ≥ 0
  void Check() const;
};

// What DeformStrandsToImage did.
struct DeformStats {
  int64_t strands_deformed = 0;  // strands with at least one data term
  double mean_angle_before = 0;  // degrees, mean 2D angle (visible segments vs. map), before
  double mean_angle_after = 0;   // ... after
};

// Deforms `hair` in place. `maps` is [≥ 3, S, S] (DESIGN.md §3 X: ch0/ch1 = (d+1)/2 of the unit 2D
// growth direction in model axes, x right and y up; ch2 = confidence). `bust` may be null.
DeformStats DeformStrandsToImage(const DeformOptions& options, const Maps& maps,
                                 const RoughShape& shape, const Bust* bust, HairModel* hair);

}  // namespace hairgan
