#include "hairgan/eval/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hairgan/core/errors.h"

namespace hairgan {

MaskMetrics CompareMasks(const std::vector<uint8_t>& reference,
                         const std::vector<uint8_t>& predicted) {
  CheckArgument(reference.size() == predicted.size(),
                "CompareMasks: the reference has " + std::to_string(reference.size()) +
                    " pixels, the prediction " + std::to_string(predicted.size()));
  MaskMetrics m;
  for (size_t i = 0; i < reference.size(); ++i) {
    const bool a = reference[i] != 0, b = predicted[i] != 0;
    m.reference_pixels += a;
    m.predicted_pixels += b;
    m.both_pixels += a && b;
  }
  const int64_t unite = m.reference_pixels + m.predicted_pixels - m.both_pixels;
  m.iou = unite > 0 ? double(m.both_pixels) / unite : 1.0;
  m.precision = m.predicted_pixels > 0 ? double(m.both_pixels) / m.predicted_pixels : 1.0;
  m.recall = m.reference_pixels > 0 ? double(m.both_pixels) / m.reference_pixels : 1.0;
  return m;
}

ImageMetrics CompareImages(const std::vector<uint8_t>& input_mask,
                           const std::vector<float>& input_dx, const std::vector<float>& input_dy,
                           const std::vector<uint8_t>& rendered_mask,
                           const std::vector<float>& rendered_dx,
                           const std::vector<float>& rendered_dy) {
  const size_t n = input_mask.size();
  CheckArgument(input_dx.size() == n && input_dy.size() == n && rendered_mask.size() == n &&
                    rendered_dx.size() == n && rendered_dy.size() == n,
                "CompareImages: masks and direction planes must have the same size (" +
                    std::to_string(n) + " pixels in the input mask)");
  ImageMetrics m;
  const MaskMetrics silhouette = CompareMasks(input_mask, rendered_mask);
  m.silhouette_iou = silhouette.iou;
  m.precision = silhouette.precision;
  m.recall = silhouette.recall;
  m.input_pixels = silhouette.reference_pixels;
  m.rendered_pixels = silhouette.predicted_pixels;
  m.both_pixels = silhouette.both_pixels;
  double undirected = 0, directed = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!(input_mask[i] != 0 && rendered_mask[i] != 0)) continue;
    const double na = std::hypot(input_dx[i], input_dy[i]);
    const double nb = std::hypot(rendered_dx[i], rendered_dy[i]);
    if (na < 1e-6 || nb < 1e-6) continue;
    const double c = std::clamp(
        (input_dx[i] * rendered_dx[i] + input_dy[i] * rendered_dy[i]) / (na * nb), -1.0, 1.0);
    const double angle = std::acos(c) * 180.0 / M_PI;
    directed += angle;
    undirected += std::min(angle, 180.0 - angle);
    ++m.compared_pixels;
  }
  if (m.compared_pixels > 0) {
    m.directed_angle_deg = directed / m.compared_pixels;
    m.undirected_angle_deg = undirected / m.compared_pixels;
  }
  return m;
}

}  // namespace hairgan
