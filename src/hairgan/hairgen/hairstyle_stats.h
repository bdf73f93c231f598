// Strand statistics of a hair model in the form of DESIGN.md §11's USC-HairSalon table, and the
// table's values for the class each family stands for.
#pragma once

#include "hairgan/core/types.h"
#include "hairgan/hairgen/hairstyle_params.h"

namespace hairgan {

struct StrandStatistics {
  double length_cm[3] = {0, 0,
                         0};    // strand polyline length, cm: p10, p50, p90 (strands ≥ 2 points)
  double tip_y[3] = {0, 0, 0};  // tip height, model-space y in m: p10, p50, p90
  double abs_x_p90_cm = 0;      // 90th percentile of |x| over all points, cm
};

// Over all strands of `model` (percentiles by the nearest-rank method).
StrandStatistics ComputeStrandStatistics(const HairModel& model);

// The §11 row of the USC class a family maps onto (see Family). For kLongWavy, which stands for
// both long curly and extra-long curly, the mean of the two rows. Throws InvalidArgument for a
// family with no USC class (IsUscFamily false).
StrandStatistics UscClassStatistics(Family family);

// What the tests hold a family to: the USC row for the USC families; for the others (no USC class)
// the figures the style implies on this bust (docs/hairgen.md gives them and why), e.g. a buzz cut
// 0.5–2 cm long with its tips on the scalp, a bun's tips up on the head.
StrandStatistics FamilyTargetStatistics(Family family);

}  // namespace hairgan
