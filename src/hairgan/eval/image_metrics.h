// Image-space metrics (DESIGN.md §10, photos): how well a reconstruction, rendered with the camera
// of DESIGN.md §2, agrees with the photo it came from.
//
// Every per-pixel array is one S × S image, index [v·S + u], row 0 at the top. Masks: one byte per
// pixel, non-zero = hair. Directions: unit 2D growth directions (root → tip) in model-space image
// axes, x right and y UP, (0, 0) where undefined.
#pragma once

#include <cstdint>
#include <vector>

namespace hairgan {

struct ImageMetrics {
  // Silhouette agreement of the input hair mask M and the rendered reconstruction R.
  double silhouette_iou = 0;  // |M ∩ R| / |M ∪ R| (1 when both are empty)
  double precision = 0;       // |M ∩ R| / |R|  (1 when R is empty)
  double recall = 0;          // |M ∩ R| / |M|  (1 when M is empty)
  // Mean 2D angle in degrees between the input and rendered directions over pixels of M ∩ R where
  // both are defined (0 when there are none). Undirected: 0°..90°; directed: 0°..180°.
  double undirected_angle_deg = 0;
  double directed_angle_deg = 0;
  int64_t input_pixels = 0, rendered_pixels = 0, both_pixels = 0, compared_pixels = 0;
};

// Agreement of a predicted mask P with a reference mask M (non-zero = set, same size).
struct MaskMetrics {
  double iou = 0;        // |M ∩ P| / |M ∪ P|  (1 when both are empty)
  double precision = 0;  // |M ∩ P| / |P|      (1 when P is empty)
  double recall = 0;     // |M ∩ P| / |M|      (1 when M is empty)
  int64_t reference_pixels = 0, predicted_pixels = 0, both_pixels = 0;
};

// Throws InvalidArgument when the sizes differ.
MaskMetrics CompareMasks(const std::vector<uint8_t>& reference,
                         const std::vector<uint8_t>& predicted);

// Throws InvalidArgument when the arrays' sizes differ. The silhouette figures are
// CompareMasks(input_mask, rendered_mask).
ImageMetrics CompareImages(const std::vector<uint8_t>& input_mask,
                           const std::vector<float>& input_dx, const std::vector<float>& input_dy,
                           const std::vector<uint8_t>& rendered_mask,
                           const std::vector<float>& rendered_dx,
                           const std::vector<float>& rendered_dy);

}  // namespace hairgan
