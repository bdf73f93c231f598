// Procedural hairstyles grown on the bust (DESIGN.md §2, §3, §11).
//
// GenerateHairstyle turns HairstyleParams into a HairModel in model space (metres, y up, +z towards
// the camera): params.strand_count strands, each params.points_per_strand points, root first (on
// the bust's scalp, Bust::SampleScalp), tip last. How a strand is made:
//   1. Root direction: the scalp tangent "combed" away from the part (centre/side), radially from
//      the crown whorl (no part), forward over the forehead (fringe) or back over the top (swept
//      back), lifted off the scalp by `lift`.
//   2. Centre line: step-wise growth of a direction that bends towards gravity (−y) over
//      `stiffness / gravity` metres; every step is pushed out of the bust to a margin that grows
//      with the root's height on the head (`volume`: upper layers lie on lower ones), kept off the
//      face (only the fringe may hang over the forehead, and it stops above the brows), and slides
//      in front of or behind the shoulders. Hair with more than 8 cm left to grow passes over the
//      ears: around them it collides with a smooth union of the bust and an ellipsoid over each
//      ear, so it covers them instead of parting around them. Growth stops at the strand's length
//      (length map over the scalp: `length_top`, `length_nape`, `length_side`) or at the cut line
//      `cut_y`.
//   3. Clumping: towards the tip, strands are drawn to the centre line of their clump guide.
//   4. Waves (a sine sideways within the hair sheet whose phase follows the height, so locks wave
//      in step) and curls (helix around the centre line, phase shared per clump).
//   5. Frizz (smooth noise over arc length, knots 1.5 cm apart, growing towards the tip), then a
//      final collision pass: no point lies closer than 1.5 mm to the bust surface.
// Ties (params.tie): every strand but a fringe and the loose tendrils runs over the scalp to the
// tie point at the back of the head (params.tie_elevation), enters the bundle on the side it comes
// from, then follows the ponytail's hanging tail at its own place in the bundle, or coils around
// the bun from its base to its top; it is still one polyline of points_per_strand points from its
// root. Tucked hair (params.tuck) runs back above the ear and falls behind it. Short straight
// hair stays within a thin shell over the head at every height (no wings).
// Deterministic: the same params and bust give the same bytes, whatever the thread count (each
// strand draws from Rng::ForTask(params.seed, strand)). Runs on ThreadCount() threads.
#pragma once

#include "hairgan/bust/bust.h"
#include "hairgan/core/types.h"
#include "hairgan/hairgen/hairstyle_params.h"

namespace hairgan {

// Minimum distance (m) of every non-root point of a generated strand from the bust surface.
constexpr double kHairBustMargin = 0.0015;

// Throws InvalidArgument (params.Check()).
HairModel GenerateHairstyle(const HairstyleParams& params, const Bust& bust);

// The mirror image x → −x of every point (the procedural bust is symmetric about x = 0, so the
// mirrored model is a valid hairstyle on the same bust). Mirroring twice gives the input back.
HairModel MirrorHairModel(const HairModel& model);

}  // namespace hairgan
