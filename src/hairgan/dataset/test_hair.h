// Synthetic strands for the dataset tests (built in the test, fixed seeds). Test-only code.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "hairgan/core/model_space.h"
#include "hairgan/core/types.h"
#include "hairgan/dataset/voxel_mask.h"

namespace hairgan::testing {

// A straight strand from a to b with `points` evenly spaced points (root a, tip b).
Strand StraightStrand(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int points);

// Meridian arcs on spheres about `centre` with radii uniform in [r_inner, r_outer]: each strand
// starts at a polar angle (from +y) uniform in [0.05, 0.3] rad and runs down to `polar_end`
// (π/2: a hemispherical cap, π: a closed sphere). Azimuths stratified.
HairModel ShellHairstyle(const Eigen::Vector3d& centre, double r_inner, double r_outer,
                         double polar_end, int strands, int points, uint64_t seed);

// A head-like sphere and a dense, curved hairstyle over it: roots on the upper part of the sphere
// (not on the face), strands leave along the normal, bend downwards under a gravity-like pull,
// wave sideways, and stay outside the sphere. Lengths 10–35 cm.
struct SyntheticHead {
  Eigen::Vector3d centre{0.0, 1.71, -0.01};
  double radius = 0.095;
};
HairModel SyntheticHairstyle(const SyntheticHead& head, int strands, int points, uint64_t seed);

// Voxels of the grid whose centre lies inside the head sphere.
VoxelMask SphereMask(const VoxelGrid& grid, const Eigen::Vector3d& centre, double radius);

// Distance from p to the segment [a, b].
double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b);

// Angle in degrees between two non-zero vectors.
double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// Intersection over union of the occupancies of two volumes of the same shape.
double OccupancyIoU(const Volume& a, const Volume& b);

}  // namespace hairgan::testing
