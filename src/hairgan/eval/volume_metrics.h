// Volume metrics (DESIGN.md §10): how well a predicted orientation volume matches the truth.
//
// Both volumes are [3, D, H, W] orientation volumes (core/types.h): unit growth directions inside
// hair, 0 outside; a voxel is occupied when ‖v‖ > 0.5.
#pragma once

#include <string>

#include "hairgan/core/types.h"

namespace hairgan {

struct VolumeMetrics {
  double iou = 0;        // |P ∩ T| / |P ∪ T| of the occupancies (1 when both are empty)
  double precision = 0;  // |P ∩ T| / |P|   (1 when P is empty)
  double recall = 0;     // |P ∩ T| / |T|   (1 when T is empty)
  // Mean angle in degrees between predicted and true directions over voxels occupied in both
  // (0 when there are none). Directed: the sign counts (0°..180°); undirected: a direction and its
  // opposite are the same (0°..90°).
  double directed_angle_deg = 0;
  double undirected_angle_deg = 0;
  int64_t predicted_voxels = 0, true_voxels = 0, both_voxels = 0;
};

// Throws InvalidArgument when the shapes differ or the volumes do not have 3 channels.
VolumeMetrics CompareVolumes(const Volume& predicted, const Volume& truth);

// Mean of each field over several comparisons (voxel counts are summed).
VolumeMetrics AverageMetrics(const std::vector<VolumeMetrics>& metrics);

}  // namespace hairgan
