// The 3D growth-direction field that strands follow (paper §6.2).
//
// Built from an orientation volume Y [3, D, H, W] (unit growth directions, root → tip, model-space
// x, y, z components; 0 outside hair) and its RoughShape:
//   1. seeded with the volume's unit vectors in the cleaned occupancy;
//   2. extended (breadth-first, averaging the already known neighbours) into the closed holes and
//      a band outside the rough surface, so that sampling near the surface is always defined;
//   3. smoothed sign-consistently: each pass replaces a voxel's vector by the Gaussian-weighted
//      mean of its 3×3×3 neighbours, each neighbour's sign first flipped to agree with the centre
//      (growth directions are signed, but a network's signs are noisy; averaging opposite vectors
//      would cancel them);
//   4. made tangent to the rough surface near it: the component along the surface normal is
//      removed fully at and outside the surface, fading out linearly `tangent_band` inside.
// Sampling is trilinear at any model-space point, with the 8 corner vectors sign-aligned first.
//
// Frame: model space, metres, y up, +z towards the camera.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "hairgan/core/types.h"
#include "hairgan/synth/rough_shape.h"

namespace hairgan {

struct FieldOptions {
  // Passes of sign-aligned 3×3×3 Gaussian averaging (σ = 1 voxel), [0, 50]. Each pass widens the
  // smoothing by about one voxel; 0 keeps the volume's vectors.
  int smoothing_iterations = 3;
  // Depth (m, ≥ 0) below the rough surface over which the normal component is removed (fully at
  // the surface, not at all at this depth). 0 = no tangent constraint.
  double tangent_band = 0.012;
  // How far (m, ≥ 0) outside the rough surface the field is extended. Sampling farther out
  // answers zero (no data).
  double extension_band = 0.02;
  void Check() const;  // throws InvalidArgument naming the field
};

class GrowthField {
 public:
  // Unit growth direction at p (trilinear, corners sign-aligned to the corner of largest weight),
  // or zero where there is no data (farther than extension_band outside the shape, or outside the
  // grid).
  Eigen::Vector3d SampleField(const Eigen::Vector3d& p) const;
  // Same, with the result's sign chosen to agree with `reference` (any non-zero vector): the
  // unsigned field oriented along a strand's current direction. result·reference ≥ 0.
  Eigen::Vector3d SampleField(const Eigen::Vector3d& p, const Eigen::Vector3d& reference) const;

  // The field at voxel (d, h, w) of the volume grid (unit or zero), model-space components.
  Eigen::Vector3f At(int d, int h, int w) const;
  // Replaces the field vector at voxel (d, h, w) (used by the image-map warp).
  void Set(int d, int h, int w, const Eigen::Vector3f& v);
  const VoxelGrid& grid() const;

  struct Data;
  explicit GrowthField(std::shared_ptr<Data> data) : data_(std::move(data)) {}

 private:
  std::shared_ptr<Data> data_;
};

// Builds the field (steps 1–4 above). The volume must be the one `shape` was built from.
GrowthField BuildGrowthField(const FieldOptions& options, const Volume& volume,
                             const RoughShape& shape);

}  // namespace hairgan
