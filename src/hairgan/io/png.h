// PNG pictures (previews, maps, masks) through libpng.
//
// Image layout as in core/types.h: interleaved channels, row 0 at the top, RGB(A) order, float
// samples in [0, 1] (written as 8-bit, clamped and rounded; read as value / 255).
#pragma once

#include <string>

#include "hairgan/core/types.h"

namespace hairgan {

// Writes 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA) channels, 8 bits each. Atomic.
void WritePng(const std::string& path, const Image& image);
// Reads any PNG (palette, grey, 16-bit, alpha...) as 8-bit samples with its own channel count
// (1, 2, 3 or 4). Throws IoError / FormatError naming the file.
Image ReadPng(const std::string& path);

}  // namespace hairgan
