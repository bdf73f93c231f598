// Defects that a look at the renders of synthesised hair shows first: bald patches inside the
// hair and strands standing up from the head. Both are measured on the result alone (no ground
// truth), so they apply to photos as to the synthetic test split.
#pragma once

#include <cstdint>

#include "hairgan/core/types.h"

namespace hairgan {

struct ScalpHoles {
  int64_t largest = 0;  // pixels of the largest hole
  int64_t total = 0;    // pixels of all holes
  int count = 0;        // holes (4-connected components)
};

// Bare scalp inside the hair of one rendered view (render/render.h RenderResult): pixels where
// the bust is seen (`bust_mask` > 0.5) and no hair (`hair_mask` ≤ 0.5), that lie inside the hair's
// orthogonal hull — between hair to the left and to the right in their row AND between hair above
// and below in their column — grouped into 4-connected components. A bare forehead under a
// fringe-less hairline, the face and the neck have no hair below them in their column, so they
// do not count; a bald crown seen from the back or the front does. Only rows [0, `rows`) are
// searched (all when `rows` < 0): in a front view, the rows above the brows, so that skin of the
// face framed by long hair is not taken for scalp. Both images are W × H with one channel; throws
// InvalidArgument otherwise.
ScalpHoles FindScalpHoles(const Image& hair_mask, const Image& bust_mask, int rows = -1);

struct StandingStrands {
  int64_t upper_head_strands = 0;  // strands (≥ 2 points) whose root is above `upper_head_y`
  int64_t standing = 0;            // of which some point rises more than `rise_m` above the root
};

// Strands standing up: roots higher than `upper_head_y` (m, model space, y up; e.g. the head
// centre's height, Bust::HeadCenter) whose highest point is more than `rise_m` above the root.
// Hair lies on the head: a strand from the upper head rises only by the thickness of the hair
// over its root (1–2 cm), unless it is combed up (an updo, a quiff).
StandingStrands CountStandingStrands(const HairModel& hair, double upper_head_y,
                                     double rise_m = 0.02);

}  // namespace hairgan
