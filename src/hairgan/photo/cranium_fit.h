// Fitting the bust's cranium to the width of the person's head in the photo.
//
// The procedural bust's cranium is the USC head's (203 mm wide without ears). Many people's heads,
// hair included, are no wider than that at the temples once their faces are aligned onto the bust
// (men with short hair above all): hair grown on the bust's sides there projects beside the head
// in the photo, the trim (synth/trim_to_mask.h) cuts it, and the sides above the ears are bald.
// So, on rows of the aligned image at the temples (heights `bottom_y`..`top_y` of the unposed
// bust, above the ears), the outline of the head in the photo (the person matte, or the hair mask
// where there is no matte) is compared with the posed bust's silhouette along the head's
// horizontal: where the two sides leave less than `hair_m` of hair beside the bust on average, the
// cranium is narrowed (BustOptions::cranium_width_scale) until they do, within [min_scale, 1];
// where one side leaves less than `hair_m` and the other more, the cranium moves towards the other
// (BustOptions::cranium_shift_x) by up to half their difference, until the first has `hair_m`,
// within ±max_shift_m (a head off the bust's centre line), when the hair mask covers at least
// min_hair_for_shift of the bust along the rows (over a bald head or a cap the outline is not the
// hair's, and the moved cranium would show). The face, the landmarks used for alignment and the
// ears keep their place (bust/cranium_map.h); the predicted volume moves with the cranium
// (synth/warp_volume.h).
//
//   aligned outline (S × S) ─┐
//   posed bust, its depth ───┴─► per row: margin = outline edge − bust edge (m), each side
//        ─► scale = median over rows of 1 − max(0, hair − mean margin) / half-width
//        ─► shift = median over rows of sign(mL − mR)·min(|mL − mR| / 2, max(0, hair − min))
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/types.h"

namespace hairgan {

struct CraniumFitOptions {
  bool enabled = true;  // false: the bust as given
  // The hair (m, in [0, 0.03]) the fitted cranium leaves beside its temples inside the outline:
  // a short cut's thickness over the sides.
  double hair_m = 0.008;
  // Heights of the unposed bust (m) whose rows are measured: where the narrowing is complete
  // (≥ BustOptions::cranium_narrow_top_y) and below the head's top, where the cranium is wide.
  double bottom_y = 1.805, top_y = 1.845;
  int rows = 9;                // rows measured between them, ≥ 1
  double min_scale = 0.85;     // the narrowest cranium, in (0.8, 1]
  double max_shift_m = 0.025;  // the largest sideways move of the cranium, m, [0, 0.03]
  // The cranium moves only when the hair mask covers at least this share of the bust inside the
  // measured rows, [0, 1] (a bald head or a cap: the outline is not the hair's).
  double min_hair_for_shift = 0.4;
  void Check() const;  // throws InvalidArgument naming the field
};

struct CraniumFit {
  double scale = 1;         // BustOptions::cranium_width_scale for the photo (1 = unchanged)
  double shift_m = 0;       // BustOptions::cranium_shift_x (m, +x = the subject's left; 0 = none)
  int rows_measured = 0;    // rows with at least one side seen; 0: scale 1, nothing measured
  double hair_on_bust = 0;  // share of the bust inside the measured rows on the hair mask
  // Medians over the measured rows of outline − bust edge (m, < 0: the bust sticks out), on the
  // subject's right (image left) and left side; NaN for a side never seen.
  double margin_right_m = std::numeric_limits<double>::quiet_NaN();
  double margin_left_m = std::numeric_limits<double>::quiet_NaN();
  bool Fitted() const;  // the fitted bust is not the given one (bust/cranium_map.h)
};

// `posed_bust` is the aligned (procedural) bust and `bust_depth` its S × S depth map
// (BustDepthMap); `outline` S × S in [0, 1] (the warped person matte; > ½ = the person) or, when
// empty, `mask` (S·S, 1 = hair); `coverage` S·S, 1 inside the photo, or empty. A side is not
// measured when its first `hair_m` beyond the bust leaves the photo, or its walk leaves the image
// within 4 cm of the bust. The outline's edge is its last pixel before a gap of more than 2 px
// beyond the bust's edge. No measured row: scale 1.
CraniumFit FitCranium(const CraniumFitOptions& options, const Bust& posed_bust,
                      const std::vector<float>& bust_depth, const Image& outline,
                      const std::vector<uint8_t>& mask, const std::vector<uint8_t>& coverage);

// One line for the user, e.g. "bust cranium: 0.881 of the USC head's width, moved 9.0 mm to the
// right (the head in the photo leaves 5.7 mm / -11.3 mm beside the bust's temples, right /
// left)".
std::string DescribeCraniumFit(const CraniumFit& fit);

// The procedural bust's options with the fit's cranium.
BustOptions FittedBustOptions(const CraniumFit& fit);

}  // namespace hairgan
