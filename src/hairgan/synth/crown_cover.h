// Crown cover: the hair volume reaches the scalp wherever the scalp is surrounded by hair.
//
// A predicted volume Y often has weak vectors (‖v‖ < 0.5, so unoccupied) over the top of the head:
// at a parting or a whorl the strands of the training hairstyles run in opposite directions and
// partly cancel when voxelised, and the photo sees the top edge-on. The rough shape then leaves
// the crown's scalp uncovered, no root grows there (growth.h step 1) and the renders show a bald
// patch several centimetres across inside the hair. Real hair covers the crown, so before the
// rough shape is built:
//   1. `probe_count` points are spread over the scalp (Bust::SampleScalp); a probe is covered when
//      an occupied voxel lies on its normal 0.5–2.5 voxels out (the voxeliser leaves the voxels
//      inside the bust empty, so hair begins about a voxel above the scalp);
//   2. an uncovered probe is enclosed when the covered probes within `radius` surround it: seen in
//      its tangent plane, no angular gap between them exceeds `max_gap_degrees`. A probe at the
//      hairline or at the edge of a short cut has covered scalp on one side only (a gap of ≈ 180°)
//      and stays bare;
//   3. for every enclosed probe the empty voxels on its normal 0.5–`layer_voxels` voxels out get a
//      unit vector: the volume's own weak vector there when it has one (‖v‖ ≥ `min_weak_norm`; at
//      a parting it points to the stronger side), else the sign-aligned mean of the occupied
//      neighbours (3 × 3 × 3), else the scalp tangent pointing down the head.
// The back of the head is covered the same way (step 3) when the hair covers the top: the photo
// does not show it, and the network, seeing short hair over the forehead, often leaves it bare
// (a patch of hair on a bald head in the back view). A probe counts as hidden when its normal
// points away from the camera (normal.z < `back_normal_z`; the camera looks along −z), and the
// top is covered when at least `back_min_top_cover` of the probes whose normal points up
// (normal.y ≥ 0.7) are. Then every uncovered hidden probe gets the layer. A head whose top is
// bare (bald, or the hair under a cap) keeps its back as the volume has it.
// With the photo's maps X (DESIGN.md §3), the scalp that the photo shows under its hair is covered
// too (`cover_seen`): an uncovered probe facing the camera (normal.z > `seen_normal_z`) whose
// front-view pixel is hair in the mask and whose scalp the bust does not hide there (channel 3)
// gets the layer, its vectors the photo's growth direction there (channels 0–2: the
// confidence-weighted mean over 5 × 5 pixels, sign-aligned, with the centre pixel's sign) as a 3D
// vector (x, y, 0) projected onto the scalp's tangent plane. The network, seeing the temples and
// the front of the top edge-on, often leaves them bare under hair the photo shows (short cuts: a
// bald patch above and in front of the ear in the side views).
// Frame: model space, metres, y up; the volume is on the voxel grid of its size
// (core/model_space.h) and in the frame of `bust` (the turned bust of a reconstruction).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/types.h"

namespace hairgan {

struct CrownCoverOptions {
  bool enabled = true;
  // Scalp probes, [100, 10⁶]; 0 = one per (half a voxel)² of scalp, at least 4000.
  int probe_count = 0;
  double radius = 0.08;              // m, neighbourhood of covered probes, (0, 0.3]
  double max_gap_degrees = 120;      // largest angular gap of an enclosed probe, (0, 180)
  double layer_voxels = 1.5;         // thickness of the added layer, voxels, [0.5, 4]
  double min_weak_norm = 0.1;        // a weaker vector is no direction, [0, 0.5]
  bool cover_back = true;            // the hidden back of the head, when the top is covered
  double back_normal_z = 0.0;        // a probe is hidden below this normal.z, [-1, 1]
  double back_min_top_cover = 0.15;  // covered fraction of the top needed, (0, 1]
  bool cover_seen = true;            // with maps: the scalp the photo shows under its hair
  double seen_normal_z = 0.3;        // a probe faces the camera above this normal.z, [-1, 1]
  uint64_t seed = 7;                 // probe positions
  void Check() const;                // throws InvalidArgument naming the field
};

struct CrownCoverStats {
  int64_t probes = 0;        // scalp probes
  int64_t covered = 0;       // of which the volume covered
  int64_t enclosed = 0;      // uncovered probes enclosed by covered ones (now covered)
  int64_t top = 0;           // probes on the top of the head (normal.y ≥ 0.7)
  int64_t top_covered = 0;   // of which the volume covered
  int64_t back = 0;          // uncovered hidden probes given the layer (the top being covered)
  int64_t seen = 0;          // uncovered probes under the photo's hair mask given the layer
  int64_t voxels_added = 0;  // empty voxels given a unit vector
  double TopCoveredFraction() const { return double(top_covered) / std::max<int64_t>(1, top); }
};

// The volume with the crown (and the hidden back, and with `maps` the scalp seen under the hair)
// covered (steps 1–3). `volume` must be [3, D, H, W] on a voxel grid of the model box
// (CheckOrientationVolume). `maps`: null, or X ([4, S, S]) of the photo whose posed bust is
// `bust`. `stats` may be null. `added`, when given, is set to D·H·W flags (index (d·H + h)·W + w),
// 1 where the layer put a vector into a voxel the volume left empty.
Volume CoverCrown(const CrownCoverOptions& options, const Volume& volume, const Bust& bust,
                  CrownCoverStats* stats = nullptr, const Maps* maps = nullptr,
                  std::vector<uint8_t>* added = nullptr);

}  // namespace hairgan
