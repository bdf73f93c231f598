// Trimming to the photo's hair mask: synthesised hair must not cover pixels that the photo shows
// as not hair (a fringe over a bare forehead, a bob's wings beside a short cut).
//
// The mask is the set of pixels of the maps X that carry a direction (DESIGN.md §3: channels 0 and
// 1 not both 0, as orient/direction.h DecodeMaps reads them), grown by `tolerance_px`. A strand
// point is seen in the front view (the camera of DESIGN.md §2, looking along −z) unless the bust is
// in front of it (X's channel 3, the bust depth map, nearer than the point). Each strand is cut
// before its first point past `keep_root_length` of arc length that is seen outside the mask: the
// root part stays on the scalp (a root at the head's outline may be seen just outside a mask that
// stops a pixel short) and what grew past the hair's outline in the photo goes. Strands left
// shorter than `min_length` are removed. Frame: model space, metres.
#pragma once

#include <cstdint>

#include "hairgan/core/types.h"

namespace hairgan {

struct TrimOptions {
  bool enabled = true;              // used only when maps are given
  int tolerance_px = 1;             // mask grown by this many pixels (a square), [0, 64]
  double min_length = 0.01;         // m, shorter strands after the cut are removed, ≥ 0
  double keep_root_length = 0.005;  // m, never cut within this arc length of the root, ≥ 0
  double depth_epsilon = 0.002;     // m, the bust hides a point only when nearer than this, ≥ 0
  void Check() const;               // throws InvalidArgument naming the field
};

struct TrimStats {
  int64_t strands_cut = 0;      // strands shortened
  int64_t strands_removed = 0;  // strands removed (shorter than min_length after the cut)
  int64_t points_removed = 0;
};

// Trims `hair` in place against `maps` ([4, S, S] X, square). Throws InvalidArgument for maps
// with fewer than 4 channels.
TrimStats TrimStrandsToMask(const TrimOptions& options, const Maps& maps, HairModel* hair);

}  // namespace hairgan
