// Basic data types shared by all layers (DESIGN.md §3).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace hairgan {

// A strand: polyline of model-space points (metres), root first, tip last. A 1-point strand means
// "no hair at this root" (USC-HairSalon convention) and is kept as such by readers and writers.
using Strand = std::vector<Eigen::Vector3f>;

// A hair model: a list of strands (typical: 10,000 strands × 100 points).
struct HairModel {
  std::vector<Strand> strands;

  int64_t PointCount() const;
  // Strands with at least 2 points.
  int64_t NonEmptyStrandCount() const;
};

// Polyline length of a strand in metres (0 for fewer than 2 points).
double StrandLength(const Strand& strand);

// A dense 3D vector volume, layout [C, D, H, W] (C order: w fastest), float32.
// Orientation volumes (DESIGN.md §3) have C = 3: the (x, y, z) model-space components of the unit
// growth direction (root → tip) in hair voxels and exactly 0 outside; occupancy = ‖v‖ > 0.5.
// Index: data[((c·D + d)·H + h)·W + w]; d = 0 is the slice nearest the camera, h = 0 the top row.
struct Volume {
  int channels = 0, depth = 0, height = 0, width = 0;
  std::vector<float> data;

  Volume() = default;
  Volume(int c, int d, int h, int w)
      : channels(c),
        depth(d),
        height(h),
        width(w),
        data(static_cast<size_t>(c) * d * h * w, 0.0f) {}
  int64_t VoxelCount() const { return int64_t{depth} * height * width; }
  size_t Index(int c, int d, int h, int w) const {
    return ((static_cast<size_t>(c) * depth + d) * height + h) * width + w;
  }
  float& at(int c, int d, int h, int w) { return data[Index(c, d, h, w)]; }
  float at(int c, int d, int h, int w) const { return data[Index(c, d, h, w)]; }
  // The C-vector at voxel (d, h, w), for C = 3.
  Eigen::Vector3f Vector(int d, int h, int w) const {
    return {at(0, d, h, w), at(1, d, h, w), at(2, d, h, w)};
  }
  bool Occupied(int d, int h, int w) const { return Vector(d, h, w).squaredNorm() > 0.25f; }
};

// An image with float samples, interleaved channels, row 0 at the top:
// pixels[(v·width + u)·channels + c]. Colour order RGB(A); values nominally in [0, 1].
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;

  Image() = default;
  Image(int w, int h, int c, float fill = 0.0f)
      : width(w), height(h), channels(c), pixels(static_cast<size_t>(w) * h * c, fill) {}
  float& at(int u, int v, int c = 0) {
    return pixels[(static_cast<size_t>(v) * width + u) * channels + c];
  }
  float at(int u, int v, int c = 0) const {
    return pixels[(static_cast<size_t>(v) * width + u) * channels + c];
  }
};

// Planar multi-channel maps [C, S, S] (C order), e.g. the network input X (DESIGN.md §3):
// ch0 = (dx+1)/2, ch1 = (dy+1)/2 (unit 2D growth direction, x right, y up), ch2 = confidence,
// ch3 = bust depth; all in [0, 1]. Index: data[(c·height + v)·width + u].
struct Maps {
  int channels = 0, height = 0, width = 0;
  std::vector<float> data;

  Maps() = default;
  Maps(int c, int h, int w)
      : channels(c), height(h), width(w), data(static_cast<size_t>(c) * h * w, 0.0f) {}
  float& at(int c, int v, int u) { return data[(static_cast<size_t>(c) * height + v) * width + u]; }
  float at(int c, int v, int u) const {
    return data[(static_cast<size_t>(c) * height + v) * width + u];
  }
};

}  // namespace hairgan
