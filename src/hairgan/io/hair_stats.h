// Summary figures of a hair model, for `hairgan info` and reports.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "hairgan/core/types.h"

namespace hairgan {

struct HairModelStats {
  int64_t strands = 0;            // all strands, 1-point "no hair" roots included
  int64_t non_empty_strands = 0;  // strands with ≥ 2 points
  int64_t points = 0;             // all points
  // Points per strand over ALL strands (0 when there are none); the median of an even count is the
  // mean of the two middle values.
  int64_t min_points = 0, max_points = 0;
  double median_points = 0;
  // Polyline length in centimetres over the NON-EMPTY strands (0 when there are none).
  double min_length_cm = 0, median_length_cm = 0, max_length_cm = 0;
  // Model-space bounding box of all points, m (min > max when there are no points).
  Eigen::Vector3f box_min = Eigen::Vector3f::Constant(1.0f);
  Eigen::Vector3f box_max = Eigen::Vector3f::Constant(-1.0f);
};

HairModelStats ComputeHairModelStats(const HairModel& model);

}  // namespace hairgan
