// Contact sheets: many pictures tiled into one, for looking at renders side by side.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "hairgan/core/types.h"

namespace hairgan {

struct ContactSheetOptions {
  int columns = 0;       // pictures per row; 0 = all in one row; ≥ 0
  int separator_px = 2;  // width of the lines between the cells (none around), px, ≥ 0
  Eigen::Vector3f separator_color{1.0f, 1.0f, 1.0f};  // RGB [0, 1] (grey images use channel 0;
                                                      // an alpha channel is set to 1)
  void Check() const;                                 // throws InvalidArgument naming the field
};

// Tiles `images` row by row, left to right (image i goes to row i / columns, column i % columns).
// All images must have the same channel count (1–4); cells are as large as the largest image and
// smaller images sit at their cell's top-left corner on the separator colour. Empty list → throws.
// Result: (cols·cell_w + (cols−1)·sep) × (rows·cell_h + (rows−1)·sep), the images' channel count.
Image TileImages(const std::vector<Image>& images, const ContactSheetOptions& options = {});

}  // namespace hairgan
