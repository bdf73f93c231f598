#include "hairgan/eval/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hairgan/core/errors.h"

namespace hairgan {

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
  double undirected = 0, directed = 0;
  for (size_t i = 0; i < n; ++i) {
    const bool a = input_mask[i] != 0, b = rendered_mask[i] != 0;
    m.input_pixels += a;
    m.rendered_pixels += b;
    if (!(a && b)) continue;
    ++m.both_pixels;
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
  const int64_t unite = m.input_pixels + m.rendered_pixels - m.both_pixels;
  m.silhouette_iou = unite > 0 ? double(m.both_pixels) / unite : 1.0;
  m.precision = m.rendered_pixels > 0 ? double(m.both_pixels) / m.rendered_pixels : 1.0;
  m.recall = m.input_pixels > 0 ? double(m.both_pixels) / m.input_pixels : 1.0;
  if (m.compared_pixels > 0) {
    m.directed_angle_deg = directed / m.compared_pixels;
    m.undirected_angle_deg = undirected / m.compared_pixels;
  }
  return m;
}

}  // namespace hairgan
