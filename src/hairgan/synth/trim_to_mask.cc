#include "hairgan/synth/trim_to_mask.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/synth/front_view.h"

namespace hairgan {

void TrimOptions::Check() const {
  CheckArgument(tolerance_px >= 0 && tolerance_px <= 64, "trim: tolerance_px must be in [0, 64]");
  CheckArgument(min_length >= 0, "trim: min_length must be >= 0 m");
  CheckArgument(keep_root_length >= 0, "trim: keep_root_length must be >= 0 m");
  CheckArgument(depth_epsilon >= 0, "trim: depth_epsilon must be >= 0 m");
}

TrimStats TrimStrandsToMask(const TrimOptions& options, const Maps& maps, HairModel* hair) {
  options.Check();
  synth_internal::CheckFrontViewMaps(maps, "trim");
  TrimStats stats;
  if (!options.enabled) return stats;
  const int s = maps.width;
  // The mask grown by the tolerance (separable square dilation).
  std::vector<uint8_t> mask(static_cast<size_t>(s) * s), rows(mask.size());
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u)
      mask[static_cast<size_t>(v) * s + u] = synth_internal::MaskAt(maps, u, v);
  const int r = options.tolerance_px;
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      uint8_t any = 0;
      for (int k = std::max(0, u - r); k <= std::min(s - 1, u + r) && !any; ++k)
        any = mask[static_cast<size_t>(v) * s + k];
      rows[static_cast<size_t>(v) * s + u] = any;
    }
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      uint8_t any = 0;
      for (int k = std::max(0, v - r); k <= std::min(s - 1, v + r) && !any; ++k)
        any = rows[static_cast<size_t>(k) * s + u];
      mask[static_cast<size_t>(v) * s + u] = any;
    }
  const ImageCamera camera(s);
  auto seen_outside = [&](const Eigen::Vector3f& p) {
    int u, v;
    if (!synth_internal::PixelOf(camera, s, p.cast<double>(), &u, &v))
      return true;  // outside the picture: not in the photo
    if (synth_internal::HiddenByBust(maps, u, v, p.z(), options.depth_epsilon)) return false;
    return !mask[static_cast<size_t>(v) * s + u];
  };
  std::vector<Strand> kept;
  kept.reserve(hair->strands.size());
  for (Strand& strand : hair->strands) {
    // The first keep_root_length of arc length stays: it lies on the scalp.
    size_t end = 0;
    for (double arc = 0; end < strand.size(); ++end) {
      if (end > 0) arc += (strand[end] - strand[end - 1]).norm();
      if (arc > options.keep_root_length && seen_outside(strand[end])) break;
    }
    if (end < strand.size()) {
      stats.points_removed += static_cast<int64_t>(strand.size() - end);
      strand.resize(end);
      double length = 0;
      for (size_t i = 1; i < strand.size(); ++i) length += (strand[i] - strand[i - 1]).norm();
      if (strand.size() < 2 || length < options.min_length) {
        stats.points_removed += static_cast<int64_t>(strand.size());
        ++stats.strands_removed;
        continue;
      }
      ++stats.strands_cut;
    }
    kept.push_back(std::move(strand));
  }
  hair->strands = std::move(kept);
  return stats;
}

}  // namespace hairgan
