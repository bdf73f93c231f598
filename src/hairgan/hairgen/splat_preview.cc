#include "hairgan/hairgen/splat_preview.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hairgan/core/threads.h"

namespace hairgan {

namespace {
constexpr double kYMin = 1.22, kYMax = 1.98;
constexpr int kViews = 4;

// View v: 0 front (right = +x, depth = +z towards viewer), 1 side (right = −z, viewer at +x),
// 2 back (right = −x, viewer at −z), 3 top (viewer above).
void Project(int view, const Eigen::Vector3d& p, double* h, double* depth) {
  switch (view) {
    case 0:
      *h = p.x();
      *depth = p.z();
      break;
    case 1:
      *h = -p.z();
      *depth = p.x();
      break;
    case 2:
      *h = -p.x();
      *depth = -p.z();
      break;
    default:
      *h = p.x();
      *depth = p.y();
      break;
  }
}
// Top view: twice the scale, centred on the head; vertical axis = z (front at the bottom).
constexpr double kTopZoom = 2.0, kTopCentreY = 0.0;
void PanelCoords(int view, const Eigen::Vector3d& p, int size, double scale, double* col,
                 double* row) {
  double h, depth;
  Project(view, p, &h, &depth);
  if (view == 3) {
    *col = p.x() * scale * kTopZoom + size / 2.0;
    *row = (p.z() - kTopCentreY) * scale * kTopZoom + size / 2.0;
  } else {
    *col = h * scale + size / 2.0;
    *row = (kYMax - p.y()) * scale;
  }
}
Eigen::Vector3d ViewDir(int view) {  // direction towards the viewer
  switch (view) {
    case 0:
      return {0, 0, 1};
    case 1:
      return {1, 0, 0};
    case 2:
      return {0, 0, -1};
    default:
      return {0, 1, 0};
  }
}
}  // namespace

Image SplatPreview(const HairModel& model, const Bust& bust, int size) {
  Image image(kViews * size, size, 3, 1.0f);
  const double scale = size / (kYMax - kYMin);  // pixels per metre
  std::vector<float> zbuf(static_cast<size_t>(kViews) * size * size,
                          -std::numeric_limits<float>::max());
  // Bust by ray casting.
  ParallelFor(0, kViews * size, [&](int64_t v) {
    const int view = static_cast<int>(v / size), row = static_cast<int>(v % size);
    const Eigen::Vector3d toward = ViewDir(view);
    for (int col = 0; col < size; ++col) {
      const double hh = (col + 0.5 - size / 2.0) / scale;
      const double y = kYMax - (row + 0.5) / scale;
      Eigen::Vector3d origin;
      if (view == 0)
        origin = {hh, y, 0.4};
      else if (view == 1)
        origin = {0.4, y, -hh};
      else if (view == 2)
        origin = {-hh, y, -0.4};
      else
        origin = {hh / kTopZoom, 2.1, kTopCentreY + (row + 0.5 - size / 2.0) / (scale * kTopZoom)};
      auto t = bust.RayCast(origin, -toward, 0.8);
      if (!t) continue;
      const Eigen::Vector3d hit = origin - *t * toward;
      const double shade = 0.45 + 0.4 * std::max(0.0, bust.Normal(hit).dot(toward));
      for (int c = 0; c < 3; ++c)
        image.at(view * size + col, row, c) = static_cast<float>(shade * (c == 0   ? 1.0
                                                                          : c == 1 ? 0.85
                                                                                   : 0.75));
      double hdum, depth;
      Project(view, hit, &hdum, &depth);
      zbuf[(static_cast<size_t>(view) * size + row) * size + col] = static_cast<float>(depth);
    }
  });
  // Strands.
  for (int view = 0; view < kViews; ++view) {
    const Eigen::Vector3d toward = ViewDir(view);
    for (const Strand& s : model.strands) {
      for (size_t j = 1; j < s.size(); ++j) {
        const Eigen::Vector3d a = s[j - 1].cast<double>(), b = s[j].cast<double>();
        const Eigen::Vector3d t = (b - a).normalized();
        const double sin_tv = std::sqrt(std::max(0.0, 1 - std::pow(t.dot(toward), 2)));
        const double frac = static_cast<double>(j) / (s.size() - 1);
        const int steps = std::max(1, static_cast<int>((b - a).norm() * scale * 2));
        for (int k = 0; k <= steps; ++k) {
          const Eigen::Vector3d q = a + (b - a) * (static_cast<double>(k) / steps);
          double hh, depth, fc, fr;
          Project(view, q, &hh, &depth);
          PanelCoords(view, q, size, scale, &fc, &fr);
          const int col = static_cast<int>(std::floor(fc)), row = static_cast<int>(std::floor(fr));
          if (col < 0 || col >= size || row < 0 || row >= size) continue;
          float& z = zbuf[(static_cast<size_t>(view) * size + row) * size + col];
          if (depth < z) continue;
          z = static_cast<float>(depth);
          const double light = 0.35 +
                               0.35 * (view == 3 ? (depth - 1.7) / 0.25 : (depth + 0.25) / 0.5) +
                               0.3 * sin_tv * (0.5 + 0.5 * t.y());
          const double r = 0.45 * light + 0.1 * frac, g = 0.28 * light + 0.05 * frac,
                       bl = 0.15 * light;
          image.at(view * size + col, row, 0) = static_cast<float>(std::min(1.0, r));
          image.at(view * size + col, row, 1) = static_cast<float>(std::min(1.0, g));
          image.at(view * size + col, row, 2) = static_cast<float>(std::min(1.0, bl));
        }
      }
    }
  }
  return image;
}

}  // namespace hairgan
