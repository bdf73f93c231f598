// Model space, presets, voxel and camera conventions (DESIGN.md §2, §4).
//
// Frame: metres, right-handed, y up, +z towards the camera (the face looks along +z); the frame of
// the USC-HairSalon database. The model-space box is fixed; presets only change how finely it is
// cut.
//
// Voxel grid of a preset with D (depth) × H (rows) × W (columns) voxels of edge `voxel_size`:
//   continuous voxel coordinates of a point p:
//     col = (p.x − org.x) / step          in [0, W]
//     row = H − (p.y − org.y) / step      in [0, H]   (row 0 is the top of the box)
//     dep = D − (p.z − org.z) / step      in [0, D]   (depth 0 is the slice nearest the camera)
//   voxel (d, h, w) covers [w, w+1) × [h, h+1) × [d, d+1) in those coordinates; its centre is at
//   +0.5.
//
// Camera: orthographic, looking along −z, image plane = box front face. For an S×S image, pixel
// (u, v) (u = column, v = row, row 0 at the top) covers
//     x = org.x + (u + 0.5) · W_box / S,   y = y_max − (v + 0.5) · H_box / S.
// Continuous pixel coordinates put pixel (u, v)'s centre at (u + 0.5, v + 0.5).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hairgan {

// The model-space bounding box of the paper (§4.1): 128 × 128 × 96 voxels of 0.00567194 m at the
// `paper` preset. All quantities in metres.
struct ModelBox {
  static constexpr double kPaperStep = 0.00567194;  // voxel edge of the paper grid, m
  static constexpr int kPaperRows = 128;            // H
  static constexpr int kPaperCols = 128;            // W
  static constexpr int kPaperDepth = 96;            // D
  static Eigen::Vector3d Origin() { return {-0.3700396, 1.22352, -0.261034}; }  // min corner
  static Eigen::Vector3d Size() {
    return {kPaperCols * kPaperStep, kPaperRows * kPaperStep, kPaperDepth * kPaperStep};
  }
  static Eigen::Vector3d Max() { return Origin() + Size(); }
  static Eigen::Vector3d Center() { return Origin() + 0.5 * Size(); }
  // True when p lies inside the closed box.
  static bool Contains(const Eigen::Vector3d& p);
};

// One architecture, three sizes (DESIGN.md §4).
struct Preset {
  std::string name;         // "paper", "cpu" or "tiny"
  int image_size = 0;       // S: the input maps are S × S
  int depth = 0;            // D: volume slices along z (slice 0 nearest the camera)
  int height = 0;           // H: volume rows (row 0 at the top)
  int width = 0;            // W: volume columns
  double voxel_size = 0;    // voxel edge, m (= kPaperStep · 128 / H)
  int channel_divisor = 1;  // network channel counts are the paper's divided by this (≥ 1 each)

  // A paper channel count scaled to this preset: max(1, round(c / channel_divisor)).
  int Channels(int paper_channels) const;
};

// The preset with this name; throws InvalidArgument naming the known presets otherwise.
const Preset& GetPreset(const std::string& name);
// Names of all presets, largest first.
std::vector<std::string> PresetNames();

// Voxel grid of a preset, with the coordinate conversions of the header comment.
class VoxelGrid {
 public:
  explicit VoxelGrid(const Preset& preset);
  VoxelGrid(int depth, int height, int width);  // covers the model box with these counts

  int depth() const { return depth_; }
  int height() const { return height_; }
  int width() const { return width_; }
  double step() const { return step_; }
  int64_t VoxelCount() const { return int64_t{depth_} * height_ * width_; }

  // Continuous (col, row, dep) of a model-space point; see the header comment.
  Eigen::Vector3d PointToVoxel(const Eigen::Vector3d& p) const;
  // Inverse of PointToVoxel.
  Eigen::Vector3d VoxelToPoint(const Eigen::Vector3d& col_row_dep) const;
  // Model-space centre of voxel (d, h, w).
  Eigen::Vector3d VoxelCenter(int d, int h, int w) const;
  // Integer voxel (d, h, w) containing p; false when p is outside the grid.
  bool PointToIndex(const Eigen::Vector3d& p, int* d, int* h, int* w) const;

 private:
  int depth_, height_, width_;
  double step_;
};

// Orthographic camera of an S × S image (see the header comment).
class ImageCamera {
 public:
  explicit ImageCamera(int size);
  int size() const { return size_; }
  double pixel_size() const { return pixel_size_; }  // m per pixel
  // Continuous pixel coordinates (u, v) of a model-space point (z ignored).
  Eigen::Vector2d PointToPixel(const Eigen::Vector3d& p) const;
  // Model-space (x, y) of continuous pixel coordinates (u, v); pixel centres are at +0.5.
  Eigen::Vector2d PixelToPoint(const Eigen::Vector2d& uv) const;
  // Model-space (x, y) of the centre of integer pixel (u, v).
  Eigen::Vector2d PixelCenter(int u, int v) const { return PixelToPoint({u + 0.5, v + 0.5}); }
  // A model-space direction (x right, y up) projected to image axes (u right, v down).
  static Eigen::Vector2d DirectionToImage(const Eigen::Vector3d& d) { return {d.x(), -d.y()}; }

 private:
  int size_;
  double pixel_size_;
};

}  // namespace hairgan
