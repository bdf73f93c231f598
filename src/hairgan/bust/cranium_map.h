// The cranium fit's map (BustOptions::cranium_width_scale and cranium_shift_x): where a point of
// the default procedural head goes on a head whose cranium was fitted to a photo
// (photo/cranium_fit.h), in the unposed bust frame:
//   (x, y, z) → (k(y)·x + c(y), y, z),
// k and c blended in by a smoothstep of y from 1 and 0 at cranium_narrow_bottom_y (and below) to
// the options' values at cranium_narrow_top_y (and above). The face below the brows, the landmarks
// used for alignment and the ears keep their place. Coordinates are the reference head's metres,
// which are model metres for the default head size, the only bust a photo's cranium is fitted on;
// the procedural SDF applies the map in its reference frame (procedural_sdf.h).
#pragma once

#include <Eigen/Core>

#include "hairgan/bust/bust.h"

namespace hairgan {

// True when the options leave the cranium as it is (scale 1, no shift): the map is the identity.
bool CraniumMapIsIdentity(const BustOptions& options);

// k(y) and, when `slope` is given, dk/dy.
double CraniumScaleAt(const BustOptions& options, double y, double* slope = nullptr);
// c(y) (m) and, when `slope` is given, dc/dy.
double CraniumShiftAt(const BustOptions& options, double y, double* slope = nullptr);

// The map, and when `jacobian` is given its 3 × 3 Jacobian at q.
Eigen::Vector3d CraniumFitMap(const BustOptions& options, const Eigen::Vector3d& q,
                              Eigen::Matrix3d* jacobian = nullptr);
// Its inverse: the default head's point that the map sends to p.
Eigen::Vector3d CraniumFitUnmap(const BustOptions& options, const Eigen::Vector3d& p);

}  // namespace hairgan
