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
// cranium is narrowed (BustOptions::cranium_width_scale) until they do, within [min_scale, 1]. The
// face, the landmarks used for alignment and the ears keep their place (bust.h).
//
//   aligned outline (S × S) ─┐
//   posed bust, its depth ───┴─► per row: margin = outline edge − bust edge (m), each side
//        ─► scale = median over rows of 1 − max(0, hair − mean margin) / half-width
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
  int rows = 9;             // rows measured between them, ≥ 1
  double min_scale = 0.85;  // the narrowest cranium, in (0.8, 1]
  void Check() const;       // throws InvalidArgument naming the field
};

struct CraniumFit {
  double scale = 1;       // BustOptions::cranium_width_scale for the photo (1 = unchanged)
  int rows_measured = 0;  // rows with at least one side seen; 0: scale 1, nothing measured
  // Medians over the measured rows of outline − bust edge (m, < 0: the bust sticks out), on the
  // subject's right (image left) and left side; NaN for a side never seen.
  double margin_right_m = std::numeric_limits<double>::quiet_NaN();
  double margin_left_m = std::numeric_limits<double>::quiet_NaN();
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

// One line for the user, e.g. "bust cranium: 0.881 of the USC head's width (the head in the photo
// leaves 5.7 mm / -11.3 mm beside the bust's temples, right / left)".
std::string DescribeCraniumFit(const CraniumFit& fit);

}  // namespace hairgan
