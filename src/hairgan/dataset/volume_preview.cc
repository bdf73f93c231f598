#include "hairgan/dataset/volume_preview.h"

#include <string>

#include "hairgan/core/errors.h"

namespace hairgan {

Image OrientationSliceImage(const Volume& volume, SliceAxis axis, int index, int scale) {
  CheckArgument(volume.channels == 3, "OrientationSliceImage: volume must have 3 channels, got " +
                                          std::to_string(volume.channels));
  CheckArgument(scale >= 1,
                "OrientationSliceImage: scale must be >= 1, got " + std::to_string(scale));
  const int D = volume.depth, H = volume.height, W = volume.width;
  const int extent = axis == SliceAxis::kDepth ? D : axis == SliceAxis::kColumn ? W : H;
  CheckArgument(index >= 0 && index < extent, "OrientationSliceImage: slice " +
                                                  std::to_string(index) + " outside [0, " +
                                                  std::to_string(extent) + ")");
  const int iw = axis == SliceAxis::kColumn ? D : W;
  const int ih = axis == SliceAxis::kRow ? D : H;
  Image image(iw * scale, ih * scale, 3, 0.0f);
  for (int v = 0; v < ih; ++v) {
    for (int u = 0; u < iw; ++u) {
      int d, h, w;
      switch (axis) {
        case SliceAxis::kDepth:
          d = index, h = v, w = u;
          break;
        case SliceAxis::kColumn:
          d = u, h = v, w = index;
          break;
        default:
          d = D - 1 - v, h = index, w = u;
          break;
      }
      if (!volume.Occupied(d, h, w)) continue;
      const Eigen::Vector3f dir = volume.Vector(d, h, w);
      for (int y = 0; y < scale; ++y) {
        for (int x = 0; x < scale; ++x) {
          for (int c = 0; c < 3; ++c) {
            image.at(u * scale + x, v * scale + y, c) = 0.5f * (dir[c] + 1.0f);
          }
        }
      }
    }
  }
  return image;
}

}  // namespace hairgan
