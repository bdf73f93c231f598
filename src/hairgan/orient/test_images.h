// Synthetic test pictures for the orient tests (made in the test, fixed seeds). Test-only header.
//
// Layout [v·size + u], row 0 at the top; angles use the orient/ convention (line direction
// (cos θ, sin θ) in x right, y up).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hairgan/core/random.h"

namespace hairgan::testing_images {

// A sinusoidal grating whose stripes run along θ: 0.5 + 0.4·cos(2π a / period) + N(0, noise),
// a = signed distance across the stripes.
inline std::vector<float> Grating(int size, double theta, double period, double noise, Rng& rng) {
  constexpr double kPi = 3.14159265358979323846;
  std::vector<float> grey(static_cast<size_t>(size) * size);
  const double nx = -std::sin(theta), ny = std::cos(theta);
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      const double across = u * nx + (-v) * ny;
      grey[static_cast<size_t>(v) * size + u] = static_cast<float>(
          0.5 + 0.4 * std::cos(2 * kPi * across / period) + noise * rng.Normal());
    }
  }
  return grey;
}

struct StrandImage {
  std::vector<float> grey;    // the picture
  std::vector<float> angle;   // true tangent orientation θ ∈ [0, π) of the nearest strand
  std::vector<uint8_t> mask;  // 1 = region where the truth is checked
};

// Many anti-aliased circular strands (Gaussian profile of σ 0.7 px, random spacing 3.5–6.5 px and
// brightness 0.5–1) around a centre; the true tangent is perpendicular to the radius. The mask is
// the annulus 30 < r < 115 inside a 12-pixel border.
inline StrandImage ConcentricStrands(int size, Rng& rng) {
  constexpr double kPi = 3.14159265358979323846;
  const double cx = size * 0.45, cy = size * 0.55, sigma = 0.7;
  std::vector<double> radii, brightness;
  for (double r = 6.0; r < 2.0 * size; r += rng.Uniform(3.5, 6.5)) {
    radii.push_back(r);
    brightness.push_back(rng.Uniform(0.5, 1.0));
  }
  StrandImage image;
  const size_t n = static_cast<size_t>(size) * size;
  image.grey.assign(n, 0.1f);
  image.angle.assign(n, 0.0f);
  image.mask.assign(n, 0);
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      const double rx = u + 0.5 - cx, ry = -(v + 0.5 - cy);
      const double rho = std::hypot(rx, ry);
      double value = 0.1;
      for (size_t k = 0; k < radii.size(); ++k) {
        const double d = rho - radii[k];
        if (std::fabs(d) < 4)
          value = std::max(value, brightness[k] * std::exp(-d * d / (2 * sigma * sigma)));
      }
      const size_t i = static_cast<size_t>(v) * size + u;
      image.grey[i] = static_cast<float>(value);
      double theta = std::atan2(ry, rx) + kPi / 2;
      theta = std::fmod(std::fmod(theta, kPi) + kPi, kPi);
      image.angle[i] = static_cast<float>(theta);
      const bool inside = u >= 12 && v >= 12 && u < size - 12 && v < size - 12;
      image.mask[i] = inside && rho > 30 && rho < 115 ? 1 : 0;
    }
  }
  return image;
}

}  // namespace hairgan::testing_images
