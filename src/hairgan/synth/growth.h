// Strand growth inside the rough shape along the orientation field (paper §6.2, after Chai et al.
// 2013 and Hu et al. 2015).
//
//   1. Roots: spread uniformly over the bust's scalp (Bust::SampleScalp); a root is kept where the
//      rough shape covers the scalp (the shape is inside within 2 voxels along the scalp normal).
//      strand_count roots are kept in all, unless the covered scalp is smaller than
//      1 / max_root_density of the scalp: then the roots have max_root_density times the density
//      of strand_count over the whole scalp.
//   2. Tracing: fixed-step RK2 / RK4 along the field, the field sign-aligned with the strand's
//      current direction (so noisy signs never make a strand turn back). Over the first
//      `root_blend_length` the direction blends smoothly from the emergence direction (the field's
//      tangential part tilted `root_emergence_degrees` off the scalp) to the field, whose
//      sign there is the volume's own (root_sign_from_field: the way the hair grows). A
//      point that comes closer than `bust_margin` to the bust is pushed out to that margin. A
//      strand stops when it leaves the rough shape (after having entered it), reaches `max_length`,
//      bends more than `max_bend_degrees` in one step (after the root blend), runs out of field
//      data or leaves the model box.
//   3. Filling: occupied voxels that no strand passes near are seeds of extra strands, traced both
//      ways. Each is connected to the scalp through the nearest compatible scalp strand (same
//      direction within `connect_degrees`, within `connect_radius`): the new strand is that
//      strand's root part followed by the extra strand, so its root is a real scalp root. Extra
//      strands with no such connection are dropped, or kept as free strands (root not on the scalp)
//      when `keep_free_strands` is set.
//   4. Optional resampling to a fixed number of points per strand (uniform in arc length).
//
// Strands are root first, tip last, model space (metres). Deterministic for a seed at any thread
// count (strand i is computed by task i alone; random choices use Rng::ForTask).
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "hairgan/bust/bust.h"
#include "hairgan/core/types.h"
#include "hairgan/synth/orientation_field.h"
#include "hairgan/synth/rough_shape.h"

namespace hairgan {

struct GrowthOptions {
  int strand_count = 10000;  // scalp roots to spread over the covered scalp, [1, 10⁶]
  // ... but at most this many times as dense as strand_count spread over the whole scalp, [1,
  // 100]: a volume covering a small patch (hair under a cap, a few locks) gets fewer roots, not
  // a patch 30 times as dense, whose root sampling alone took 30 s.
  double max_root_density = 4;
  double step = 0;               // m, integration step (> 0), 0 = half a voxel of the volume grid
  int integrator = 4;            // 2 (midpoint RK2) or 4 (classical RK4)
  double max_length = 1.0;       // m, strands stop at this length, (0, 3]
  double min_length = 0.01;      // m, shorter strands are dropped, [0, max_length)
  double max_bend_degrees = 45;  // largest turn between consecutive segments, (0, 180]
  double root_blend_length = 0.015;  // m, emergence → field blend distance at the root, ≥ 0
  // Angle between a strand and the scalp where it emerges, degrees, (0, 90]: the root direction
  // is the field's tangential part tilted this much off the scalp (the normal where the field is
  // nearly normal to it). Hair leaves the skin at a low angle and lies on the head; 90 (along the
  // normal) stands every strand of the upper head up through the whole hair layer.
  double root_emergence_degrees = 30;
  // Over the root blend, take the field's own sign (the volume's growth direction; flipped only
  // where it points nearly straight into the scalp, f·n < −0.9) instead of the sign agreeing with
  // the strand's direction. Without it a root whose field is tangent to the scalp (combed back,
  // falling down the side) picks its way by the sign of a near-zero dot product and may grow up or
  // forward.
  bool root_sign_from_field = true;
  // A strand that has not entered the rough shape within this arc length (m, ≥ 0) stops; 0 =
  // 2.5 voxels. (Voxels inside the bust are empty, so the shape may begin a voxel above the scalp.)
  double root_entry_length = 0;
  double exit_tolerance = 0.0;  // m, a point with rough-shape signed distance above this is outside
  double bust_margin = 0.001;  // m, every point but the root keeps at least this from the bust, ≥ 0
  // Extra strands filling uncovered parts of the rough shape, at most this fraction of
  // strand_count, [0, 10]. 0 disables filling.
  double fill_fraction = 0.5;
  int fill_rounds = 3;         // passes of the fill step, [0, 20]
  double coverage_radius = 0;  // m, a strand covers voxels within this distance, 0 = one voxel
  double connect_radius =
      0;  // m, an extra strand may join a scalp strand this close, 0 = one voxel
  double connect_degrees = 30;     // largest angle between the joined directions, (0, 90]
  bool keep_free_strands = false;  // keep extra strands that found no scalp strand to join
  int points_per_strand = 0;       // resample every strand to this many points (≥ 2), 0 = keep
  uint64_t seed = 1;               // root sampling and fill-seed order
  void Check() const;              // throws InvalidArgument naming the field
};

// Why a traced strand ended.
enum class StopReason {
  kMaxLength = 0,
  kLeftShape,
  kNeverEntered,
  kSharpBend,
  kNoField,
  kPinnedByBust,
  kLeftBox
};
constexpr int kStopReasonCount = 7;

// What GrowStrands did (counts of strands unless noted).
struct GrowthStats {
  int64_t roots_sampled = 0;                    // scalp samples drawn
  int64_t roots_covered = 0;                    // of which the rough shape covers
  int64_t scalp_strands = 0;                    // grown from those roots and kept (≥ min_length)
  int64_t fill_seeds = 0;                       // extra strands traced
  int64_t fill_connected = 0;                   // extra strands joined to a scalp strand
  int64_t fill_free = 0;                        // extra strands kept free
  int64_t occupied_voxels = 0;                  // cleaned occupancy of the rough shape
  int64_t uncovered_before_fill = 0;            // occupied voxels no strand covered before filling
  int64_t uncovered_after_fill = 0;             // ... and after
  int64_t dropped_short = 0;                    // scalp strands dropped as shorter than min_length
  int64_t stop_reasons[kStopReasonCount] = {};  // why the scalp strands ended (index: StopReason)
};

// Traces one strand from `start` (kept as the first point) with initial direction `direction`.
// `bust` may be null (no collision). When `root_normal` is given, the direction blends from it to
// the field over root_blend_length. Returns at least the start point.
Strand TraceStrand(const GrowthOptions& options, const GrowthField& field, const RoughShape& shape,
                   const Bust* bust, const Eigen::Vector3d& start, const Eigen::Vector3d& direction,
                   const Eigen::Vector3d* root_normal = nullptr, StopReason* reason = nullptr);

// Grows a hair model (steps 1–4 of the header comment). `stats` may be null.
HairModel GrowStrands(const GrowthOptions& options, const GrowthField& field,
                      const RoughShape& shape, const Bust& bust, GrowthStats* stats = nullptr);

// The strand resampled to `points` (≥ 2) points evenly spaced in arc length, root and tip kept.
// Strands with fewer than 2 points are returned unchanged.
Strand ResampleStrand(const Strand& strand, int points);

}  // namespace hairgan
