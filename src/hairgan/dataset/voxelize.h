// Strands → orientation volume Y (DESIGN.md §3, paper §4.2: "convert the polygon strips to a
// dense 3D orientation volume").
//
// Output: Volume [3, D, H, W] of the grid (core/model_space.h; any preset). Channels are the
// (x, y, z) model-space components of the UNIT growth direction (root → tip) in hair voxels and
// exactly 0 in every other voxel; occupancy = ‖v‖ > 0.5. Index order as core/types.h Volume:
// d = 0 is the slice nearest the camera (largest z), h = 0 the top row (largest y), w along +x.
//
// Algorithm (all lengths are options in metres, so the presets agree in model space):
//   1. Splat: every segment (p_i, p_i+1) of every strand adds, to each voxel whose centre c lies
//      within r = max(splat_radius, 0.9 · voxel edge) of it, the signed unit tangent
//      t = (p_i+1 − p_i)/‖·‖ with weight  w = ℓ · (1 − δ²/r²), where δ is the distance from c to
//      the segment and ℓ the length of the segment inside the ball of radius r around c (so a
//      strand contributes by arc length, independent of its point spacing). Tangents all point
//      root → tip, so they add sign-consistently. A voxel with Σw > 0 is occupied; its direction is
//      Σ w·t / ‖Σ w·t‖ unless strands through it cancel (‖Σ w·t‖ < cancel_ratio · Σw), in which
//      case its direction is filled in step 4. The floor of 0.9 voxel edges guarantees that
//      every voxel a strand passes through is marked (a voxel's corner is 0.87 edges from its
//      centre).
//   2. Closing: the occupancy is closed morphologically by a ball of closing_radius (dilate, then
//      erode; exact Euclidean, on a padded grid so the box boundary has no effect), which fills the
//      small gaps between strands and clumps, the way a volume made from polygon strips is dense.
//   3. Cavities: empty voxels that cannot be reached from the box boundary through empty voxels
//      (6-connected) are filled (the inside of a hairstyle is hair).
//   4. Directions of the voxels added in 2–3 (and of cancelled voxels) are diffused from their
//      neighbours: a front propagates inwards from the splatted voxels (each new voxel takes the
//      normalised, 1/distance-weighted mean of its already known 26 neighbours), then
//      `smoothing_iterations` Jacobi sweeps average the filled voxels again (splatted voxels stay
//      fixed). A filled component with no splatted voxel at all (not produced by 1–3 in practice)
//      would get (0, −1, 0), "downwards".
//   Bust: when a bust is given, voxels whose centre lies inside it (SignedDistance < 0) are never
//   occupied, in any step, and act as walls for the cavity flood fill in step 3 (the gap between
//   the scalp and the hair above it is therefore filled; the bust itself is not).
//
// Multi-threaded with core ParallelFor (ThreadCount() workers).
#pragma once

#include <cstdint>
#include <vector>

#include "hairgan/core/model_space.h"
#include "hairgan/core/types.h"
#include "hairgan/dataset/voxel_mask.h"

namespace hairgan {

class Bust;

struct VoxelizeOptions {
  // Kernel radius around each segment, m, > 0. Raised to 0.9 voxel edges at coarse presets
  // (see step 1). Default: just under one paper voxel (5.67 mm), so a single strand marks a tube
  // of voxels within one voxel edge of it at every preset.
  double splat_radius = 0.0055;
  // Radius of the ball of the morphological closing, m, ≥ 0 (0 = no closing). Default 17 mm =
  // 3 paper voxels, 1.5 cpu voxels, 0.4 tiny voxels (no effect at tiny).
  double closing_radius = 0.017;
  // Fill empty regions enclosed by hair (step 3).
  bool fill_cavities = true;
  // Jacobi sweeps that smooth the diffused directions of filled voxels, ≥ 0 (step 4).
  int smoothing_iterations = 4;
  // A splatted voxel whose tangents cancel below this share of their total weight gets its
  // direction from its neighbours instead, in [0, 1).
  double cancel_ratio = 0.1;

  void Check() const;  // throws InvalidArgument naming the field
};

// Counts of what each step produced (voxels).
struct VoxelizeStats {
  int64_t splatted = 0;   // occupied by step 1 (after bust removal)
  int64_t closed = 0;     // added by the closing
  int64_t cavities = 0;   // added by the cavity fill
  int64_t excluded = 0;   // voxels inside the bust (never occupied)
  int64_t occupied = 0;   // total occupied in the result
  int64_t cancelled = 0;  // splatted voxels whose tangents cancelled (direction from neighbours)
};

// The orientation volume of `hair` on `grid`. `bust` (may be null): voxels with centre inside it
// stay empty. `stats` (may be null) receives the step counts. Strand points outside the model box
// are allowed (the parts outside are simply not voxelised); 1-point strands are ignored.
// Throws InvalidArgument for bad options or a non-finite point.
Volume VoxelizeStrands(const VoxelizeOptions& options, const HairModel& hair, const VoxelGrid& grid,
                       const Bust* bust = nullptr, VoxelizeStats* stats = nullptr);

// Same with the excluded voxels given directly as a mask of the grid's shape (set = never hair).
Volume VoxelizeStrandsExcluding(const VoxelizeOptions& options, const HairModel& hair,
                                const VoxelGrid& grid, const VoxelMask& excluded,
                                VoxelizeStats* stats = nullptr);

// Voxels of `grid` whose centre lies inside the bust (SignedDistance < 0). Evaluates the signed
// distance hierarchically (blocks whose centre is farther from the surface than their half
// diagonal are decided at once), valid because the distance is exact near the surface and a
// conservative bound away from it (bust/bust.h).
VoxelMask BustMask(const Bust& bust, const VoxelGrid& grid);

}  // namespace hairgan
