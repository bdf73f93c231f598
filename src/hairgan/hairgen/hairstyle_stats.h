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
// both long curly and extra-long curly, the mean of the two rows.
StrandStatistics UscClassStatistics(Family family);

}  // namespace hairgan
